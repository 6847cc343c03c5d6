/**
 * The OBJ path under hostile input (property-based, fast-check): random text and mutated valid
 * files either parse into mesh data that is safe to upload (finite numbers, indices in range,
 * unit normals) or fail with a ModelError that names the file and a line inside it. Nothing
 * else may escape, and nothing may hang.
 */
import fc from 'fast-check';
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { ModelError, parseObj } from '../../src/scene/obj.js';
import { budget, timeOf } from '../../harness/work-budget.js';
import { repoRoot } from '../../harness/paths.js';

const CUBE = `# a cube with normals and UVs
mtllib cube.mtl
v -1 -1 -1
v 1 -1 -1
v 1 1 -1
v -1 1 -1
v -1 -1 1
v 1 -1 1
v 1 1 1
v -1 1 1
vt 0 0
vt 1 0
vt 1 1
vt 0 1
vn 0 0 -1
vn 0 0 1
usemtl red
f 1/1/1 4/4/1 3/3/1 2/2/1
f 5/1/2 6/2/2 7/3/2 8/4/2
usemtl blue
f -8 -4 -1 -5
f 2 3 7 6
`;
const MTL = 'newmtl red\nKd 1 0 0\nnewmtl blue\nKd 0 0 1\nmap_Kd blue.png\n';
const room = readFileSync(join(repoRoot, 'public/models/room/room.obj'), 'utf8').split('\n').slice(0, 400).join('\n');

/**
 * The bound on one case: many times what the room's first lines take to parse here and now (a
 * mutation keeps a file's size within a few times), so a busy machine slows the bound with the
 * parse and only a parse that loops on what a file promises fails (harness/work-budget.ts).
 */
const CASE_BOUND = budget(
  timeOf(() => {
    try {
      parseObj({ obj: room, objFile: 'room.obj' });
    } catch {
      // Its first lines hold vertices and no face: refused, after reading them all.
    }
  }, 5),
  40,
  200,
);

function check(text: string, mtl = MTL): void {
  const lines = text.split(/\r?\n|\r/).length;
  const started = performance.now();
  try {
    const mesh = parseObj({ obj: text, objFile: 'fuzz.obj', mtl: [{ text: mtl, file: 'fuzz.mtl' }] });
    const vertexCount = mesh.positions.length / 3;
    for (const array of [mesh.positions, mesh.normals, mesh.uvs]) if (!array.every(Number.isFinite)) throw new Error('non-finite vertex data escaped');
    for (const group of mesh.groups) {
      if (group.indices.length % 3 !== 0) throw new Error('a partial triangle escaped');
      for (const i of group.indices) if (i >= vertexCount) throw new Error(`index ${i} >= ${vertexCount} escaped`);
      if (!mesh.materials[group.material]) throw new Error('a group without a material escaped');
    }
    for (let i = 0; i < mesh.normals.length; i += 3) {
      const length = Math.hypot(mesh.normals[i]!, mesh.normals[i + 1]!, mesh.normals[i + 2]!);
      if (Math.abs(length - 1) > 1e-3) throw new Error(`a normal of length ${length} escaped`);
    }
  } catch (error) {
    if (!(error instanceof ModelError)) throw error;
    expect(error.file).toBe('fuzz.obj');
    expect(error.line).toBeGreaterThanOrEqual(0);
    expect(error.line).toBeLessThanOrEqual(lines);
    expect(error.message.startsWith('fuzz.obj')).toBe(true);
  }
  expect(performance.now() - started).toBeLessThan(CASE_BOUND);
}

