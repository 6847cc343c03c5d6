/**
 * OBJ + MTL to {@link MeshData}, through webgl-obj-loader, with what that loader does not do
 * done around it (../shared/models/SOURCES.md lists the cases):
 *
 * - before it: every line is checked and rewritten into the form the loader reads correctly:
 *   negative (relative) face indices resolved to absolute ones (the loader would read them as
 *   absolute and dedupe `-4` in one face with `-4` in another), indices range-checked, corners
 *   without a normal written `v/vt/` (the loader reads the last field of `v/vt` as a normal),
 *   vertex lines cut to three numbers (a fourth `w` or a colour would shift its stride), faces
 *   before any `usemtl` given a material of their own;
 * - after it: one Uint32 index list per material (`indicesPerMaterial`, not `indices`, which is
 *   only the last material's), normals computed where the file has none.
 *
 * Errors name the file and the 1-based line. Pure: no DOM, no GL, runs in Node.
 */
import * as objLoaderModule from 'webgl-obj-loader';
import {
  computeBounds,
  defaultMaterial,
  dropZeroAreaTriangles,
  fillMissingNormals,
  firstNonFinite,
  type MaterialData,
  type MeshData,
  type MeshGroup,
} from './mesh.js';

// webgl-obj-loader ships a UMD bundle: Vite exposes its exports as named ones, Node's ESM
// loader only as `default`. Take whichever is there.
const objLoader = ((objLoaderModule as unknown as { default?: typeof objLoaderModule }).default ?? objLoaderModule) as typeof objLoaderModule;

/** A model file that cannot be read. `file` and `line` (1-based; 0 when no line applies) say where. */
export class ModelError extends Error {
  constructor(
    readonly file: string,
    readonly line: number,
    readonly reason: string,
  ) {
    super(line > 0 ? `${file}:${line}: ${reason}` : `${file}: ${reason}`);
    this.name = 'ModelError';
  }
}

/** The name the loader gives faces that come before any `usemtl`. */
export const UNNAMED_MATERIAL = '__alchemy_ao_default__';

/**
 * The token the loader sees for the i-th material name. webgl-obj-loader keys plain objects by
 * material name, so a name such as `constructor` or `__proto__` would reach Object.prototype;
 * every name goes to the loader as a token of this form and comes back by its index.
 */
export const materialToken = (i: number) => `alchemy_ao_material_${i}`;
const TOKEN = /^alchemy_ao_material_(\d+)$/;

/**
 * A material name as `newmtl` and `usemtl` give it: the rest of the line after the keyword, with
 * spaces and tabs (only) trimmed. One rule on both sides, so a name with any other character in
 * it (U+2028, which JavaScript's regular expressions and trim() take for a line end, a
 * no-break space, two spaces in a row) names the same material in the OBJ and in the MTL.
 */
const MATERIAL_LINE = { newmtl: /^[ \t]*newmtl(?:[ \t]+([^\r\n]*?))?[ \t]*\r?$/, usemtl: /^[ \t]*usemtl(?:[ \t]+([^\r\n]*?))?[ \t]*\r?$/ };
function materialName(line: string, keyword: 'newmtl' | 'usemtl'): string | undefined {
  const m = MATERIAL_LINE[keyword].exec(line);
  return m ? (m[1] ?? '') : undefined;
}

/** Rewrites `newmtl` names to tokens (so any name a user can write is safe in the loader), and returns the names by token. */
function tokenizeMaterials(source: string): { text: string; names: string[] } {
  const names: string[] = [];
  const text = source
    .split('\n')
    .map((line) => {
      const name = materialName(line, 'newmtl');
      if (name === undefined || name === '') return line;
      names.push(name);
      return `newmtl ${materialToken(names.length - 1)}${line.endsWith('\r') ? '\r' : ''}`;
    })
    .join('\n');
  return { text, names };
}

export interface PreparedObj {
  /** The OBJ rewritten for webgl-obj-loader (see the module comment). */
  text: string;
  /** The material names as the file wrote them, by the token the rewritten text uses for each (materialToken). */
  materials: string[];
  /** `mtllib` names in order of appearance. */
  materialLibraries: string[];
  counts: { v: number; vt: number; vn: number; f: number };
}

function parseNumbers(fields: string[], count: number, file: string, line: number, what: string): string {
  if (fields.length < count) throw new ModelError(file, line, `${what} needs ${count} numbers, found ${fields.length}`);
  const out: string[] = [];
  for (let i = 0; i < count; i++) {
    const value = Number(fields[i]);
    if (!Number.isFinite(value)) throw new ModelError(file, line, `${what} has a non-finite number '${fields[i]}'`);
    out.push(fields[i]!);
  }
  return out.join(' ');
}

