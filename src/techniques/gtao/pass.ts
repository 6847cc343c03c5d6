/** GTAO pass: horizon-based cosine-weighted visibility (Jimenez et al. 2016; shaders/gtao.frag.glsl). */
import type { FullscreenTriangle } from '../../gl/fullscreen.js';
import type { AOPassInputs, Pass } from '../../passes/types.js';
import { createSlicePass } from '../slice/pass.js';
import type { Params } from '../../params.js';
import { temporalJitter } from '../../uniforms.js';
import { gtaoUniforms, type GtaoUniforms } from './uniforms.js';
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
  // The record of its settings' uniforms, made when they are pushed; its range fade and the
  // strata's jitter are vectors it keeps, the jitter written in place each frame.
  const fade: [number, number] = [0, 0];
  const jitter: [number, number] = [0, 0];
  let scalars: GtaoUniforms | undefined;
  const configure = (settings: Readonly<Params>) => {
    scalars = gtaoUniforms(settings, fade, 0, jitter);
  };
  const own = (frameIndex: number) => {
    temporalJitter(frameIndex, jitter);
    return scalars!;
  };
  if (!variant) return createSlicePass(gl, triangle, { name: 'gtao', fragment, configure, uniforms: own });
  return createSlicePass(gl, triangle, {
    name: variant.name,
    fragment,
    chunks: { gtao_occluders: variant.occluders },
    configure,
    uniforms: (frameIndex, inputs) => ({ ...own(frameIndex), ...variant.uniforms(inputs) }),
  });
}
