/**
 * Stanford PLY to mesh data, ASCII or binary (little- or big-endian): the format the Stanford
 * scanning repository ships the dragon and the bunny in. Vertex x, y, z (and nx, ny, nz when
 * present) are read; other properties are skipped; faces are index lists, fan-triangulated.
 * Every error is a {@link ModelError}: with the line for the header and ASCII data, with the
 * byte offset for binary data. A count the data cannot hold is refused before anything is
 * allocated, and every row must take room in the file (an element with rows but no properties is
 * refused), so the work is bounded by the file's size whatever its header claims.
 */
import { computeBounds, defaultMaterial, dropZeroAreaTriangles, fillMissingNormals, firstNonFinite, type MeshData } from './mesh.js';
import { ModelError } from './obj.js';

/** Bytes of each scalar type, by both of its PLY names. */
const TYPE_SIZE: Record<string, number> = {
  char: 1,
  int8: 1,
  uchar: 1,
  uint8: 1,
  short: 2,
  int16: 2,
  ushort: 2,
  uint16: 2,
  int: 4,
  int32: 4,
  uint: 4,
  uint32: 4,
  float: 4,
  float32: 4,
  double: 8,
  float64: 8,
};

interface Property {
  name: string;
  /** The scalar's type, or a list's item type. */
  type: string;
  /** A list's count type; absent for a scalar. */
  countType?: string;
}

interface Element {
  name: string;
  count: number;
  properties: Property[];
  /** The header line that declares it, for errors. */
  line: number;
}

interface Header {
  format: 'ascii' | 'binary_little_endian' | 'binary_big_endian';
  elements: Element[];
  /** Header lines, for ASCII data's line numbers. */
  lines: number;
}

function parseHeader(text: string, file: string): Header {
  const lines = text.split(/\r?\n/);
  if (lines[0]?.trim() !== 'ply') throw new ModelError(file, 1, "not a PLY file (the first line must be 'ply')");
  const elements: Element[] = [];
  let format = '';
  for (let i = 1; i < lines.length; i++) {
    const words = lines[i]!.trim().split(/\s+/);
    const at = i + 1;
    if (words[0] === 'end_header') {
      if (format !== 'ascii' && format !== 'binary_little_endian' && format !== 'binary_big_endian')
        throw new ModelError(file, 2, `format '${format}' is not a PLY format (ascii, binary_little_endian, binary_big_endian)`);
      // A row of no properties takes no bytes, so no size check could bound how many there are.
      const empty = elements.find((e) => e.count > 0 && e.properties.length === 0);
      if (empty) throw new ModelError(file, empty.line, `element '${empty.name}' has ${empty.count} rows but no properties`);
      return { format, elements, lines: at };
    }
    if (words[0] === 'format') format = words[1] ?? '';
    else if (words[0] === 'element') {
      const count = Number(words[2]);
      // isSafeInteger, not isInteger: 1e300 is an integer, and no loop may run to it.
      if (!Number.isSafeInteger(count) || count < 0) throw new ModelError(file, at, `element '${words[1]}' has a bad count '${words[2]}'`);
      elements.push({ name: words[1] ?? '', count, properties: [], line: at });
    } else if (words[0] === 'property') {
      const element = elements[elements.length - 1];
      if (!element) throw new ModelError(file, at, 'property before any element');
      const property: Property =
        words[1] === 'list' ? { name: words[4] ?? '', countType: words[2] ?? '', type: words[3] ?? '' } : { name: words[2] ?? '', type: words[1] ?? '' };
      for (const type of [property.type, property.countType].filter((t): t is string => t !== undefined))
        if (!(type in TYPE_SIZE)) throw new ModelError(file, at, `property '${property.name}' has an unknown type '${type}'`);
      element.properties.push(property);
    }
  }
  throw new ModelError(file, lines.length, 'no end_header');
}

/** The data's rows: each row's numbers in file order (a list as its count, then its items), and an error placed at the last row read. */
interface RowReader {
  next(element: Element, index: number): number[];
  error(reason: string): ModelError;
}

