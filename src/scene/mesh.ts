/**
 * Mesh data on the CPU, the form every scene takes before it reaches the GPU: flat typed arrays,
 * 32-bit indices (WebGL2 draws UNSIGNED_INT, so > 65535 vertices need no splitting), one index
 * list per material.
 */

export interface MaterialData {
  name: string;
  /** Linear RGB diffuse colour Kd, multiplied by the diffuse map when there is one. */
  diffuse: [number, number, number];
  /** Specular intensity (the mean of Ks). */
  specular: number;
  /** Blinn-Phong exponent Ns. */
  shininess: number;
  /** Diffuse map file name, relative to the MTL file, as the MTL wrote it. */
  diffuseMap?: string;
}

export interface MeshGroup {
  material: number;
  indices: Uint32Array;
}

export interface Bounds {
  min: [number, number, number];
  max: [number, number, number];
}

export interface MeshData {
  name: string;
  positions: Float32Array;
  normals: Float32Array;
  uvs: Float32Array;
  groups: MeshGroup[];
  materials: MaterialData[];
  bounds: Bounds;
  /** Problems that were worked around (a missing MTL, a missing texture, computed normals). */
  warnings: string[];
}

/** The material a mesh gets when its file names none: light grey, a little specular. */
export function defaultMaterial(name = 'default'): MaterialData {
  return { name, diffuse: [0.8, 0.8, 0.8], specular: 0.1, shininess: 32 };
}

/** The axis-aligned bounds of a flat xyz position array. */
export function computeBounds(positions: Float32Array): Bounds {
  const min: [number, number, number] = [Infinity, Infinity, Infinity];
  const max: [number, number, number] = [-Infinity, -Infinity, -Infinity];
  for (let i = 0; i < positions.length; i += 3) {
    for (let c = 0; c < 3; c++) {
      const value = positions[i + c]!;
      if (value < min[c]!) min[c] = value;
      if (value > max[c]!) max[c] = value;
    }
  }
  return { min, max };
}

/** Centre and radius of the bounding sphere around the bounds' box. */
export function boundingSphere(bounds: Bounds): { center: [number, number, number]; radius: number } {
  const center = [0, 1, 2].map((c) => (bounds.min[c]! + bounds.max[c]!) / 2) as [number, number, number];
  const radius = Math.hypot(...[0, 1, 2].map((c) => (bounds.max[c]! - bounds.min[c]!) / 2));
  return { center, radius };
}

/**
 * The AO radius r a model of these bounds starts with: a tenth of its bounding sphere's radius, to
 * two significant digits. The study's rule for every scene without a radius of its own, and the
 * demo's for a loaded model: AO reaches about as far, relative to the model, whatever its units.
 */
export function aoRadiusFor(bounds: Bounds): number {
  return Number((0.1 * boundingSphere(bounds).radius).toPrecision(2));
}

/**
 * Normalises every normal, and fills those of vertices whose normal is missing, NaN or zero with the area-weighted sum
 * of the normals of the triangles that use them (the cross product's length is twice the area,
 * so zero-area faces add nothing). Returns how many vertices it filled.
 */
