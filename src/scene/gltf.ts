/**
 * glTF 2.0 and GLB, read by glTF-Transform (@gltf-transform/core: a maintained, dependency-free
 * reader of the whole specification, with its extensions package for meshopt-compressed and
 * quantized meshes), turned into the MeshData every scene becomes:
 * each mesh node's triangles in world space (its node's matrix applied), base colour as the
 * diffuse colour and its texture as the diffuse map. It runs in the parse worker: the main thread
 * has fetched every file the model names (src/scene/load.ts checks each against the reference
 * policy first), so nothing here touches the network.
 */
import { WebIO, type Document, type Material, type Texture } from '@gltf-transform/core';
import { EXTMeshoptCompression, KHRMaterialsUnlit, KHRMeshQuantization, KHRTextureTransform } from '@gltf-transform/extensions';
import { MeshoptDecoder } from 'meshoptimizer/decoder';
import { computeBounds, defaultMaterial, fillMissingNormals, type MaterialData, type MeshData, type MeshGroup } from './mesh.js';
import { ModelError } from './obj.js';
import { DEFAULT_GLTF_LIMITS, type GltfLimits } from './parse.js';

/** What the parse worker is handed for a glTF model: the GLB's bytes or the .gltf's JSON, and every external file it names, by the URI it names it with. */
export interface GltfInput {
  file: string;
  /** A GLB's bytes, or (`gltf`) a .gltf's: its JSON is parsed where this is read, off the page's thread. */
  glb?: Uint8Array;
  gltf?: Uint8Array;
  /** The most vertices and triangles its nodes may place (LoadOptions.limits). */
  limits?: GltfLimits;
  resources: Record<string, Uint8Array>;
  /** Problems already met while fetching (a texture that could not be loaded). */
  warnings: string[];
}

/** A base-colour texture's encoded image, by the name the materials' diffuseMap gives it. */
export interface GltfImage {
  name: string;
  bytes: Uint8Array;
  mimeType: string;
}

/** The texture a material reads, and its name (its URI, else its name, else its index). */
function textureName(texture: Texture, index: number): string {
  return texture.getURI() || texture.getName() || `texture ${index}`;
}

/**
 * A glTF material as Blinn-Phong: base colour as diffuse (linear, as glTF stores it), a
 * specular term and exponent from the roughness (a rough surface a dull, broad highlight).
 */
function toMaterial(material: Material | null, textures: Map<Texture, string>, index: number): MaterialData {
  if (!material) return defaultMaterial();
  const [r, g, b] = material.getBaseColorFactor();
  const roughness = Math.min(1, Math.max(0.05, material.getRoughnessFactor()));
  const out: MaterialData = {
    name: material.getName() || `material ${index}`,
    diffuse: [r, g, b].map((c) => Math.min(1, Math.max(0, c))) as [number, number, number],
    specular: 0.5 * (1 - roughness),
    shininess: Math.min(512, 2 / roughness ** 4 - 2),
  };
  const texture = material.getBaseColorTexture();
  if (texture) out.diffuseMap = textures.get(texture);
  return out;
}