function asciiRows(body: string, header: Header, file: string): RowReader {
  const lines = body.split(/\r?\n/);
  // A count no file could hold is refused before its arrays are allocated.
  for (const e of header.elements)
    if (e.count > lines.length) throw new ModelError(file, header.lines, `element '${e.name}' promises ${e.count} rows, the file holds ${lines.length} lines`);
  let at = 0;
  return {
    next(element, index) {
      while (at < lines.length && lines[at]!.trim() === '') at++;
      const lineNo = header.lines + at + 1;
      if (at >= lines.length) throw new ModelError(file, lineNo, `ends before ${element.name} ${index}`);
      const values = lines[at]!.trim().split(/\s+/).map(Number);
      if (values.some((v) => !Number.isFinite(v))) throw new ModelError(file, lineNo, `${element.name} ${index}: not a number in '${lines[at]!.trim()}'`);
      at++;
      return values;
    },
    error: (reason) => new ModelError(file, header.lines + at, reason),
  };
}

function binaryRows(bytes: Uint8Array, start: number, header: Header, file: string): RowReader {
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  const little = header.format === 'binary_little_endian';
  // The least each row can take (a list of none): a count the data cannot hold is refused now.
  const least = header.elements.reduce((n, e) => n + e.count * e.properties.reduce((s, p) => s + TYPE_SIZE[p.countType ?? p.type]!, 0), 0);
  if (least > bytes.length - start)
    throw new ModelError(file, 0, `byte ${start}: the header promises at least ${least} bytes of data, the file holds ${bytes.length - start}`);
  let at = start;
  const read = (type: string, what: string): number => {
    const size = TYPE_SIZE[type]!;
    if (at + size > bytes.length) throw new ModelError(file, 0, `byte ${at}: ends inside ${what}`);
    const offset = at;
    at += size;
    switch (type) {
      case 'char':
      case 'int8':
        return view.getInt8(offset);
      case 'uchar':
      case 'uint8':
        return view.getUint8(offset);
      case 'short':
      case 'int16':
        return view.getInt16(offset, little);
      case 'ushort':
      case 'uint16':
        return view.getUint16(offset, little);
      case 'int':
      case 'int32':
        return view.getInt32(offset, little);
      case 'uint':
      case 'uint32':
        return view.getUint32(offset, little);
      case 'float':
      case 'float32':
        return view.getFloat32(offset, little);
      default:
        return view.getFloat64(offset, little);
    }
  };
  let rowStart = start;
  const next = (element: Element, index: number) => {
    rowStart = at;
    const values: number[] = [];
    for (const p of element.properties) {
      const what = `${element.name} ${index}, property '${p.name}'`;
      if (p.countType === undefined) {
        values.push(read(p.type, what));
        continue;
      }
      const count = read(p.countType, what);
      if (!Number.isInteger(count) || count < 0 || at + count * TYPE_SIZE[p.type]! > bytes.length)
        throw new ModelError(file, 0, `byte ${at}: ${what} has a list of ${count}, past the end of the file`);
      values.push(count);
      for (let k = 0; k < count; k++) values.push(read(p.type, what));
    }
    if (values.some((v) => !Number.isFinite(v))) throw new ModelError(file, 0, `byte ${rowStart}: ${element.name} ${index} holds a number that is not finite`);
    return values;
  };
  return { next, error: (reason) => new ModelError(file, 0, `byte ${rowStart}: ${reason}`) };
}

/** The header's text and where the data starts, from a file's bytes. */
function splitBinary(bytes: Uint8Array, file: string): { header: string; start: number } {
  const marker = [...'end_header'].map((c) => c.charCodeAt(0));
  const limit = Math.min(bytes.length, 1 << 16);
  for (let i = 0; i + marker.length <= limit; i++) {
    if (!marker.every((c, k) => bytes[i + k] === c)) continue;
    let end = i + marker.length;
    if (bytes[end] === 13) end++;
    if (bytes[end] !== 10) continue;
    return { header: String.fromCharCode(...bytes.subarray(0, i + marker.length)), start: end + 1 };
  }
  if (bytes.length < 3 || String.fromCharCode(...bytes.subarray(0, 3)) !== 'ply')
    throw new ModelError(file, 1, "not a PLY file (the first line must be 'ply')");
  throw new ModelError(file, 0, 'no end_header in the first 64 KiB');
}