export function fillMissingNormals(positions: Float32Array, normals: Float32Array, groups: readonly MeshGroup[]): number {
  const vertexCount = positions.length / 3;
  const needs = new Uint8Array(vertexCount);
  let missing = 0;
  for (let v = 0; v < vertexCount; v++) {
    const x = normals[v * 3]!,
      y = normals[v * 3 + 1]!,
      z = normals[v * 3 + 2]!;
    const length = Math.hypot(x, y, z);
    if (!(length > 1e-12) || !Number.isFinite(length)) {
      needs[v] = 1;
      missing++;
      normals[v * 3] = normals[v * 3 + 1] = normals[v * 3 + 2] = 0;
    } else if (length !== 1) {
      // Files store normals to a few digits; make them unit so every consumer can rely on it.
      normals[v * 3] = x / length;
      normals[v * 3 + 1] = y / length;
      normals[v * 3 + 2] = z / length;
    }
  }
  if (missing === 0) return 0;
  // Summed in double precision: the cross products of far-apart float32 vertices overflow float32.
  const sums = new Float64Array(vertexCount * 3);
  for (const group of groups) {
    const indices = group.indices;
    for (let i = 0; i + 2 < indices.length; i += 3) {
      const a = indices[i]!,
        b = indices[i + 1]!,
        c = indices[i + 2]!;
      if (!needs[a] && !needs[b] && !needs[c]) continue;
      const ax = positions[a * 3]!,
        ay = positions[a * 3 + 1]!,
        az = positions[a * 3 + 2]!;
      const e1x = positions[b * 3]! - ax,
        e1y = positions[b * 3 + 1]! - ay,
        e1z = positions[b * 3 + 2]! - az;
      const e2x = positions[c * 3]! - ax,
        e2y = positions[c * 3 + 1]! - ay,
        e2z = positions[c * 3 + 2]! - az;
      const nx = e1y * e2z - e1z * e2y,
        ny = e1z * e2x - e1x * e2z,
        nz = e1x * e2y - e1y * e2x;
      for (const v of [a, b, c]) {
        if (!needs[v]) continue;
        sums[v * 3] = sums[v * 3]! + nx;
        sums[v * 3 + 1] = sums[v * 3 + 1]! + ny;
        sums[v * 3 + 2] = sums[v * 3 + 2]! + nz;
      }
    }
  }
  for (let v = 0; v < vertexCount; v++) {
    if (!needs[v]) continue;
    const length = Math.hypot(sums[v * 3]!, sums[v * 3 + 1]!, sums[v * 3 + 2]!);
    if (length > 0 && Number.isFinite(length)) {
      normals[v * 3] = sums[v * 3]! / length;
      normals[v * 3 + 1] = sums[v * 3 + 1]! / length;
      normals[v * 3 + 2] = sums[v * 3 + 2]! / length;
    } else {
      // Only degenerate faces use this vertex: any unit vector will do, it covers no pixels.
      normals[v * 3 + 1] = 1;
    }
  }
  return missing;
}

/**
 * The index of the first value that is not finite in float32 (a number within double's range
 * but past float32's, 1e39 say, is stored as Infinity), or -1.
 */
export function firstNonFinite(values: Float32Array): number {
  for (let i = 0; i < values.length; i++) if (!Number.isFinite(values[i]!)) return i;
  return -1;
}

/**
 * `indices` without its zero-area triangles (a repeated corner, or three corners on one line):
 * they cover no pixel, and their normal is undefined, so they would only spoil the normals
 * computed around them. A triangle counts as zero-area when twice its area is at most 1e-12
 * times its longest edge squared (an angle under about 1e-12 radians).
 */
export function dropZeroAreaTriangles(positions: ArrayLike<number>, indices: ArrayLike<number>): { indices: Uint32Array; dropped: number } {
  const kept: number[] = [];
  let dropped = 0;
  for (let t = 0; t + 2 < indices.length; t += 3) {
    const [a, b, c] = [indices[t]! * 3, indices[t + 1]! * 3, indices[t + 2]! * 3];
    const e1 = [positions[b]! - positions[a]!, positions[b + 1]! - positions[a + 1]!, positions[b + 2]! - positions[a + 2]!];
    const e2 = [positions[c]! - positions[a]!, positions[c + 1]! - positions[a + 1]!, positions[c + 2]! - positions[a + 2]!];
    const e3 = [e2[0]! - e1[0]!, e2[1]! - e1[1]!, e2[2]! - e1[2]!];
    const cross = Math.hypot(e1[1]! * e2[2]! - e1[2]! * e2[1]!, e1[2]! * e2[0]! - e1[0]! * e2[2]!, e1[0]! * e2[1]! - e1[1]! * e2[0]!);
    const longest = Math.max(Math.hypot(...e1), Math.hypot(...e2), Math.hypot(...e3));
    if (!(cross > 1e-12 * longest * longest)) {
      dropped++;
      continue;
    }
    kept.push(indices[t]!, indices[t + 1]!, indices[t + 2]!);
  }
  return { indices: Uint32Array.from(kept), dropped };
}

