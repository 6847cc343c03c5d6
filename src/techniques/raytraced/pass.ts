/**
 * The ray-traced pass: k cosine-distributed rays a pixel against the scene's BVH
 * (shaders/raytraced.frag.glsl). It reads the BVH's textures from the ray scene that made it
 * (scene.ts); the obscurance stage gets it from there, never from a list of its own, so an app
 * that never builds a ray scene never bundles this file.
 */
import type { FullscreenTriangle } from '../../gl/fullscreen.js';
import { mat4Create, mat4Invert } from '../../math.js';
import { createFullscreenPass } from '../../passes/fullscreen-pass.js';
import type { AOPassInputs, Pass } from '../../passes/types.js';
import { createProjectionConstants, projectionConstants } from '../../uniforms.js';
import { raytracedUniforms } from './uniforms.js';
import fragment from '../../../shaders/raytraced.frag.glsl?raw';

/** The BVH on the GPU, as the pass reads it. */
export interface BvhTextures {
  nodes: WebGLTexture;
  triangles: WebGLTexture;
  /** The tree's depth: the traversal's stack. */
  depth: number;
  /** Texels a row of both textures (one index a texel, rows filled in turn). */
  width: number;
}

export function createRaytracedPass(gl: WebGL2RenderingContext, triangle: FullscreenTriangle, bvh: BvhTextures): Pass<AOPassInputs> {
  const projection = createProjectionConstants();
  const viewToWorld = mat4Create();
  return createFullscreenPass<AOPassInputs>(gl, triangle, {
    name: 'raytraced',
    fragment,
    defines: ({ screen }) => ({ STACK_DEPTH: bvh.depth, TEXTURE_WIDTH: bvh.width, SCREEN_OCCLUSION: screen !== undefined }),
    uniforms: ({ depth, normal, screen }, { params, camera, frameIndex = 0 }) => {
      mat4Invert(viewToWorld, camera.view);
      return {
        ...raytracedUniforms(params, frameIndex),
        ...projectionConstants(camera.projection, projection),
        uViewToWorld: viewToWorld,
        uDepth: depth,
        uNormal: normal,
        uNodes: bvh.nodes,
        uTriangles: bvh.triangles,
        ...(screen ? { uScreen: screen } : {}),
      };
    },
  });
}