/** The glTF's triangles in world space, with its materials and base-colour images. */
function toMesh(document: Document, file: string, warnings: string[], limits: GltfLimits): { mesh: MeshData; images: GltfImage[] } {
  const root = document.getRoot();
  const textures = new Map<Texture, string>();
  const images: GltfImage[] = [];
  const taken = new Set<string>();
  root.listTextures().forEach((texture, i) => {
    // Unique: two textures an exporter gave one name must not share an image.
    let name = textureName(texture, i);
    if (taken.has(name)) name = `${name} (texture ${i})`;
    taken.add(name);
    textures.set(texture, name);
    const bytes = texture.getImage();
    if (bytes && root.listMaterials().some((m) => m.getBaseColorTexture() === texture))
      images.push({ name, bytes: bytes.slice(), mimeType: texture.getMimeType() || 'image/png' });
  });
  const materials: MaterialData[] = [];
  const materialIndex = new Map<Material | null, number>();
  const indexOf = (material: Material | null) => {
    let i = materialIndex.get(material);
    if (i === undefined) {
      i = materials.length;
      materials.push(toMaterial(material, textures, i));
      materialIndex.set(material, i);
    }
    return i;
  };
  const positions: number[] = [];
  const normals: number[] = [];
  const uvs: number[] = [];
  const groups = new Map<number, number[]>();
  const scene = root.getDefaultScene() ?? root.listScenes()[0];
  if (!scene) throw new ModelError(file, 0, 'holds no scene');
  const p = [0, 0, 0];
  const n = [0, 0, 0];
  const t = [0, 0];
  let skipped = 0;
  const indexTotal = { count: 0 };
  // What the nodes place, counted before anything is built: instancing multiplies a small file.
  let placed = 0;
  scene.traverse((node) => {
    for (const primitive of node.getMesh()?.listPrimitives() ?? []) placed += primitive.getAttribute('POSITION')?.getCount() ?? 0;
  });
  if (placed > limits.vertices)
    throw new ModelError(
      file,
      0,
      `its nodes place ${placed} vertices, more than the ${limits.vertices} the reader takes (one mesh instanced by many nodes counts once for each; LoadOptions.limits raises it)`,
    );
  scene.traverse((node) => {
    const mesh = node.getMesh();
    if (!mesh) return;
    const m = node.getWorldMatrix();
    // Normals turn by the inverse transpose of the matrix's 3 x 3 (its cofactors, up to scale).
    const c = [
      m[5] * m[10] - m[6] * m[9],
      m[6] * m[8] - m[4] * m[10],
      m[4] * m[9] - m[5] * m[8],
      m[9] * m[2] - m[10] * m[1],
      m[10] * m[0] - m[8] * m[2],
      m[8] * m[1] - m[9] * m[0],
      m[1] * m[6] - m[2] * m[5],
      m[2] * m[4] - m[0] * m[6],
      m[0] * m[5] - m[1] * m[4],
    ];
    const flip = m[0] * c[0]! + m[1] * c[1]! + m[2] * c[2]! < 0;
    for (const [k, primitive] of mesh.listPrimitives().entries()) {
      const mode = primitive.getMode();
      if (mode !== 4 && mode !== 5 && mode !== 6) {
        skipped++;
        continue;
      }
      const where = `mesh '${mesh.getName()}', primitive ${k}`;
      const position = primitive.getAttribute('POSITION');
      if (!position) throw new ModelError(file, 0, `${where} has no POSITION`);
      if (position.getElementSize() !== 3) throw new ModelError(file, 0, `${where}: POSITION is ${position.getType()}, not VEC3`);
      const normal = primitive.getAttribute('NORMAL');
      const uv = primitive.getAttribute('TEXCOORD_0');
      const base = positions.length / 3;
      const count = position.getCount();
      if (normal && (normal.getCount() < count || normal.getElementSize() !== 3))
        throw new ModelError(file, 0, `${where}: NORMAL holds ${normal.getCount()} ${normal.getType()} for ${count} positions`);
      if (uv && (uv.getCount() < count || uv.getElementSize() !== 2))
        throw new ModelError(file, 0, `${where}: TEXCOORD_0 holds ${uv.getCount()} ${uv.getType()} for ${count} positions`);
      // Instancing (one mesh under many nodes) multiplies what a small file holds: bounded.
      if (base + count > limits.vertices)
        throw new ModelError(
          file,
          0,
          `its nodes place more than ${limits.vertices} vertices (at ${where}); the reader stops there (LoadOptions.limits raises it)`,
        );
      for (let i = 0; i < count; i++) {
        position.getElement(i, p);
        positions.push(
          m[0] * p[0]! + m[4] * p[1]! + m[8] * p[2]! + m[12],
          m[1] * p[0]! + m[5] * p[1]! + m[9] * p[2]! + m[13],
          m[2] * p[0]! + m[6] * p[1]! + m[10] * p[2]! + m[14],
        );
        if (normal) {
          normal.getElement(i, n);
          const x = c[0]! * n[0]! + c[1]! * n[1]! + c[2]! * n[2]!;
          const y = c[3]! * n[0]! + c[4]! * n[1]! + c[5]! * n[2]!;
          const z = c[6]! * n[0]! + c[7]! * n[1]! + c[8]! * n[2]!;
          const l = Math.hypot(x, y, z) || 1;
          normals.push(x / l, y / l, z / l);
        } else normals.push(NaN, NaN, NaN);
        if (uv) {
          uv.getElement(i, t);
          uvs.push(t[0]!, t[1]!);
        } else uvs.push(0, 0);
      }
      const indices = primitive.getIndices();
      const list = groups.get(indexOf(primitive.getMaterial())) ?? [];
      groups.set(indexOf(primitive.getMaterial()), list);
      const corners = indices ? indices.getCount() : count;
      const at = (i: number) => {
        const v = indices ? indices.getScalar(i) : i;
        if (!Number.isInteger(v) || v < 0 || v >= count) throw new ModelError(file, 0, `${where}: index ${i} is ${v}, past its ${count} vertices`);
        return v;
      };
      // TRIANGLES (4) three corners a triangle; TRIANGLE_STRIP (5) each corner with the two before
      // it, every other one turned to keep the winding; TRIANGLE_FAN (6) each pair with the first.
      const triangleCount = mode === 4 ? Math.floor(corners / 3) : Math.max(0, corners - 2);
      if (indexTotal.count + triangleCount * 3 > 3 * limits.triangles)
        throw new ModelError(
          file,
          0,
          `its nodes place more than ${limits.triangles} triangles (at ${where}); the reader stops there (LoadOptions.limits raises it)`,
        );
      indexTotal.count += triangleCount * 3;
      for (let j = 0; j < triangleCount; j++) {
        let [a, b, d] = mode === 4 ? [at(3 * j), at(3 * j + 1), at(3 * j + 2)] : mode === 5 ? [at(j), at(j + 1), at(j + 2)] : [at(0), at(j + 1), at(j + 2)];
        if (mode === 5 && j % 2 === 1) [b, d] = [d, b];
        // A mirroring matrix turns the winding around; keep it counter-clockwise.
        if (flip) list.push(base + a, base + d, base + b);
        else list.push(base + a, base + b, base + d);
      }
    }
  });
  if (skipped) warnings.push(`${file}: ${skipped} primitive(s) of points or lines left out (only triangles are drawn)`);
  if (positions.length === 0) throw new ModelError(file, 0, 'holds no triangles in its scene');
  const meshGroups: MeshGroup[] = [...groups].filter(([, list]) => list.length > 0).map(([material, list]) => ({ material, indices: Uint32Array.from(list) }));
  const out = { positions: Float32Array.from(positions), normals: Float32Array.from(normals), uvs: Float32Array.from(uvs) };
  const filled = fillMissingNormals(out.positions, out.normals, meshGroups);
  if (filled) warnings.push(`${file}: computed normals for ${filled} of ${positions.length / 3} vertices`);
  for (let i = 0; i < out.positions.length; i++)
    if (!Number.isFinite(out.positions[i]!)) throw new ModelError(file, 0, `vertex ${Math.floor(i / 3)} has a coordinate that is not a finite number`);
  return {
    mesh: {
      name: file.replace(/\.(gltf|glb)$/i, ''),
      ...out,
      groups: meshGroups,
      materials: materials.length ? materials : [defaultMaterial()],
      bounds: computeBounds(out.positions),
      warnings,
    },
    images,
  };
}

