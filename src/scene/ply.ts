/**
 * Stanford PLY (ASCII) to mesh data: the format the Stanford scanning repository ships the
 * dragon and the bunny in. Vertex x, y, z (and nx, ny, nz when present) are read; other vertex
 * properties are skipped; faces are index lists, fan-triangulated. Binary PLY is refused with a
 * clear error rather than guessed at. Every error is a {@link ModelError} with file and line.
 */
import { computeBounds, defaultMaterial, dropZeroAreaTriangles, fillMissingNormals, type MeshData } from './mesh.js';
import { ModelError } from './obj.js';

interface Element {
  name: string;
  count: number;
  /** Scalar property names in order, or a list property (its name). */
  properties: { name: string; list: boolean }[];
}

/** Parses an ASCII PLY file; `file` names it in errors and warnings. */
export function parsePly(source: string, file: string): MeshData {
  const lines = source.split(/\r?\n/);
  if (lines[0]?.trim() !== 'ply') throw new ModelError(file, 1, "not a PLY file (the first line must be 'ply')");
  const elements: Element[] = [];
  let format = '';
  let line = 1;
  for (; line < lines.length; line++) {
    const words = lines[line]!.trim().split(/\s+/);
    if (words[0] === 'end_header') break;
    if (words[0] === 'format') format = words[1] ?? '';
    else if (words[0] === 'element') {
      const count = Number(words[2]);
      if (!Number.isInteger(count) || count < 0) throw new ModelError(file, line + 1, `element '${words[1]}' has a bad count '${words[2]}'`);
      elements.push({ name: words[1] ?? '', count, properties: [] });
    } else if (words[0] === 'property') {
      const element = elements[elements.length - 1];
      if (!element) throw new ModelError(file, line + 1, 'property before any element');
      element.properties.push(words[1] === 'list' ? { name: words[4] ?? '', list: true } : { name: words[2] ?? '', list: false });
    }
  }
  if (line >= lines.length) throw new ModelError(file, lines.length, 'no end_header');
  if (format !== 'ascii') throw new ModelError(file, 2, `format '${format}' is not supported: only ASCII PLY is read (convert binary PLY to ASCII)`);
  const vertex = elements.find((e) => e.name === 'vertex');
  const face = elements.find((e) => e.name === 'face');
  if (!vertex || !face) throw new ModelError(file, line + 1, 'needs a vertex and a face element');
  const column = (name: string) => vertex.properties.findIndex((p) => p.name === name);
  const [x, y, z, nx, ny, nz] = ['x', 'y', 'z', 'nx', 'ny', 'nz'].map(column) as [number, number, number, number, number, number];
  if (x < 0 || y < 0 || z < 0) throw new ModelError(file, line + 1, 'the vertex element has no x, y, z');
  const hasNormals = nx >= 0 && ny >= 0 && nz >= 0;
  const faceList = face.properties.findIndex((p) => p.list && (p.name === 'vertex_indices' || p.name === 'vertex_index'));
  if (faceList < 0) throw new ModelError(file, line + 1, 'the face element has no vertex_indices list');

  const positions = new Float32Array(vertex.count * 3);
  const normals = new Float32Array(vertex.count * 3).fill(NaN);
  const triangles: number[] = [];
  let at = line + 1;
  const next = (what: string): number[] => {
    while (at < lines.length && lines[at]!.trim() === '') at++;
    if (at >= lines.length) throw new ModelError(file, at, `ends before ${what}`);
    const values = lines[at]!.trim().split(/\s+/).map(Number);
    if (values.some((v) => !Number.isFinite(v))) throw new ModelError(file, at + 1, `${what}: not a number in '${lines[at]!.trim()}'`);
    at++;
    return values;
  };
  for (const element of elements) {
    for (let i = 0; i < element.count; i++) {
      const values = next(`${element.name} ${i}`);
      if (element === vertex) {
        positions.set([values[x]!, values[y]!, values[z]!], i * 3);
        if (hasNormals) normals.set([values[nx]!, values[ny]!, values[nz]!], i * 3);
      } else if (element === face) {
        // Scalars before the list are skipped; the list is its count, then the indices.
        const start = faceList;
        const n = values[start]!;
        const indices = values.slice(start + 1, start + 1 + n);
        if (indices.length !== n || n < 3) throw new ModelError(file, at, `face ${i} has ${indices.length} of its ${n} indices (needs at least 3)`);
        const bad = indices.find((v) => !Number.isInteger(v) || v < 0 || v >= vertex.count);
        if (bad !== undefined) throw new ModelError(file, at, `face ${i}: index ${bad} is out of range (${vertex.count} vertices)`);
        for (let k = 1; k + 1 < n; k++) triangles.push(indices[0]!, indices[k]!, indices[k + 1]!);
      }
    }
  }
  const { indices, dropped } = dropZeroAreaTriangles(positions, triangles);
  if (indices.length === 0) throw new ModelError(file, 0, `has no faces of non-zero area (${dropped} zero-area faces)`);
  const groups = [{ material: 0, indices }];
  const filled = fillMissingNormals(positions, normals, groups);
  const name = file.replace(/\.ply$/i, '');
  return {
    name,
    positions,
    normals,
    uvs: new Float32Array(vertex.count * 2),
    groups,
    materials: [defaultMaterial(name)],
    bounds: computeBounds(positions),
    warnings: [
      ...(filled > 0 && hasNormals ? [`${file}: computed normals for ${filled} of ${vertex.count} vertices`] : []),
      ...(dropped > 0 ? [`${file}: dropped ${dropped} zero-area face${dropped === 1 ? '' : 's'}`] : []),
    ],
  };
}
