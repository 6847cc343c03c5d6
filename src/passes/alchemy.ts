/**
 * Alchemy AO pass (SPEC sections 2-3; shaders/alchemy.frag.glsl has the equation). Owns the
 * kernel and noise textures and re-uploads them only when sampler, N or seed change; N is a
 * #define, so a new N rebuilds the program.
 */
import type { FullscreenTriangle } from '../gl/fullscreen.js';
import { fullscreenVertex } from '../gl/fullscreen.js';
import { createProgramSlot } from '../gl/program.js';
import { createResources } from '../gl/resources.js';
import { createKernel } from '../sampling/kernel.js';
import { createNoise, NOISE_SIZE } from '../sampling/noise.js';
import { alchemyUniforms } from '../uniforms.js';
import { bindOutput, type Output, type Pass } from './types.js';
import fragment from '../../shaders/alchemy.frag.glsl?raw';

export interface AlchemyInputs {
  depth: WebGLTexture;
  normal: WebGLTexture;
  output: Output;
}

function dataTexture(gl: WebGL2RenderingContext, texture: WebGLTexture, internalFormat: number, format: number, width: number, height: number, data: Float32Array) {
  gl.bindTexture(gl.TEXTURE_2D, texture);
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
  gl.texImage2D(gl.TEXTURE_2D, 0, internalFormat, width, height, 0, format, gl.FLOAT, data);
  gl.bindTexture(gl.TEXTURE_2D, null);
}

export function createAlchemyPass(gl: WebGL2RenderingContext, triangle: FullscreenTriangle): Pass<AlchemyInputs> {
  const resources = createResources(gl);
  const slot = createProgramSlot(gl, resources, { name: 'alchemy-ao', vertex: fullscreenVertex, fragment });
  const kernelTexture = resources.texture();
  const noiseTexture = resources.texture();
  let kernelKey = '';
  let noiseSeed = -1;
  return {
    render({ depth, normal, output }, { params, camera }) {
      const key = `${params.sampler}/${params.samples}/${params.seed}`;
      if (key !== kernelKey) {
        dataTexture(gl, kernelTexture, gl.RGBA32F, gl.RGBA, params.samples, 1, createKernel(params.sampler, params.samples, params.seed));
        kernelKey = key;
      }
      if (params.seed !== noiseSeed) {
        dataTexture(gl, noiseTexture, gl.RG32F, gl.RG, NOISE_SIZE, NOISE_SIZE, createNoise(params.seed));
        noiseSeed = params.seed;
      }
      const program = slot.get({ SAMPLE_COUNT: params.samples, NOISE_SIZE });
      bindOutput(gl, output);
      program.use({ ...alchemyUniforms(params, camera), uDepth: depth, uNormal: normal, uKernel: kernelTexture, uNoise: noiseTexture });
      triangle.draw();
    },
    dispose: () => resources.dispose(),
  };
}
