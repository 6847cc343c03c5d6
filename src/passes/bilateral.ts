/**
 * Separable depth- and normal-aware bilateral blur (shaders/bilateral.frag.glsl has the weights).
 * One render is one direction; the pipeline runs it horizontally, then vertically.
 */
import type { FullscreenTriangle } from '../gl/fullscreen.js';
import { fullscreenVertex } from '../gl/fullscreen.js';
import { createProgramSlot } from '../gl/program.js';
import { createResources } from '../gl/resources.js';
import { blurUniforms } from '../uniforms.js';
import { bindOutput, type Output, type Pass } from './types.js';
import fragment from '../../shaders/bilateral.frag.glsl?raw';

export interface BlurInputs {
  ao: WebGLTexture;
  depth: WebGLTexture;
  normal: WebGLTexture;
  direction: 'horizontal' | 'vertical';
  output: Output;
}

const DIRECTIONS = { horizontal: [1, 0], vertical: [0, 1] } as const;

export function createBilateralPass(gl: WebGL2RenderingContext, triangle: FullscreenTriangle): Pass<BlurInputs> {
  const resources = createResources(gl);
  const slot = createProgramSlot(gl, resources, { name: 'bilateral-blur', vertex: fullscreenVertex, fragment });
  return {
    render({ ao, depth, normal, direction, output }, { params }) {
      const program = slot.get({ BLUR_RADIUS: params.blurRadius });
      bindOutput(gl, output);
      program.use({ ...blurUniforms(params), uAO: ao, uDepth: depth, uNormal: normal, uDirection: DIRECTIONS[direction] });
      triangle.draw();
    },
    dispose: () => resources.dispose(),
  };
}