/** The default limits (DEFAULT_GLTF_LIMITS, src/scene/parse.ts) as vertices and triangle corners. */
export const MAX_VERTICES = DEFAULT_GLTF_LIMITS.vertices;
export const MAX_INDICES = 3 * DEFAULT_GLTF_LIMITS.triangles;

/** A .gltf's JSON from its bytes; not JSON, or not an object, is a ModelError naming the file. */
export function gltfJson(bytes: Uint8Array, file: string): Record<string, unknown> {
  try {
    const json = JSON.parse(new TextDecoder().decode(bytes)) as unknown;
    if (typeof json !== 'object' || json === null || Array.isArray(json)) throw new Error('not a JSON object');
    return json as Record<string, unknown>;
  } catch (error) {
    throw new ModelError(file, 0, `is not glTF JSON (${(error as Error).message})`);
  }
}

/** The URIs a .gltf names for its buffers and images (GltfReferences): what the page must fetch. */
export function gltfReferences(bytes: Uint8Array, file: string): { buffers: (string | undefined)[]; images: (string | undefined)[] } {
  const json = gltfJson(bytes, file);
  const uris = (name: string) =>
    (Array.isArray(json[name]) ? (json[name] as { uri?: unknown }[]) : []).map((entry) =>
      typeof entry?.uri === 'string' && !entry.uri.startsWith('data:') ? entry.uri : undefined,
    );
  return { buffers: uris('buffers'), images: uris('images') };
}

