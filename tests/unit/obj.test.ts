import { existsSync, readFileSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { ModelError, parseObj, prepareObj } from '../../src/scene/obj.js';
import { triangleCount, type MeshData } from '../../src/scene/mesh.js';
import { sharedModelsDir } from '../../harness/paths.js';
import { budget, timeOf } from '../../harness/work-budget.js';

const parse = (obj: string, mtl?: string) => parseObj({ obj, objFile: 'test.obj', ...(mtl ? { mtl: [{ text: mtl, file: 'test.mtl' }] } : {}) });

function expectFinite(mesh: MeshData) {
  for (const array of [mesh.positions, mesh.normals, mesh.uvs]) expect(array.every(Number.isFinite)).toBe(true);
  const vertexCount = mesh.positions.length / 3;
  for (const group of mesh.groups) expect(Math.max(...group.indices)).toBeLessThan(vertexCount);
  for (let i = 0; i < mesh.normals.length; i += 3) expect(Math.hypot(mesh.normals[i]!, mesh.normals[i + 1]!, mesh.normals[i + 2]!)).toBeCloseTo(1, 4);
}

function errorOf(fn: () => unknown): ModelError {
  try {
    fn();
  } catch (error) {
    expect(error).toBeInstanceOf(ModelError);
    return error as ModelError;
  }
  throw new Error('expected a ModelError');
}

const TRIANGLE = 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n';

describe('OBJ through webgl-obj-loader', () => {
  it('reads a triangle and computes its missing normal from the winding', () => {
    const mesh = parse(TRIANGLE);
    expect(triangleCount(mesh)).toBe(1);
    expectFinite(mesh);
    expect(Array.from(mesh.normals.subarray(0, 3))).toEqual([0, 0, 1]);
    expect(mesh.warnings.join()).toMatch(/computed normals for 3 of 3/);
  });

  it('splits quads into two triangles and n-gons into fans', () => {
    expect(triangleCount(parse('v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n'))).toBe(2);
    expect(triangleCount(parse('v 0 0 0\nv 1 0 0\nv 2 1 0\nv 1 2 0\nv 0 1 0\nf 1 2 3 4 5\n'))).toBe(3);
  });

  it('resolves negative indices to the vertices they mean', () => {
    const relative = parse('v 0 0 0\nv 1 0 0\nv 0 1 0\nf -3 -2 -1\nv 5 5 5\nv 6 5 5\nv 5 6 5\nf -3 -2 -1\n');
    const absolute = parse('v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nv 5 5 5\nv 6 5 5\nv 5 6 5\nf 4 5 6\n');
    expect(relative.positions).toEqual(absolute.positions);
    expect(relative.groups[0]!.indices).toEqual(absolute.groups[0]!.indices);
    // The loader alone would alias "-3" in both faces to one vertex.
    expect(relative.positions.length / 3).toBe(6);
  });

  it('keeps one index list per material, with the MTL colours and map names', () => {
    const mesh = parse(
      'mtllib test.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nusemtl red\nf 1 2 3\nusemtl blue\nf 2 4 3\nusemtl red\nf 1 3 4\n',
      'newmtl red\nKd 1 0 0\nKs 0.5 0.5 0.5\nNs 40\nmap_Kd bricks.png\n\nnewmtl blue\nKd 0 0 1\n',
    );
    expect(mesh.groups.map((g) => mesh.materials[g.material]!.name)).toEqual(['red', 'blue']);
    expect(mesh.groups.map((g) => g.indices.length / 3)).toEqual([2, 1]);
    expect(mesh.materials[0]).toMatchObject({ diffuse: [1, 0, 0], specular: 0.5, shininess: 40, diffuseMap: 'bricks.png' });
  });

  it('gives faces before any usemtl, and undefined materials, a grey default with a warning', () => {
    const mesh = parse(`${TRIANGLE}usemtl ghost\nf 1 3 2\n`);
    expect(mesh.groups.length).toBe(2);
    expect(mesh.materials.every((m) => m.diffuse[0] === 0.8)).toBe(true);
    expect(mesh.warnings.join()).toMatch(/material 'ghost' is not defined/);
  });

  it('reads v/vt/vn, v//vn and v/vt corners, ignoring a vertex w and colours', () => {
    const mesh = parse('v 0 0 0 1\nv 1 0 0 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0 0\nvt 0 1\nvn 0 0 1\nf 1/1 2/2 3/3\nf 1//1 3//1 2//1\nf 1/1/1 2/2/1 3/3/1\n');
    expectFinite(mesh);
    expect(triangleCount(mesh)).toBe(3);
    expect(Math.max(...mesh.positions)).toBe(1);
  });

  it('indexes more than 65535 vertices with 32 bits', () => {
    const lines: string[] = [];
    const n = 70000;
    for (let i = 0; i < n; i++) lines.push(`v ${i} ${i % 7} 0`);
    for (let i = 1; i + 2 <= n; i += 3) lines.push(`f ${i} ${i + 1} ${i + 2}`);
    const mesh = parse(lines.join('\n'));
    expect(mesh.groups[0]!.indices).toBeInstanceOf(Uint32Array);
    expect(Math.max(...mesh.groups[0]!.indices)).toBeGreaterThan(65535);
  });

  describe('bad input names the file and the line', () => {
    it('an index out of range', () => {
      const error = errorOf(() => parse('v 0 0 0\nv 1 0 0\nv 0 1 0\n# comment\nf 1 2 9\n'));
      expect([error.file, error.line]).toEqual(['test.obj', 5]);
      expect(error.message).toMatch(/^test\.obj:5: face vertex index 9 is out of range \(3 vertices defined so far\)/);
      expect(errorOf(() => parse('v 0 0 0\nf 0 1 1\n')).line).toBe(2);
      expect(errorOf(() => parse('v 0 0 0\nf -2 1 1\n')).line).toBe(2);
    });
    it('a non-finite coordinate', () => {
      expect(errorOf(() => parse('v 0 0 0\nv 1 NaN 0\nv 0 1 0\nf 1 2 3\n')).message).toMatch(/test\.obj:2: vertex has a non-finite number 'NaN'/);
      expect(errorOf(() => parse('v 0 0 0\nv 1 1e999 0\n')).line).toBe(2);
      expect(errorOf(() => parse('v 0 0\n')).message).toMatch(/needs 3 numbers/);
    });
    it('a face with fewer than three corners, or a corner that is not an index', () => {
      expect(errorOf(() => parse('v 0 0 0\nv 1 0 0\nf 1 2\n')).line).toBe(3);
      expect(errorOf(() => parse('v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 x\n')).message).toMatch(/'x' is not an integer/);
    });
    it('binary garbage, an empty file, and a file of vertices only', () => {
      expect(errorOf(() => parse('\u0000\u0001PNG\u0000')).message).toMatch(/binary/);
      expect(errorOf(() => parse('')).message).toMatch(/no vertices and no faces/);
      expect(errorOf(() => parse('v 0 0 0\n')).message).toMatch(/has no faces/);
    });
  });

  it('keeps CRLF files and lists their mtllib names', () => {
    const prepared = prepareObj('mtllib a.mtl b.mtl\r\nv 0 0 0\r\nv 1 0 0\r\nv 0 1 0\r\nf 1 2 3\r\n', 'crlf.obj');
    expect(prepared.materialLibraries).toEqual(['a.mtl', 'b.mtl']);
    expect(prepared.counts).toEqual({ v: 3, vt: 0, vn: 0, f: 1 });
  });
});

const shared = sharedModelsDir();
const sharedFile = (...parts: string[]) => (shared ? join(shared, ...parts) : '');
if (!shared) console.warn('[skip] ../shared/models not found: the shared-model OBJ cases are skipped');

describe.skipIf(!shared || !existsSync(sharedFile('cornell_box')))('shared model: Cornell box', () => {
  it('has 36 triangles in 8 materials, from negative indices and quads, with computed normals', () => {
    const mesh = parseObj({
      obj: readFileSync(sharedFile('cornell_box', 'CornellBox-Original.obj'), 'utf8'),
      objFile: 'CornellBox-Original.obj',
      mtl: [{ text: readFileSync(sharedFile('cornell_box', 'CornellBox-Original.mtl'), 'utf8'), file: 'CornellBox-Original.mtl' }],
    });
    expect(triangleCount(mesh)).toBe(36);
    expect(new Set(mesh.materials.map((m) => m.name))).toEqual(new Set(['leftWall', 'rightWall', 'floor', 'ceiling', 'backWall', 'shortBox', 'tallBox', 'light']));
    expectFinite(mesh);
    const red = mesh.materials.find((m) => m.name === 'leftWall')!;
    expect(red.diffuse[0]).toBeGreaterThan(red.diffuse[1]);
  });
});

describe.skipIf(!shared || !existsSync(sharedFile('sibenik')))('shared model: Sibenik', () => {
  it('has 73,564 triangles (8 of zero area, dropped) in 14 materials, 32-bit indices and UVs outside [0, 1]', () => {
    const mesh = parseObj({
      obj: readFileSync(sharedFile('sibenik', 'sibenik.obj'), 'utf8'),
      objFile: 'sibenik.obj',
      mtl: [{ text: readFileSync(sharedFile('sibenik', 'sibenik.mtl'), 'utf8'), file: 'sibenik.mtl' }],
    });
    expect(triangleCount(mesh)).toBe(73564 - 8);
    expect(mesh.warnings).toContain('sibenik.obj: dropped 8 zero-area faces');
    expect(mesh.groups.length).toBe(14);
    expect(mesh.materials.every((m) => m.name !== '__alchemy_ao_default__')).toBe(true);
    expect(mesh.positions.length / 3).toBeGreaterThan(65535);
    let maxIndex = 0;
    for (const g of mesh.groups) for (const i of g.indices) if (i > maxIndex) maxIndex = i;
    expect(maxIndex).toBeGreaterThan(65535);
    let minU = Infinity;
    let maxU = -Infinity;
    for (let i = 0; i < mesh.uvs.length; i += 2) {
      minU = Math.min(minU, mesh.uvs[i]!);
      maxU = Math.max(maxU, mesh.uvs[i]!);
    }
    expect(minU).toBeLessThan(-1);
    expect(maxU).toBeGreaterThan(2);
    expect(mesh.materials.filter((m) => m.diffuseMap).length).toBeGreaterThan(0);
    expectFinite(mesh);
  }, 60_000);
});

describe('names and shapes a user can write', () => {
  const quad = 'v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n';
  it('interns 100,000 distinct material names in linear time', () => {
    const file = (count: number) => `${quad}${Array.from({ length: count }, (_, i) => `usemtl m${i}\nf 1 2 3\n`).join('')}`;
    const [small, large] = [file(10_000), file(100_000)];
    let mesh: MeshData | undefined;
    const smallMs = timeOf(() => parseObj({ obj: small, objFile: 'many.obj' }));
    const largeMs = timeOf(() => (mesh = parseObj({ obj: large, objFile: 'many.obj' })), 1);
    expect(mesh!.groups.length).toBe(100_000);
    // Ten times the names: about ten times the time when linear, a hundred when quadratic.
    expect(largeMs, `10,000 names ${smallMs.toFixed(0)} ms, 100,000 names ${largeMs.toFixed(0)} ms`).toBeLessThan(budget(smallMs, 30));
  });
  it.each(['constructor', '__proto__', 'toString', 'hasOwnProperty', 'valueOf', 'a b', 'a\u2028b', 'a  b', 'a\u00a0b', 'a\u2029b'])('loads a material named %j, with its MTL colour', (name) => {
    const mesh = parseObj({ obj: `mtllib m.mtl\n${quad}usemtl ${name}\nf 1 2 3\nusemtl plain\nf 1 3 4\n`, objFile: 'names.obj', mtl: [{ text: `newmtl ${name}\nKd 1 0 0\nnewmtl plain\nKd 0 0 1\n`, file: 'm.mtl' }] });
    expect(mesh.materials.map((m) => m.name)).toEqual([name, 'plain']);
    expect(mesh.materials[0]!.diffuse).toEqual([1, 0, 0]);
    expect(mesh.materials[1]!.diffuse).toEqual([0, 0, 1]);
    expect(mesh.warnings.filter((w) => !/computed normals/.test(w))).toEqual([]);
  });

  it('refuses a coordinate past float32, and computes finite normals for far-apart vertices', () => {
    expect(() => parseObj({ obj: 'v 1e39 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n', objFile: 'far.obj' })).toThrow(/far\.obj: a vertex has a coordinate outside the float32 range/);
    const mesh = parseObj({ obj: 'v -3e37 0 0\nv 3e37 0 0\nv 0 3e37 0\nf 1 2 3\n', objFile: 'huge.obj' });
    expectFinite(mesh);
  });

  it('drops zero-area faces (a repeated corner, three corners on a line) and says how many', () => {
    const mesh = parseObj({ obj: `${quad}v 2 0 0\nf 1 2 3\nf 1 1 2\nf 1 2 5\nf 1 3 4\n`, objFile: 'flat.obj' });
    expect(triangleCount(mesh)).toBe(2);
    expect(mesh.warnings).toContain('flat.obj: dropped 2 zero-area faces');
    expectFinite(mesh);
    // Nothing left to draw is an error that says so, not an empty mesh.
    expect(() => parseObj({ obj: 'v 0 0 0\nv 1 0 0\nf 1 2 2\n', objFile: 'line.obj' })).toThrow(/line.obj: has no faces of non-zero area \(1 zero-area faces\)/);
  });
});
