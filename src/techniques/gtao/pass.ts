/** GTAO pass: horizon-based cosine-weighted visibility (Jimenez et al. 2016; shaders/gtao.frag.glsl). */
import type { FullscreenTriangle } from '../../gl/fullscreen.js';
import type { AOPassInputs, Pass } from '../../passes/types.js';
import { createSlicePass } from '../slice/pass.js';
import { gtaoUniforms } from './uniforms.js';
import fragment from '../../../shaders/gtao.frag.glsl?raw';

/** What every AO estimator reads (passes/types.ts). */
export type GtaoInputs = AOPassInputs;

/**
 * GTAO's march with another idea of what occludes: GLSL that takes the place of the chunk
 * gtao_occluders (shaders/chunks/gtao_occluders.glsl says what it defines), and the uniforms it
 * declares. alchemy-ao/raytraced makes one for the objects outside its BVH, so that the core's
 * shader carries none of it.
 */
export interface GtaoVariant {
  /** The program's name in error messages. */
  name: string;
  /** GLSL in place of the chunk gtao_occluders: the same three functions (a unit test holds the ray tracer's to their signatures). */
  occluders: string;
  /** The uniforms `occluders` declares, for these inputs. */
  uniforms(inputs: GtaoInputs): object;
}

/** Creates the GTAO pass (raw visibility from view-space depth and normals), or a variant of it. */
export function createGtaoPass(gl: WebGL2RenderingContext, triangle: FullscreenTriangle, variant?: GtaoVariant): Pass<GtaoInputs> {
  // Its range fade, written in place each frame.
  const fade: [number, number] = [0, 0];
  if (!variant)
    return createSlicePass(gl, triangle, { name: 'gtao', fragment, uniforms: (params, frameIndex, jitter) => gtaoUniforms(params, fade, frameIndex, jitter) });
  return createSlicePass(gl, triangle, {
    name: variant.name,
    fragment,
    chunks: { gtao_occluders: variant.occluders },
    uniforms: (params, frameIndex, jitter, inputs) => ({ ...gtaoUniforms(params, fade, frameIndex, jitter), ...variant.uniforms(inputs) }),
  });
}