/** A GLB's JSON chunk, and its BIN chunk as glTF-Transform names it ('@glb.bin', the buffer without a URI). */
function glbChunks(glb: Uint8Array): { json: never; resources: Record<string, Uint8Array<ArrayBuffer>> } {
  const view = new DataView(glb.buffer, glb.byteOffset, glb.byteLength);
  if (glb.byteLength < 20 || view.getUint32(0, true) !== 0x46546c67 || view.getUint32(4, true) !== 2) throw new Error('not a glTF 2.0 binary (no glTF header)');
  const jsonLength = view.getUint32(12, true);
  if (view.getUint32(16, true) !== 0x4e4f534a || 20 + jsonLength > glb.byteLength) throw new Error('its first chunk is not a JSON chunk within the file');
  const json = JSON.parse(new TextDecoder().decode(glb.subarray(20, 20 + jsonLength))) as never;
  const at = 20 + jsonLength;
  if (glb.byteLength < at + 8 || view.getUint32(at + 4, true) !== 0x004e4942) return { json, resources: {} };
  const binLength = view.getUint32(at, true);
  if (at + 8 + binLength > glb.byteLength) throw new Error(`its BIN chunk claims ${binLength} bytes past the file's end`);
  return { json, resources: { '@glb.bin': glb.slice(at + 8, at + 8 + binLength) } };
}

const COMPONENT_BYTES: Record<number, number> = { 5120: 1, 5121: 1, 5122: 2, 5123: 2, 5125: 4, 5126: 4 };
const TYPE_SIZE: Record<string, number> = { SCALAR: 1, VEC2: 2, VEC3: 3, VEC4: 4, MAT2: 4, MAT3: 9, MAT4: 16 };

/**
 * What is wrong with a glTF's JSON before any of it is read, or undefined: every index it holds
 * (scene, node, mesh, accessor, buffer view, buffer) names an entry that is there, every
 * accessor's count is backed by the bytes of its view (a sparse one's too), and one with no view
 * (zeros, or a sparse overlay on them) counts no more than the reader takes. A reader that trusted
 * the counts would allocate what they claim: a 700-byte file can claim 3e7 elements.
 * `bufferBytes` gives each buffer's real length (the GLB's BIN chunk, or the fetched file).
 */