/** Triangle count over all groups. */
export function triangleCount(mesh: MeshData): number {
  return mesh.groups.reduce((sum, group) => sum + group.indices.length / 3, 0);
}

/** What an app hands over to draw through the full pipeline. */
export interface MeshArrays {
  positions: ArrayLike<number>;
  /** Triangle list; omitted, every three positions are a triangle. */
  indices?: ArrayLike<number>;
  /** Per-vertex normals; omitted (or partly NaN), they are computed from the triangles. */
  normals?: ArrayLike<number>;
  uvs?: ArrayLike<number>;
  material?: Partial<MaterialData>;
  name?: string;
}

/** The default material with an app's fields over it, each checked (a colour of three numbers in [0, 1], numbers >= 0, a string map). */
function checkedMaterial(name: string, material: Partial<MaterialData> | undefined): MaterialData {
  const out = defaultMaterial(name);
  if (material === undefined) return out;
  const where = `alchemy-ao: meshFromArrays '${name}': material`;
  if (typeof material !== 'object' || material === null) throw new TypeError(`${where} must be an object, got ${material === null ? 'null' : typeof material}`);
  const known = ['name', 'diffuse', 'specular', 'shininess', 'diffuseMap'];
  for (const key of Object.keys(material)) if (!known.includes(key)) throw new TypeError(`${where} has no field '${key}' (fields: ${known.join(', ')})`);
  const { diffuse, specular, shininess, diffuseMap } = material;
  if (material.name !== undefined) {
    if (typeof material.name !== 'string') throw new TypeError(`${where}.name must be a string`);
    out.name = material.name;
  }
  if (diffuse !== undefined) {
    if (!Array.isArray(diffuse) || diffuse.length !== 3) throw new TypeError(`${where}.diffuse must be [r, g, b]`);
    for (let c = 0; c < 3; c++)
      if (typeof diffuse[c] !== 'number' || !(diffuse[c]! >= 0 && diffuse[c]! <= 1))
        throw new RangeError(`${where}.diffuse[${c}] = ${String(diffuse[c])} must be a number in [0, 1]`);
    out.diffuse = [diffuse[0]!, diffuse[1]!, diffuse[2]!];
  }
  for (const [key, value] of [
    ['specular', specular],
    ['shininess', shininess],
  ] as const) {
    if (value === undefined) continue;
    if (typeof value !== 'number' || !Number.isFinite(value) || value < 0)
      throw new RangeError(`${where}.${key} = ${String(value)} must be a finite number >= 0`);
    out[key] = value;
  }
  if (diffuseMap !== undefined) {
    if (typeof diffuseMap !== 'string') throw new TypeError(`${where}.diffuseMap must be a string (the name in the ImageMap)`);
    out.diffuseMap = diffuseMap;
  }
  return out;
}

/**
 * Mesh data from plain arrays, checked: a wrong length is a TypeError, an index out of range or
 * a non-finite coordinate a RangeError, each naming the array and the position.
 */
