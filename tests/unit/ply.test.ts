import { existsSync, readFileSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { parsePly } from '../../src/scene/ply.js';
import { sharedModelsDir } from '../../harness/paths.js';
import { binaryPly } from './ply-files.js';
import { budget, timeOf } from '../../harness/work-budget.js';

const header = (vertices: number, faces: number, extra = '') =>
  `ply\nformat ascii 1.0\ncomment test\nelement vertex ${vertices}\nproperty float x\nproperty float y\nproperty float z\n${extra}element face ${faces}\nproperty list uchar int vertex_indices\nend_header\n`;

/** The unit quad as binary PLY. */
const binaryQuad = (endian: 'little' | 'big') => binaryPly([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]], [[0, 1, 2, 3]], endian);

describe('the PLY reader', () => {
  it('reads vertices and fan-triangulates faces, computing normals it was not given', () => {
    const mesh = parsePly(`${header(4, 1)}0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n`, 'quad.ply');
    expect(Array.from(mesh.groups[0]!.indices)).toEqual([0, 1, 2, 0, 2, 3]);
    expect(mesh.bounds).toEqual({ min: [0, 0, 0], max: [1, 1, 0] });
    for (let i = 0; i < 4; i++) expect(Math.abs(mesh.normals[i * 3 + 2]!)).toBeCloseTo(1, 6);
    expect(mesh.name).toBe('quad');
  });
  it('drops zero-area faces and says how many', () => {
    const mesh = parsePly(`${header(4, 3)}0 0 0\n1 0 0\n1 1 0\n2 0 0\n3 0 1 2\n3 0 0 1\n3 0 1 3\n`, 'flat.ply');
    expect(Array.from(mesh.groups[0]!.indices)).toEqual([0, 1, 2]);
    expect(mesh.warnings).toContain('flat.ply: dropped 2 zero-area faces');
  });
  it('takes the normals it is given and skips properties it does not know', () => {
    const extra = 'property float nx\nproperty float ny\nproperty float nz\nproperty uchar red\n';
    const mesh = parsePly(`${header(3, 1, extra)}0 0 0 0 1 0 255\n1 0 0 0 1 0 255\n0 0 1 0 1 0 255\n3 0 1 2\n`, 't.ply');
    expect(Array.from(mesh.normals.subarray(0, 3))).toEqual([0, 1, 0]);
  });
  it('says what is wrong and where', () => {
    expect(() => parsePly('obj\n', 'a.ply')).toThrow(/a\.ply:1: not a PLY file/);
    expect(() => parsePly(header(3, 1).replace('ascii', 'binary_little_endian'), 'b.ply')).toThrow(/b\.ply:2: format 'binary_little_endian' is binary: pass the file's bytes/);
    expect(() => parsePly(`${header(3, 1)}0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n`, 'c.ply')).toThrow(/c\.ply:14: face 0: index 7 is out of range \(3 vertices\)/);
    expect(() => parsePly(`${header(3, 1)}0 0 0\n1 x 0\n`, 'd.ply')).toThrow(/d\.ply:12: vertex 1: not a number/);
    expect(() => parsePly(`${header(3, 1)}0 0 0\n`, 'e.ply')).toThrow(/e\.ply:\d+: element 'vertex' promises 3 rows, the file holds 2 lines/);
    expect(() => parsePly(`${header(3, 1)}0 0 0\n 0 0\n0 1 0\n3 0 1 2\n`, 'g.ply')).toThrow(/g\.ply:12: vertex 1 has 2 numbers, its properties need 3/);
    expect(() => parsePly(`${header(3, 1)}0 0 0\n1e39 0 0\n0 1 0\n3 0 1 2\n`, 'h.ply')).toThrow(/h\.ply: vertex 1 has a coordinate outside the float32 range/);
    // A count no file could hold is refused before anything is allocated.
    expect(() => parsePly(`${header(1e12, 1)}0 0 0\n`, 'f.ply')).toThrow(/f\.ply:\d+: element 'vertex' promises 1000000000000 rows/);
  });
  it('refuses an element with rows but no properties, and counts past 2^53, at once (they would loop with no bytes to read)', () => {
    const padded = (count: string) => {
      const bytes = binaryPly([[0, 0, 0], [1, 0, 0], [0, 1, 0]], [[0, 1, 2]]);
      const text = new TextDecoder('latin1').decode(bytes).replace('element face', `element pad ${count}\nelement face`);
      return Uint8Array.from(text, (c) => c.charCodeAt(0));
    };
    // At once: within many times what the same file without the padding takes to read.
    const plain = binaryPly([[0, 0, 0], [1, 0, 0], [0, 1, 0]], [[0, 1, 2]]);
    const bound = budget(timeOf(() => parsePly(plain, 'plain.ply'), 5), 50);
    for (const [count, message] of [['1e300', /pad\.ply:7: element 'pad' has a bad count '1e300'/], ['9007199254740993', /bad count/], ['1000000000', /pad\.ply:7: element 'pad' has 1000000000 rows but no properties/]] as const) {
      const started = performance.now();
      expect(() => parsePly(padded(count), 'pad.ply')).toThrow(message);
      expect(performance.now() - started).toBeLessThan(bound);
    }
    // The ASCII path refuses it the same way.
    expect(() => parsePly(`${header(3, 1, 'element pad 5\n')}0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n`, 'pad.ply')).toThrow(/pad\.ply:\d+: element 'pad' has 5 rows but no properties/);
    // Zero rows of nothing is harmless.
    expect(parsePly(padded('0'), 'pad.ply').groups[0]!.indices.length).toBe(3);
  });
  it('reads binary PLY, little- and big-endian, with the same mesh as the ASCII file', () => {
    const ascii = parsePly(`${header(4, 1)}0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n`, 'quad.ply');
    for (const endian of ['little', 'big'] as const) {
      const bytes = binaryQuad(endian);
      const mesh = parsePly(bytes, 'quad.ply');
      expect(Array.from(mesh.positions)).toEqual(Array.from(ascii.positions));
      expect(Array.from(mesh.groups[0]!.indices)).toEqual(Array.from(ascii.groups[0]!.indices));
      // Cut short: the byte where it ends.
      expect(() => parsePly(bytes.subarray(0, bytes.length - 3), 'cut.ply')).toThrow(/cut\.ply: byte \d+: (ends inside|the header promises|face 0)/);
    }
    // ASCII given as bytes reads the same.
    expect(Array.from(parsePly(new TextEncoder().encode(`${header(4, 1)}0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n`), 'quad.ply').positions)).toEqual(Array.from(ascii.positions));
  });
  const dragon = join(sharedModelsDir() ?? '', 'dragon/dragon_vrip_res4.ply');
  it.skipIf(!existsSync(dragon))('reads the Stanford dragon (res4) as its header says: 5,205 vertices, 11,102 triangles', () => {
    const mesh = parsePly(readFileSync(dragon, 'utf8'), 'dragon_vrip_res4.ply');
    expect(mesh.positions.length / 3).toBe(5205);
    expect(mesh.groups[0]!.indices.length / 3).toBe(11102);
  });
});
