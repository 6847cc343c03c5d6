/**
 * Mesh data on the GPU: one interleaved-free set of vertex buffers (positions, normals, UVs at
 * attribute locations 0, 1, 2, as shaders/gbuffer.vert.glsl fixes them), one 32-bit index buffer
 * holding every material's list back to back, and one draw per material.
 */
import { mat4 } from 'gl-matrix';
import { createResources } from '../gl/resources.js';
import type { MaterialData, MeshData } from './mesh.js';

export interface Draw {
  vertexArray: WebGLVertexArrayObject;
  /** Byte offset into the index buffer. */
  offset: number;
  count: number;
  material: MaterialData;
  /** The material's diffuse map, or a 1x1 white texture. */
  diffuseMap: WebGLTexture;
}

export interface GpuScene {
  /** The context its buffers live on: a pipeline on another refuses to draw it. */
  readonly gl: WebGL2RenderingContext;
  readonly mesh: MeshData;
  /** Model -> world. Change its elements to move the object; the pipeline reads them each frame. */
  readonly model: mat4;
  /**
   * Model -> world one frame ago, for the motion vectors of temporal accumulation. Leave it unset
   * and the pipeline uses the matrix it drew the object with last frame; set it where the app
   * knows better (a fixed-step simulation between rendered frames, an object that teleported:
   * set it equal to `model`).
   */
  previousModel?: mat4;
  readonly draws: readonly Draw[];
  /** True once dispose() ran: the pipeline refuses to draw it (DisposedError). */
  readonly disposed: boolean;
  /** Deletes the buffers, vertex array and textures. */
  dispose(): void;
}

/** Decoded images by the material's diffuseMap name. */
export type ImageMap = ReadonlyMap<string, TexImageSource>;

export const ATTRIBUTES = { aPosition: 0, aNormal: 1, aUV: 2 } as const;

/**
 * Why `mesh` cannot be drawn as it is, or undefined: arrays of the wrong length, an index past
 * the vertices (the GPU would read garbage or nothing, silently), a material that is not there.
 */
export function meshProblem(mesh: MeshData): string | undefined {
  if (!mesh || !(mesh.positions instanceof Float32Array) || !Array.isArray(mesh.groups))
    return 'it is not a MeshData (positions, normals, uvs, groups, materials)';
  const vertices = mesh.positions.length / 3;
  if (!Number.isInteger(vertices)) return `its ${mesh.positions.length} position values are not a multiple of 3`;
  if (mesh.normals.length !== mesh.positions.length) return `it has ${mesh.normals.length / 3} normals for ${vertices} vertices`;
  if (mesh.uvs.length !== vertices * 2) return `it has ${mesh.uvs.length / 2} UVs for ${vertices} vertices`;
  for (const [g, group] of mesh.groups.entries()) {
    if (!mesh.materials[group.material]) return `group ${g} names material ${group.material}, of ${mesh.materials.length}`;
    const indices = group.indices;
    for (let i = 0; i < indices.length; i++) if (indices[i]! >= vertices) return `group ${g}, index ${i} is ${indices[i]}, past its ${vertices} vertices`;
  }
  return undefined;
}

/** Uploads `mesh`. Materials whose map is not in `images` use their colour alone. Throws RangeError, before it makes anything, for a mesh meshProblem refuses. */
export function createGpuScene(gl: WebGL2RenderingContext, mesh: MeshData, images: ImageMap = new Map(), model = mat4.create()): GpuScene {
  const problem = meshProblem(mesh);
  if (problem) throw new RangeError(`alchemy-ao: createGpuScene: mesh '${String(mesh?.name)}': ${problem}`);
  const resources = createResources(gl);
  const vertexArray = resources.vertexArray();
  gl.bindVertexArray(vertexArray);
  const attribute = (location: number, data: Float32Array, size: number) => {
    gl.bindBuffer(gl.ARRAY_BUFFER, resources.buffer());
    gl.bufferData(gl.ARRAY_BUFFER, data, gl.STATIC_DRAW);
    gl.enableVertexAttribArray(location);
    gl.vertexAttribPointer(location, size, gl.FLOAT, false, 0, 0);
  };
  attribute(ATTRIBUTES.aPosition, mesh.positions, 3);
  attribute(ATTRIBUTES.aNormal, mesh.normals, 3);
  attribute(ATTRIBUTES.aUV, mesh.uvs, 2);

  const total = mesh.groups.reduce((sum, group) => sum + group.indices.length, 0);
  const indices = new Uint32Array(total);
  const ranges: { offset: number; count: number }[] = [];
  let cursor = 0;
  for (const group of mesh.groups) {
    indices.set(group.indices, cursor);
    ranges.push({ offset: cursor * 4, count: group.indices.length });
    cursor += group.indices.length;
  }
  gl.bindBuffer(gl.ELEMENT_ARRAY_BUFFER, resources.buffer());
  gl.bufferData(gl.ELEMENT_ARRAY_BUFFER, indices, gl.STATIC_DRAW);
  gl.bindVertexArray(null);
  gl.bindBuffer(gl.ARRAY_BUFFER, null);

  const white = resources.texture();
  gl.bindTexture(gl.TEXTURE_2D, white);
  gl.texImage2D(gl.TEXTURE_2D, 0, gl.SRGB8_ALPHA8, 1, 1, 0, gl.RGBA, gl.UNSIGNED_BYTE, new Uint8Array([255, 255, 255, 255]));
  const maps = new Map<string, WebGLTexture>();
  for (const [name, image] of images) {
    const texture = resources.texture();
    gl.bindTexture(gl.TEXTURE_2D, texture);
    // Albedo maps are sRGB-encoded; SRGB8_ALPHA8 decodes them to linear on fetch.
    gl.texImage2D(gl.TEXTURE_2D, 0, gl.SRGB8_ALPHA8, gl.RGBA, gl.UNSIGNED_BYTE, image);
    gl.generateMipmap(gl.TEXTURE_2D);
    // UVs run far outside [0, 1] in real scenes (Sibenik): repeat, never clamp.
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_S, gl.REPEAT);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_T, gl.REPEAT);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.LINEAR_MIPMAP_LINEAR);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.LINEAR);
    maps.set(name, texture);
  }
  gl.bindTexture(gl.TEXTURE_2D, null);

  const draws: Draw[] = mesh.groups.map((group, i) => {
    const material = mesh.materials[group.material]!;
    return {
      vertexArray,
      offset: ranges[i]!.offset,
      count: ranges[i]!.count,
      material,
      diffuseMap: (material.diffuseMap && maps.get(material.diffuseMap)) || white,
    };
  });
  let disposed = false;
  return {
    gl,
    mesh,
    model,
    draws,
    get disposed() {
      return disposed;
    },
    dispose() {
      disposed = true;
      resources.dispose();
    },
  };
}