export function gltfProblem(
  json: unknown,
  bufferBytes: (index: number, uri: string | undefined) => number | undefined,
  maxElements = MAX_VERTICES,
): string | undefined {
  if (typeof json !== 'object' || json === null) return 'is not a glTF JSON object';
  const g = json as Record<string, unknown>;
  const list = (name: string) => (Array.isArray(g[name]) ? (g[name] as Record<string, unknown>[]) : []);
  if (typeof (g.asset as { version?: unknown } | undefined)?.version !== 'string') return 'has no asset.version (every glTF 2.0 file names its version)';
  const index = (value: unknown, of: string, where: string) =>
    value === undefined || (Number.isInteger(value) && (value as number) >= 0 && (value as number) < list(of).length)
      ? undefined
      : `${where} is ${String(value)}, of ${list(of).length} ${of}`;
  const buffers = list('buffers');
  for (const [k, b] of buffers.entries()) {
    const uri = typeof b.uri === 'string' ? b.uri : undefined;
    let real: number | undefined;
    if (uri?.startsWith('data:')) {
      // A data: URI decodes to its bytes here: base64 that is not base64 would read as garbage.
      const comma = uri.indexOf(',');
      const base64 = comma > 0 && /;base64$/.test(uri.slice(0, comma));
      const body = uri.slice(comma + 1);
      if (!base64) return `buffers[${k}] is a data: URI that is not base64`;
      if (!/^[A-Za-z0-9+/]*={0,2}$/.test(body) || body.length % 4 === 1) return `buffers[${k}]'s data: URI holds characters that are not base64`;
      real = Math.floor((body.length * 3) / 4) - (body.endsWith('==') ? 2 : body.endsWith('=') ? 1 : 0);
    } else real = bufferBytes(k, uri);
    if (!Number.isInteger(b.byteLength) || (b.byteLength as number) < 1) return `buffers[${k}].byteLength is ${String(b.byteLength)}`;
    // EXT_meshopt_compression's fallback buffer holds nothing by design: its views decode from another.
    const fallback = (b.extensions as { EXT_meshopt_compression?: { fallback?: boolean } } | undefined)?.EXT_meshopt_compression?.fallback === true;
    if (!fallback && real !== undefined && real < (b.byteLength as number)) return `buffers[${k}] claims ${String(b.byteLength)} bytes and holds ${real}`;
  }
  for (const [k, v] of list('bufferViews').entries()) {
    const bad = index(v.buffer, 'buffers', `bufferViews[${k}].buffer`) ?? (v.buffer === undefined ? `bufferViews[${k}] names no buffer` : undefined);
    if (bad) return bad;
    const offset = (v.byteOffset as number | undefined) ?? 0;
    if (
      !Number.isInteger(offset) ||
      offset < 0 ||
      !Number.isInteger(v.byteLength) ||
      offset + (v.byteLength as number) > (buffers[v.buffer as number]!.byteLength as number)
    )
      return `bufferViews[${k}] (offset ${offset}, ${String(v.byteLength)} bytes) runs past its buffer's ${String(buffers[v.buffer as number]!.byteLength)}`;
  }
  const backed = (view: unknown, offset: unknown, count: number, elementBytes: number, where: string) => {
    const bad = index(view, 'bufferViews', `${where}.bufferView`);
    if (bad) return bad;
    const v = list('bufferViews')[view as number]!;
    const stride = (v.byteStride as number | undefined) ?? elementBytes;
    const need = ((offset as number | undefined) ?? 0) + (count - 1) * stride + elementBytes;
    return need > (v.byteLength as number) ? `${where} needs ${need} bytes of bufferViews[${String(view)}], which holds ${String(v.byteLength)}` : undefined;
  };
  for (const [k, a] of list('accessors').entries()) {
    const where = `accessors[${k}]`;
    const component = COMPONENT_BYTES[a.componentType as number];
    const size = TYPE_SIZE[a.type as string];
    if (!component) return `${where}.componentType is ${String(a.componentType)}, not one glTF defines`;
    if (!size) return `${where}.type is ${String(a.type)}, not one glTF defines`;
    if (!Number.isInteger(a.count) || (a.count as number) < 1) return `${where}.count is ${String(a.count)}`;
    const count = a.count as number;
    if (a.bufferView !== undefined) {
      const bad = backed(a.bufferView, a.byteOffset, count, component * size, where);
      if (bad) return bad;
    } else if (count > maxElements) return `${where} has no buffer view and claims ${count} elements, more than the ${maxElements} the reader takes`;
    const sparse = a.sparse as { count?: unknown; indices?: Record<string, unknown>; values?: Record<string, unknown> } | undefined;
    if (sparse) {
      if (!Number.isInteger(sparse.count) || (sparse.count as number) < 1 || (sparse.count as number) > count)
        return `${where}.sparse.count is ${String(sparse.count)}, for ${count} elements`;
      const indexBytes = COMPONENT_BYTES[sparse.indices?.componentType as number];
      if (!indexBytes) return `${where}.sparse.indices.componentType is ${String(sparse.indices?.componentType)}`;
      const bad =
        backed(sparse.indices?.bufferView, sparse.indices?.byteOffset, sparse.count as number, indexBytes, `${where}.sparse.indices`) ??
        backed(sparse.values?.bufferView, sparse.values?.byteOffset, sparse.count as number, component * size, `${where}.sparse.values`);
      if (bad) return bad;
    }
  }
  for (const [m, mesh] of list('meshes').entries()) {
    for (const [k, primitive] of ((mesh.primitives as Record<string, unknown>[] | undefined) ?? []).entries()) {
      const where = `meshes[${m}].primitives[${k}]`;
      for (const [name, accessor] of Object.entries((primitive.attributes as Record<string, unknown> | undefined) ?? {})) {
        const bad = index(accessor, 'accessors', `${where}.attributes.${name}`);
        if (bad) return bad;
      }
      const bad = index(primitive.indices, 'accessors', `${where}.indices`) ?? index(primitive.material, 'materials', `${where}.material`);
      if (bad) return bad;
    }
  }
  for (const [n, node] of list('nodes').entries()) {
    const bad =
      index(node.mesh, 'meshes', `nodes[${n}].mesh`) ??
      ((node.children as unknown[] | undefined) ?? []).map((c, i) => index(c, 'nodes', `nodes[${n}].children[${i}]`)).find(Boolean);
    if (bad) return bad;
  }
  for (const [s, scene] of list('scenes').entries()) {
    const bad = ((scene.nodes as unknown[] | undefined) ?? []).map((c, i) => index(c, 'nodes', `scenes[${s}].nodes[${i}]`)).find(Boolean);
    if (bad) return bad;
  }
  return index(g.scene, 'scenes', 'scene');
}

