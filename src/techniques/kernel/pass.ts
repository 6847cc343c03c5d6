/**
 * What the AO estimators that read a sample kernel and a per-pixel rotation share (Alchemy, in
 * either sample space, and Crytek): a kernel texture and a noise texture, re-uploaded only when
 * sampler, N or seed change (when the settings are pushed), and a fragment shader whose loop bound
 * N is a #define. alchemy/pass.ts
 * and crytek/pass.ts say which shader, which uniforms and which further #defines.
 */
import { fullscreenVertex, type FullscreenTriangle } from '../../gl/fullscreen.js';
import type { Defines } from '../../gl/include.js';
import { createProgramSlot } from '../../gl/program.js';
import { createResources } from '../../gl/resources.js';
import { createKernel } from '../../sampling/kernel.js';
import { createNoise, NOISE_SIZE } from '../../sampling/noise.js';
import { noiseTurn, projectionConstants, createProjectionConstants } from '../../uniforms.js';
import type { Params } from '../../params.js';
import { bindOutput, unconfigured, type AOPassInputs, type Pass } from '../../passes/types.js';

export interface KernelPassSpec {
  name: string;
  fragment: string;
  /** The technique's scalar uniforms for these settings (the textures are added here): made when they are pushed. */
  uniforms(settings: Readonly<Params>): Record<string, unknown>;
  /** The technique's own #defines for these settings, beside N, the noise size and the kernel storage. */
  defines?(settings: Readonly<Params>): Defines;
}

function upload(gl: WebGL2RenderingContext, texture: WebGLTexture, internalFormat: number, format: number, width: number, height: number, data: Float32Array) {
  gl.bindTexture(gl.TEXTURE_2D, texture);
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
  // The noise tile is read with texture() at gl_FragCoord / NOISE_SIZE: it must repeat.
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_S, gl.REPEAT);
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_T, gl.REPEAT);
  gl.texImage2D(gl.TEXTURE_2D, 0, internalFormat, width, height, 0, format, gl.FLOAT, data);
  gl.bindTexture(gl.TEXTURE_2D, null);
}

/** Largest N whose kernel goes in a uniform array: 64 vec4s, well inside WebGL2's guaranteed 224. */
export const UNIFORM_KERNEL_LIMIT = 64;

/**
 * The kernel goes to the GPU as an N x 1 RGBA32F texture (the thesis' suggested future work, and
 * the faster of the two on SwiftShader), or with kernelStorage 'uniforms' as a uniform array up
 * to UNIFORM_KERNEL_LIMIT points (the texture above it: WebGL2 guarantees only 224 fragment
 * uniform vectors, and the study runs N = 576).
 */
export function createKernelPass(gl: WebGL2RenderingContext, triangle: FullscreenTriangle, spec: KernelPassSpec): Pass<AOPassInputs> {
  const resources = createResources(gl);
  const slot = createProgramSlot(gl, resources, { name: spec.name, vertex: fullscreenVertex, fragment: spec.fragment });
  const kernelTexture = resources.texture();
  const noiseTexture = resources.texture();
  /** What the kernel texture holds now; compared field by field, so a steady frame builds no key. */
  const uploaded = { sampler: '', samples: 0, seed: -1 };
  let kernel: Float32Array = new Float32Array(0);
  let noiseSeed = -1;
  const projection = createProjectionConstants();
  const turn: [number, number] = [1, 0];
  /** What the settings make of the draw, derived when they are pushed. */
  let scalars: Record<string, unknown> | undefined;
  let defines: Defines = {};
  let inUniforms = false;
  return {
    configure(settings) {
      // The kernel and the noise are uploaded again only for a setting they are made from.
      if (settings.sampler !== uploaded.sampler || settings.samples !== uploaded.samples || settings.seed !== uploaded.seed) {
        kernel = createKernel(settings.sampler, settings.samples, settings.seed);
        upload(gl, kernelTexture, gl.RGBA32F, gl.RGBA, settings.samples, 1, kernel);
        Object.assign(uploaded, { sampler: settings.sampler, samples: settings.samples, seed: settings.seed });
      }
      if (settings.seed !== noiseSeed) {
        upload(gl, noiseTexture, gl.RG32F, gl.RG, NOISE_SIZE, NOISE_SIZE, createNoise(settings.seed));
        noiseSeed = settings.seed;
      }
      inUniforms = settings.kernelStorage === 'uniforms' && settings.samples <= UNIFORM_KERNEL_LIMIT;
      defines = { ...spec.defines?.(settings), SAMPLE_COUNT: settings.samples, NOISE_SIZE, KERNEL_IN_UNIFORMS: inUniforms };
      scalars = spec.uniforms(settings);
    },
    render({ depth, normal, output }, frame) {
      if (!scalars) throw unconfigured(spec.name);
      const program = slot.get(defines);
      bindOutput(gl, output);
      program.use({
        ...scalars,
        ...projectionConstants(frame.camera.projection, projection),
        uDepth: depth,
        uNormal: normal,
        ...(inUniforms ? { uKernelPoints: kernel } : { uKernel: kernelTexture }),
        uNoise: noiseTexture,
        uNoiseTurn: noiseTurn(frame.frameIndex ?? 0, turn),
      });
      triangle.draw();
    },
    dispose: () => resources.dispose(),
  };
}