export function meshFromArrays(arrays: MeshArrays): MeshData {
  const name = arrays.name ?? 'mesh';
  const positions = Float32Array.from(arrays.positions ?? []);
  if (positions.length === 0 || positions.length % 3 !== 0)
    throw new TypeError(`alchemy-ao: meshFromArrays '${name}': positions must hold 3 numbers per vertex, got ${positions.length}`);
  const bad = positions.findIndex((v) => !Number.isFinite(v));
  if (bad >= 0) throw new RangeError(`alchemy-ao: meshFromArrays '${name}': positions[${bad}] is ${positions[bad]}`);
  const vertexCount = positions.length / 3;
  // Checked as given, before the Uint32 copy: the copy would turn -1 into 4294967295, 1.9 into
  // 1, NaN into 0 and 2^32 + 2 into 2, and a wrong index would pass as another.
  const given = arrays.indices;
  if (given) {
    if (given.length % 3 !== 0) throw new TypeError(`alchemy-ao: meshFromArrays '${name}': indices must hold 3 per triangle, got ${given.length}`);
    for (let k = 0; k < given.length; k++) {
      const i = given[k];
      if (typeof i !== 'number' || !Number.isInteger(i) || i < 0 || i >= vertexCount)
        throw new RangeError(
          `alchemy-ao: meshFromArrays '${name}': indices[${k}] = ${String(i)} is not a vertex index (an integer in [0, ${vertexCount - 1}])`,
        );
    }
  }
  const indices = given ? Uint32Array.from(given) : Uint32Array.from({ length: vertexCount }, (_, i) => i);
  const check = (array: ArrayLike<number> | undefined, size: number, what: string) => {
    if (array && array.length !== vertexCount * size)
      throw new TypeError(`alchemy-ao: meshFromArrays '${name}': ${what} must hold ${size} numbers per vertex (${vertexCount * size}), got ${array.length}`);
  };
  check(arrays.normals, 3, 'normals');
  check(arrays.uvs, 2, 'uvs');
  const normals = arrays.normals ? Float32Array.from(arrays.normals) : new Float32Array(vertexCount * 3).fill(NaN);
  const groups = [{ material: 0, indices }];
  const filled = fillMissingNormals(positions, normals, groups);
  return {
    name,
    positions,
    normals,
    uvs: arrays.uvs ? Float32Array.from(arrays.uvs) : new Float32Array(vertexCount * 2),
    groups,
    materials: [checkedMaterial(name, arrays.material)],
    bounds: computeBounds(positions),
    warnings: filled > 0 && arrays.normals ? [`${name}: computed normals for ${filled} of ${vertexCount} vertices`] : [],
  };
}

/**
 * Several meshes as one, each moved by its column-major model matrix (rigid or uniformly scaled:
 * normals are turned by the matrix's 3 x 3), materials kept per part. For tools that need the
 * world-space geometry of a frame (the study's ray tracer); the renderer draws each part with its
 * own matrix instead.
 */
export function mergeMeshes(name: string, parts: readonly { mesh: MeshData; model?: ArrayLike<number> }[]): MeshData {
  const count = parts.reduce((n, p) => n + p.mesh.positions.length / 3, 0);
  const positions = new Float32Array(count * 3);
  const normals = new Float32Array(count * 3);
  const uvs = new Float32Array(count * 2);
  const groups: MeshGroup[] = [];
  const materials: MaterialData[] = [];
  let vertex = 0;
  for (const { mesh, model } of parts) {
    const m = model ?? [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1];
    for (let i = 0; i < mesh.positions.length / 3; i++) {
      const [x, y, z] = [mesh.positions[3 * i]!, mesh.positions[3 * i + 1]!, mesh.positions[3 * i + 2]!];
      const [nx, ny, nz] = [mesh.normals[3 * i]!, mesh.normals[3 * i + 1]!, mesh.normals[3 * i + 2]!];
      for (let c = 0; c < 3; c++) {
        positions[3 * (vertex + i) + c] = m[c]! * x + m[4 + c]! * y + m[8 + c]! * z + m[12 + c]!;
        normals[3 * (vertex + i) + c] = m[c]! * nx + m[4 + c]! * ny + m[8 + c]! * nz;
      }
    }
    uvs.set(mesh.uvs, vertex * 2);
    for (const group of mesh.groups) groups.push({ material: materials.length + group.material, indices: group.indices.map((index) => index + vertex) });
    materials.push(...mesh.materials);
    vertex += mesh.positions.length / 3;
  }
  return { name, positions, normals, uvs, groups, materials, bounds: computeBounds(positions), warnings: [] };
}

/** Every material group's indices, back to back: the mesh's triangles as one list. */
export function meshIndices(mesh: MeshData): Uint32Array {
  const indices = new Uint32Array(mesh.groups.reduce((n, g) => n + g.indices.length, 0));
  let at = 0;
  for (const group of mesh.groups) {
    indices.set(group.indices, at);
    at += group.indices.length;
  }
  return indices;
}