function resolveIndex(field: string, count: number, file: string, line: number, what: string): number {
  if (!/^[+-]?\d+$/.test(field)) throw new ModelError(file, line, `face ${what} index '${field}' is not an integer`);
  const index = Number(field);
  const absolute = index < 0 ? count + index + 1 : index;
  if (index === 0 || absolute < 1 || absolute > count) {
    throw new ModelError(file, line, `face ${what} index ${field} is out of range (${count} ${what === 'vertex' ? 'vertices' : `${what}s`} defined so far)`);
  }
  return absolute;
}

/**
 * Validates and rewrites OBJ text for webgl-obj-loader.
 * @throws ModelError with the file and line of the first problem.
 */
export function prepareObj(source: string, file: string): PreparedObj {
  if (source.includes('\u0000')) throw new ModelError(file, 0, 'is binary, not OBJ text');
  const lines = source.split(/\r?\n|\r/);
  const out: string[] = [];
  const materialLibraries: string[] = [];
  const counts = { v: 0, vt: 0, vn: 0, f: 0 };
  let sawMaterial = false;
  let facesWithoutMaterial = false;
  const materials: string[] = [];
  // A Map, not indexOf: a file with 10^5 distinct names must not take 10^10 comparisons.
  const tokens = new Map<string, string>();
  const tokenOf = (name: string) => {
    let token = tokens.get(name);
    if (token === undefined) tokens.set(name, (token = materialToken(materials.push(name) - 1)));
    return token;
  };
  for (let i = 0; i < lines.length; i++) {
    const lineNo = i + 1;
    const line = lines[i]!.trim();
    if (line === '' || line.startsWith('#')) continue;
    const fields = line.split(/\s+/);
    const keyword = fields.shift()!;
    switch (keyword) {
      case 'v':
        out.push(`v ${parseNumbers(fields, 3, file, lineNo, 'vertex')}`);
        counts.v++;
        break;
      case 'vn':
        out.push(`vn ${parseNumbers(fields, 3, file, lineNo, 'normal')}`);
        counts.vn++;
        break;
      case 'vt':
        out.push(`vt ${parseNumbers(fields.length >= 2 ? fields : [...fields, '0'], 2, file, lineNo, 'texture coordinate')}`);
        counts.vt++;
        break;
      case 'f': {
        if (fields.length < 3) throw new ModelError(file, lineNo, `face has ${fields.length} corners, needs at least 3`);
        const corners = fields.map((corner) => {
          const parts = corner.split('/');
          if (parts.length > 3) throw new ModelError(file, lineNo, `face corner '${corner}' has more than three fields`);
          const v = resolveIndex(parts[0] ?? '', counts.v, file, lineNo, 'vertex');
          const vt = parts[1] ? resolveIndex(parts[1], counts.vt, file, lineNo, 'texture coordinate') : '';
          const vn = parts[2] ? resolveIndex(parts[2], counts.vn, file, lineNo, 'normal') : '';
          return `${v}/${vt}/${vn}`;
        });
        if (!sawMaterial) facesWithoutMaterial = true;
        out.push(`f ${corners.join(' ')}`);
        counts.f++;
        break;
      }
      case 'usemtl':
        sawMaterial = true;
        out.push(`usemtl ${tokenOf(materialName(lines[i]!, 'usemtl') || UNNAMED_MATERIAL)}`);
        break;
      case 'mtllib':
        if (fields.length === 0) throw new ModelError(file, lineNo, 'mtllib names no file');
        materialLibraries.push(...fields);
        break;
      default:
        // o, g, s, l, p and anything else: nothing the loader or the renderer uses.
        break;
    }
  }
  if (counts.f === 0) throw new ModelError(file, 0, counts.v === 0 ? 'has no vertices and no faces (is it an OBJ file?)' : 'has no faces');
  if (facesWithoutMaterial) out.unshift(`usemtl ${tokenOf(UNNAMED_MATERIAL)}`);
  return { text: out.join('\n'), materials, materialLibraries, counts };
}

function mean(values: readonly number[] | undefined): number {
  if (!values || values.length === 0) return 0;
  return values.reduce((a, b) => a + b, 0) / values.length;
}

/**
 * Reads MTL text into materials by name. Unparseable numbers fall back to the default material's
 * values with a warning, so a damaged MTL never loses the geometry.
 */
