/**
 * The ray-traced pass: k cosine-distributed rays a pixel against the scene's BVH
 * (shaders/raytraced.frag.glsl). It reads the BVH's textures from the ray scene that made it
 * (scene.ts); the obscurance stage gets it from there, never from a list of its own, so an app
 * that never builds a ray scene never bundles this file. Where the frame marks objects the BVH
 * does not hold (AOPassInputs.occluders), it first runs its own occluder pass (occluders.ts) into
 * the stage's scratch target and multiplies that visibility in.
 */
import type { FullscreenTriangle } from '../../gl/fullscreen.js';
import { mat4Create, mat4Invert } from '../../math.js';
import { createFullscreenPass } from '../../passes/fullscreen-pass.js';
import type { AOPassInputs, Pass } from '../../passes/types.js';
import { createProjectionConstants, projectionConstants } from '../../uniforms.js';
import { createOccluderPass } from './occluders.js';
import { raytracedUniforms, type RaytracedUniforms } from './uniforms.js';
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
  let scalars: RaytracedUniforms | undefined;
  const trace = createFullscreenPass<AOPassInputs & { screen?: WebGLTexture }>(gl, triangle, {
    name: 'raytraced',
    fragment,
    configure(settings) {
      scalars = raytracedUniforms(settings);
    },
    defines: ({ screen }) => ({ STACK_DEPTH: bvh.depth, TEXTURE_WIDTH: bvh.width, SCREEN_OCCLUSION: screen !== undefined }),
    uniforms: ({ depth, normal, screen }, { camera, frameIndex = 0 }) => {
      mat4Invert(viewToWorld, camera.view);
      scalars!.uFrame = frameIndex;
      return {
        ...scalars,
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
  let occluders: Pass<AOPassInputs>;
  try {
    occluders = createOccluderPass(gl, triangle);
  } catch (error) {
    trace.dispose();
    throw error;
  }
  return {
    configure(settings) {
      trace.configure!(settings);
      // The occluder pass is bounded as the rays are (range 1: nothing past r occludes), and reads
      // no depth MIP chain, which the ray tracer does not build.
      occluders.configure!(settings.range === 1 && !settings.depthMips ? settings : { ...settings, range: 1, depthMips: false });
    },
    render(inputs, frame) {
      const { occluders: marked, scratch } = inputs;
      if (!marked || !scratch?.texture) return trace.render(inputs, frame);
      occluders.render({ ...inputs, output: scratch }, frame);
      trace.render({ ...inputs, screen: scratch.texture }, frame);
    },
    dispose() {
      trace.dispose();
      occluders.dispose();
    },
  };
}
