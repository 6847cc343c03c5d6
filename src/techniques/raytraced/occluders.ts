/**
 * The objects the ray tracer's BVH does not hold (moving, added later) occlude through the screen:
 * GTAO with them as its only occluders (shaders/raytraced/occluders.glsl in place of GTAO's chunk
 * gtao_occluders), its visibility relative to none, which the traced pass multiplies in. Made by
 * the ray scene (scene.ts), so that an app without the ray tracer bundles none of it.
 */
import type { FullscreenTriangle } from '../../gl/fullscreen.js';
import type { AOPassInputs, Pass } from '../../passes/types.js';
import { createGtaoPass } from '../gtao/pass.js';
import occluders from '../../../shaders/raytraced/occluders.glsl?raw';

export function createOccluderPass(gl: WebGL2RenderingContext, triangle: FullscreenTriangle): Pass<AOPassInputs> {
  return createGtaoPass(gl, triangle, {
    name: 'gtao-occluders',
    occluders,
    uniforms: (inputs) => {
      if (!inputs.occluders) throw new Error("alchemy-ao: the ray tracer's occluder pass was given no occluders (the G-buffer's motion target)");
      return { uOccluders: inputs.occluders };
    },
  });
}