export function parseMtl(source: string, file: string, warnings: string[]): Map<string, MaterialData> {
  if (source.includes('\u0000')) throw new ModelError(file, 0, 'is binary, not MTL text');
  const originalWarn = console.warn;
  let library: InstanceType<typeof objLoader.MaterialLibrary>;
  // The loader console.warn()s on directives it does not know (Tr, Ke); collect them instead.
  console.warn = (...args: unknown[]) => warnings.push(`${file}: ${args.map(String).join(' ')}`);
  const { text, names } = tokenizeMaterials(source);
  try {
    library = new objLoader.MaterialLibrary(text);
  } catch (error) {
    // The loader throws TypeErrors on some damaged directives: a bad MTL costs colours, not geometry.
    warnings.push(`${file}: could not be read (${(error as Error).message}); its materials are grey`);
    return new Map();
  } finally {
    console.warn = originalWarn;
  }
  const materials = new Map<string, MaterialData>();
  for (const [token, material] of Object.entries(library.materials)) {
    const index = TOKEN.exec(token)?.[1];
    if (index === undefined) continue;
    const name = names[Number(index)]!;
    const fallback = defaultMaterial(name);
    const kd = material.diffuse as number[] | undefined;
    const diffuse = kd && kd.length >= 3 && kd.every(Number.isFinite) ? ([kd[0], kd[1], kd[2]] as [number, number, number]) : fallback.diffuse;
    if (diffuse === fallback.diffuse) warnings.push(`${file}: material '${name}' has no valid Kd; using grey`);
    const ks = mean(material.specular as number[] | undefined);
    const ns = Number(material.specularExponent);
    const map = material.mapDiffuse?.filename;
    materials.set(name, {
      name,
      diffuse: diffuse.map((c) => Math.min(1, Math.max(0, c))) as [number, number, number],
      specular: Number.isFinite(ks) ? Math.min(1, Math.max(0, ks)) : fallback.specular,
      shininess: Number.isFinite(ns) && ns > 0 ? ns : fallback.shininess,
      ...(map ? { diffuseMap: map } : {}),
    });
  }
  return materials;
}

export interface ObjInput {
  obj: string;
  objFile: string;
  /** MTL text per library name the OBJ asked for (or that was found by the OBJ's own name). */
  mtl?: { text: string; file: string }[];
  /** Problems found while fetching, carried into the result's warnings. */
  warnings?: string[];
}

/**
 * Parses an OBJ (and its MTL files) into mesh data.
 * @throws ModelError for anything that loses geometry; everything else becomes a warning.
 */
export function parseObj(input: ObjInput): MeshData {
  const warnings = [...(input.warnings ?? [])];
  const prepared = prepareObj(input.obj, input.objFile);
  const library = new Map<string, MaterialData>();
  for (const mtl of input.mtl ?? []) for (const [name, material] of parseMtl(mtl.text, mtl.file, warnings)) library.set(name, material);

  let mesh: InstanceType<typeof objLoader.Mesh>;
  try {
    mesh = new objLoader.Mesh(prepared.text);
  } catch (error) {
    throw new ModelError(input.objFile, 0, `webgl-obj-loader failed: ${(error as Error).message}`);
  }
  const vertexCount = mesh.vertices.length / 3;
  const positions = Float32Array.from(mesh.vertices);
  const bad = firstNonFinite(positions);
  if (bad >= 0) throw new ModelError(input.objFile, 0, `a vertex has a coordinate outside the float32 range (${mesh.vertices[bad]})`);
  const normals = new Float32Array(vertexCount * 3);
  if (mesh.vertexNormals.length === vertexCount * 3) normals.set(mesh.vertexNormals);
  else normals.fill(NaN);
  const uvs = new Float32Array(vertexCount * 2);
  if (mesh.textures.length === vertexCount * 2) {
    uvs.set(mesh.textures);
    // Corners without a vt read NaN: give them (0, 0).
    for (let i = 0; i < uvs.length; i++) if (!Number.isFinite(uvs[i]!)) uvs[i] = 0;
  }

  const materials: MaterialData[] = [];
  const groups: MeshGroup[] = [];
  // The loader's material names are prepareObj's tokens: back to the names the file wrote.
  const nameOf = (token: string | undefined) => prepared.materials[Number(TOKEN.exec(token ?? '')?.[1] ?? NaN)] ?? UNNAMED_MATERIAL;
  let dropped = 0;
  mesh.indicesPerMaterial.forEach((raw, i) => {
    const kept = dropZeroAreaTriangles(positions, raw);
    dropped += kept.dropped;
    const indices = kept.indices;
    if (indices.length === 0) return;
    const name = nameOf(mesh.materialNames[i]);
    let material = library.get(name);
    if (!material) {
      if (name !== UNNAMED_MATERIAL) warnings.push(`${input.objFile}: material '${name}' is not defined in any MTL; using grey`);
      material = defaultMaterial(name);
    }
    materials.push(material);
    groups.push({ material: materials.length - 1, indices });
  });
  if (groups.length === 0) throw new ModelError(input.objFile, 0, `has no faces of non-zero area (${dropped} zero-area faces)`);
  if (dropped > 0) warnings.push(`${input.objFile}: dropped ${dropped} zero-area face${dropped === 1 ? '' : 's'}`);

  const filled = fillMissingNormals(positions, normals, groups);
  if (filled > 0) warnings.push(`${input.objFile}: computed normals for ${filled} of ${vertexCount} vertices`);
  return {
    name: input.objFile.replace(/^.*[\\/]/, '').replace(/\.obj$/i, ''),
    positions,
    normals,
    uvs,
    groups,
    materials,
    bounds: computeBounds(positions),
    warnings,
  };
}