/** Mutations a damaged or hand-edited file shows: lines lost, doubled, swapped, cut short, tokens replaced. */
const mutated = (base: string) =>
  fc
    .array(
      fc.oneof(
        fc.record({ kind: fc.constant('delete' as const), at: fc.nat() }),
        fc.record({ kind: fc.constant('duplicate' as const), at: fc.nat() }),
        fc.record({ kind: fc.constant('swap' as const), at: fc.nat(), to: fc.nat() }),
        fc.record({ kind: fc.constant('token' as const), at: fc.nat(), token: fc.oneof(fc.constantFrom('NaN', 'Infinity', '-0', '1e999', '0', '-99', '9999999', '1//', '/', 'f', 'v', '', '\u0000', '1.5', '-1/-1/-1', '#'), fc.string()) }),
        fc.record({ kind: fc.constant('truncate' as const), at: fc.nat() }),
        fc.record({ kind: fc.constant('insert' as const), at: fc.nat(), line: fc.string() }),
      ),
      { minLength: 1, maxLength: 6 },
    )
    .map((mutations) => {
      let lines = base.split('\n');
      for (const m of mutations) {
        const i = lines.length ? m.at % lines.length : 0;
        if (m.kind === 'delete') lines.splice(i, 1);
        else if (m.kind === 'duplicate') lines.splice(i, 0, lines[i] ?? '');
        else if (m.kind === 'swap') [lines[i], lines[m.to % lines.length]] = [lines[m.to % lines.length] ?? '', lines[i] ?? ''];
        else if (m.kind === 'insert') lines.splice(i, 0, m.line);
        else if (m.kind === 'truncate') lines = lines.join('\n').slice(0, m.at % (lines.join('\n').length + 1)).split('\n');
        else {
          const tokens = (lines[i] ?? '').split(' ');
          tokens[m.at % Math.max(1, tokens.length)] = m.token;
          lines[i] = tokens.join(' ');
        }
      }
      return lines.join('\n');
    });

describe('OBJ parsing under hostile input', () => {
  it('random text: a mesh or a ModelError, nothing else', () => {
    fc.assert(fc.property(fc.string({ maxLength: 400 }), (text) => check(text)), { numRuns: 300, seed: 1 });
    fc.assert(fc.property(fc.array(fc.constantFrom('v 1 2 3', 'vn 0 0 1', 'vt 0 1', 'f 1 2 3', 'f -1 -2 -3', 'f 1/1/1 2/2/2 3/3/3', 'usemtl red', 'g x', 'o y', 's 1', '# c', 'f 1 2', 'v nan 0 0'), { maxLength: 60 }).map((l) => l.join('\n')), (text) => check(text)), { numRuns: 300, seed: 2 });
  });

  it('mutated valid files: a mesh or a ModelError with the line, nothing else', () => {
    fc.assert(fc.property(mutated(CUBE), (text) => check(text)), { numRuns: 400, seed: 3 });
    fc.assert(fc.property(mutated(room), (text) => check(text)), { numRuns: 60, seed: 4 });
  });

  it('binary garbage and a damaged MTL', () => {
    fc.assert(fc.property(fc.uint8Array({ maxLength: 300 }), (bytes) => check(String.fromCharCode(...bytes))), { numRuns: 200, seed: 5 });
    fc.assert(fc.property(fc.string({ maxLength: 200 }), (mtl) => {
      try {
        check(CUBE, mtl);
      } catch (error) {
        // A damaged MTL may only ever be a ModelError naming the MTL (binary) or a warning.
        if (!(error instanceof ModelError) || error.file !== 'fuzz.mtl') throw error;
      }
    }), { numRuns: 200, seed: 6 });
  });

  it('keeps zero-area faces harmless and names truncated files', () => {
    const degenerate = parseObj({ obj: 'v 0 0 0\nv 1 0 0\nv 2 0 0\nv 0 1 0\nf 1 2 3\nf 1 2 4\n', objFile: 'flat.obj' });
    expect(degenerate.normals.every(Number.isFinite)).toBe(true);
    expect(() => parseObj({ obj: CUBE.slice(0, CUBE.indexOf('f 2 3 7') + 5), objFile: 'cut.obj' })).toThrow(/^cut\.obj:\d+: face has 2 corners/);
  });
});