/**
 * Parses a PLY file, `source` as text (ASCII) or as the file's bytes (any format); `file` names
 * it in errors and warnings.
 */
export function parsePly(source: string | Uint8Array, file: string): MeshData {
  let header: Header;
  let rows: RowReader;
  if (typeof source === 'string') {
    header = parseHeader(source, file);
    if (header.format !== 'ascii') throw new ModelError(file, 2, `format '${header.format}' is binary: pass the file's bytes, not its text`);
    rows = asciiRows(source.split(/\r?\n/).slice(header.lines).join('\n'), header, file);
  } else {
    const { header: text, start } = splitBinary(source, file);
    header = parseHeader(`${text}\n`, file);
    rows = header.format === 'ascii' ? asciiRows(new TextDecoder().decode(source.subarray(start)), header, file) : binaryRows(source, start, header, file);
  }
  return meshOf(header, rows, file);
}

/** How many numbers a row of `element` holds, given its values (a list's length is in the row). */
function rowLength(element: Element, values: readonly number[]): number {
  let at = 0;
  for (const p of element.properties) {
    if (p.countType === undefined) at++;
    else {
      const count = values[at];
      if (count === undefined) return at + 1;
      if (!Number.isInteger(count) || count < 0) return Number.NaN;
      at += 1 + count;
    }
  }
  return at;
}

function meshOf(header: Header, rows: RowReader, file: string): MeshData {
  const vertex = header.elements.find((e) => e.name === 'vertex');
  const face = header.elements.find((e) => e.name === 'face');
  if (!vertex || !face) throw new ModelError(file, header.lines, 'needs a vertex and a face element');
  // A list shifts the columns after it; vertex properties are scalars in every PLY we read.
  const column = (name: string) => vertex.properties.findIndex((p) => p.name === name && p.countType === undefined);
  const [x, y, z, nx, ny, nz] = ['x', 'y', 'z', 'nx', 'ny', 'nz'].map(column) as [number, number, number, number, number, number];
  if (x < 0 || y < 0 || z < 0) throw new ModelError(file, header.lines, 'the vertex element has no x, y, z');
  const hasNormals = nx >= 0 && ny >= 0 && nz >= 0;
  const faceList = face.properties.findIndex((p) => p.countType !== undefined && (p.name === 'vertex_indices' || p.name === 'vertex_index'));
  if (faceList < 0) throw new ModelError(file, header.lines, 'the face element has no vertex_indices list');
  if (face.properties.slice(0, faceList).some((p) => p.countType !== undefined))
    throw new ModelError(file, header.lines, 'the face element has a list before vertex_indices');

  const positions = new Float32Array(vertex.count * 3);
  const normals = new Float32Array(vertex.count * 3).fill(NaN);
  const triangles: number[] = [];
  for (const element of header.elements) {
    for (let i = 0; i < element.count; i++) {
      const values = rows.next(element, i);
      const expected = rowLength(element, values);
      if (Number.isNaN(expected)) throw rows.error(`${element.name} ${i} has a list count that is not a count`);
      if (values.length !== expected) throw rows.error(`${element.name} ${i} has ${values.length} numbers, its properties need ${expected}`);
      if (element === vertex) {
        positions.set([values[x]!, values[y]!, values[z]!], i * 3);
        if (hasNormals) normals.set([values[nx]!, values[ny]!, values[nz]!], i * 3);
      } else if (element === face) {
        // Scalars before the list are skipped; the list is its count, then the indices.
        const n = values[faceList]!;
        const indices = values.slice(faceList + 1, faceList + 1 + n);
        if (indices.length !== n || n < 3) throw rows.error(`face ${i} has ${indices.length} of its ${n} indices (needs at least 3)`);
        const bad = indices.find((v) => !Number.isInteger(v) || v < 0 || v >= vertex.count);
        if (bad !== undefined) throw rows.error(`face ${i}: index ${bad} is out of range (${vertex.count} vertices)`);
        for (let k = 1; k + 1 < n; k++) triangles.push(indices[0]!, indices[k]!, indices[k + 1]!);
      }
    }
  }
  const bad = firstNonFinite(positions);
  if (bad >= 0) throw new ModelError(file, 0, `vertex ${Math.floor(bad / 3)} has a coordinate outside the float32 range`);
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