/** Reads a glTF model handed over by the main thread (see GltfInput); a broken one is a ModelError naming the file and what is wrong. */
export async function parseGltf(input: GltfInput): Promise<{ mesh: MeshData; images: GltfImage[] }> {
  const { file } = input;
  await MeshoptDecoder.ready;
  // The extensions that change how geometry or the base colour is read (compressed and quantized
  // meshes, texture transforms, unlit materials); others a file merely uses are dropped, and one
  // it requires that is not here fails with its name.
  const io = new WebIO()
    .registerExtensions([EXTMeshoptCompression, KHRMeshQuantization, KHRTextureTransform, KHRMaterialsUnlit])
    .registerDependencies({ 'meshopt.decoder': MeshoptDecoder });
  let document: Document;
  let json: { json: never; resources: Record<string, Uint8Array<ArrayBuffer>> };
  try {
    // A GLB's chunks read here, not by binaryToJSON, which refuses a buffer or image in a file
    // beside the GLB (valid glTF: the main thread fetched them under the reference policy).
    json = input.glb ? glbChunks(input.glb) : { json: gltfJson(input.gltf ?? new Uint8Array(), file) as never, resources: {} };
  } catch (error) {
    if (error instanceof ModelError) throw error;
    throw new ModelError(file, 0, `is not a glTF this reader can read (${(error as Error).message})`);
  }
  // The JSON checked against the bytes that back it before the reader allocates what it claims.
  const resources = { ...json.resources, ...(input.resources as Record<string, Uint8Array<ArrayBuffer>>) };
  const glbBin = json.resources['@glb.bin']?.byteLength;
  // A buffer without a URI is the GLB's BIN chunk (buffer 0 only); anywhere else it holds nothing.
  const problem = gltfProblem(
    json.json,
    (k, uri) => (uri !== undefined ? (uri.startsWith('data:') ? undefined : resources[uri]?.byteLength) : k === 0 && input.glb ? (glbBin ?? 0) : 0),
    (input.limits ?? DEFAULT_GLTF_LIMITS).vertices,
  );
  if (problem) throw new ModelError(file, 0, problem);
  try {
    document = await io.readJSON({ json: json.json, resources });
  } catch (error) {
    const reason = (error as Error).message;
    if (/draco/i.test(reason))
      throw new ModelError(
        file,
        0,
        'uses KHR_draco_mesh_compression, which this reader does not decode (meshopt-compressed and quantized meshes it does); re-export it without Draco or with EXT_meshopt_compression',
      );
    throw new ModelError(file, 0, `is not a glTF this reader can read (${reason})`);
  }
  try {
    return toMesh(document, file, [...input.warnings], input.limits ?? DEFAULT_GLTF_LIMITS);
  } catch (error) {
    if (error instanceof ModelError) throw error;
    throw new ModelError(file, 0, `could not be turned into triangles (${(error as Error).message})`);
  }
}
