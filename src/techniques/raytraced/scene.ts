/**
 * A ray scene: a packed BVH (bvh.ts) uploaded as two RGBA32F textures, with the estimator that
 * traces it. An app makes one per static scene, hands it to the pipeline or the AO-only mode
 * (setRayScene) and disposes it when the scene goes; the frame that holds it refuses to trace a
 * disposed one.
 *
 *   const rays = createRayScene(gl, packBvh(meshGeometry(mesh)));
 *   pipeline.setRayScene(rays);          // then technique: 'raytraced'
 */
import { assertContext } from '../../gl/lifecycle.js';
import { createResources } from '../../gl/resources.js';
import type { Estimator, OwnedRayScene, RaySceneSource } from '../passes.js';
import type { Bounds } from '../../scene/mesh.js';
import { MAX_BVH_DEPTH, type PackedBvh } from './bvh.js';
import { createRaytracedPass } from './pass.js';

export interface RayScene extends OwnedRayScene {
  readonly triangleCount: number;
  readonly nodeCount: number;
  /** The triangles' world-space bounds. */
  readonly bounds: Bounds;
  /** GPU memory its two textures take, in bytes (rows padded to the texture's width). */
  readonly bytes: number;
  /** Deletes its textures. A frame that still holds it refuses 'raytraced' from then on. */
  dispose(): void;
}

/** Texels a row: every WebGL2 context takes textures 2048 wide (MAX_TEXTURE_SIZE is at least that). */
const WIDTH = 2048;

/**
 * Uploads `bvh` to `gl`. Throws TypeError for something that is not a packed BVH, RangeError for
 * one whose arrays do not match its counts or that needs a texture taller than the context's
 * largest, ContextLostError on a lost context.
 */
export function createRayScene(gl: WebGL2RenderingContext, bvh: PackedBvh): RayScene {
  if (!gl || typeof gl.isContextLost !== 'function') throw new TypeError('alchemy-ao: createRayScene needs a WebGL2RenderingContext');
  assertContext(gl, 'createRayScene');
  if (!bvh || !(bvh.nodes instanceof Float32Array) || !(bvh.triangles instanceof Float32Array))
    throw new TypeError('alchemy-ao: createRayScene needs a packed BVH (packBvh from alchemy-ao/raytraced)');
  const { nodeCount, triangleCount, depth } = bvh;
  if (!Number.isInteger(nodeCount) || nodeCount < 1 || bvh.nodes.length !== nodeCount * 8)
    throw new RangeError(`alchemy-ao: createRayScene: the BVH's nodes hold ${bvh.nodes.length} floats, not 8 for each of its ${nodeCount} nodes`);
  if (!Number.isInteger(triangleCount) || triangleCount < 1 || bvh.triangles.length !== triangleCount * 12)
    throw new RangeError(
      `alchemy-ao: createRayScene: the BVH's triangles hold ${bvh.triangles.length} floats, not 12 for each of its ${triangleCount} triangles`,
    );
  if (!Number.isInteger(depth) || depth < 1 || depth > MAX_BVH_DEPTH)
    throw new RangeError(`alchemy-ao: createRayScene: the BVH's depth ${depth} is outside [1, ${MAX_BVH_DEPTH}]`);
  const limit = gl.getParameter(gl.MAX_TEXTURE_SIZE) as number;
  const rows = (texels: number) => Math.ceil(texels / WIDTH);
  for (const [what, texels] of [
    ['nodes', nodeCount * 2],
    ['triangles', triangleCount * 3],
  ] as const) {
    if (rows(texels) > limit)
      throw new RangeError(`alchemy-ao: createRayScene: the BVH's ${what} need a ${WIDTH} x ${rows(texels)} texture, past this context's largest (${limit})`);
  }
  const resources = createResources(gl);
  const upload = (data: Float32Array, texels: number): WebGLTexture => {
    const texture = resources.texture();
    const height = rows(texels);
    const padded = new Float32Array(WIDTH * height * 4);
    padded.set(data);
    gl.bindTexture(gl.TEXTURE_2D, texture);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_S, gl.CLAMP_TO_EDGE);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_T, gl.CLAMP_TO_EDGE);
    gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA32F, WIDTH, height, 0, gl.RGBA, gl.FLOAT, padded);
    gl.bindTexture(gl.TEXTURE_2D, null);
    return texture;
  };
  let textures: { nodes: WebGLTexture; triangles: WebGLTexture; depth: number; width: number };
  try {
    textures = { nodes: upload(bvh.nodes, nodeCount * 2), triangles: upload(bvh.triangles, triangleCount * 3), depth, width: WIDTH };
  } catch (error) {
    resources.dispose();
    throw error;
  }
  let disposed = false;
  const usable = (context: WebGL2RenderingContext) => {
    if (context !== gl) throw new Error('alchemy-ao: this ray scene was made on another WebGL context than the frame that would trace it');
    if (disposed) throw new Error('alchemy-ao: this ray scene was disposed');
  };
  const estimator: Estimator<'raytraced'> = {
    technique: 'raytraced',
    unbiased: true,
    create(context, triangle) {
      usable(context);
      return createRaytracedPass(gl, triangle, textures);
    },
  };
  return {
    gl,
    estimator,
    triangleCount,
    nodeCount,
    bounds: bvh.bounds,
    bytes: (rows(nodeCount * 2) + rows(triangleCount * 3)) * WIDTH * 16,
    get disposed() {
      return disposed;
    },
    dispose() {
      if (disposed) return;
      disposed = true;
      if (!gl.isContextLost()) resources.dispose();
    },
  };
}

/**
 * A packed BVH as a pass that owns its context takes it (the three.js passes' setRayScene): the
 * upload runs on that context when 'raytraced' first draws, and again after a context loss.
 */
export function rayTracing(bvh: PackedBvh): RaySceneSource {
  if (!bvh || !(bvh.nodes instanceof Float32Array)) throw new TypeError('alchemy-ao: rayTracing needs a packed BVH (packBvh)');
  return (gl) => createRayScene(gl, bvh);
}
