/**
 * Fuzzing at volume: 10,000 mutated cases per format (OBJ, MTL, PLY in ASCII and binary, GLB and
 * glTF JSON), each bounded in time. Only a mesh that is safe to upload or a ModelError comes out;
 * anything else (a TypeError from inside a parser, a RangeError from an allocation, a hang) fails.
 */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { ModelError, parseMtl, parseObj } from '../../src/scene/obj.js';
import { parsePly } from '../../src/scene/ply.js';
import type { MeshData } from '../../src/scene/mesh.js';
import { binaryPly } from './ply-files.js';
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { budget, timeOf, timeOfAsync } from '../../harness/work-budget.js';
import { parseGltf } from '../../src/scene/gltf.js';
import { GLTF_FIXTURES } from '../../scripts/generate-gltf.js';

const CASES = 10_000;

const OBJ = 'mtllib m.mtl\nv -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nv 0 0 1\nvt 0 0\nvt 1 0\nvt 1 1\nvn 0 0 1\nusemtl red\nf 1/1/1 2/2/1 3/3/1 4/1/1\nusemtl blue\nf -5 -4 -1\nf 2 3 5\n';
const MTL = 'newmtl red\nKd 1 0 0\nKs 0.5 0.5 0.5\nNs 32\nnewmtl blue\nKd 0 0 1\nmap_Kd blue.png\nd 0.5\n';
const PLY = 'ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\nelement face 2\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n1 1 0\n0 1 1\n3 0 1 2\n4 0 1 2 3\n';

/** Text mutations: a line lost, doubled or swapped, a token replaced, the file cut short. */
const mutatedText = (base: string) =>
  fc.array(fc.tuple(fc.constantFrom('delete', 'duplicate', 'swap', 'token', 'truncate'), fc.nat(), fc.nat(), fc.oneof(fc.constantFrom('NaN', '-1', '0', '1e999', '99999999999', '3', '-0', '', 'list', 'float', 'end_header', 'newmtl', 'Kd', '__proto__', 'constructor'), fc.string({ maxLength: 6 }))), { minLength: 1, maxLength: 5 }).map((mutations) => {
    let lines = base.split('\n');
    for (const [kind, a, b, token] of mutations) {
      const i = lines.length ? a % lines.length : 0;
      if (kind === 'delete') lines.splice(i, 1);
      else if (kind === 'duplicate') lines.splice(i, 0, lines[i] ?? '');
      else if (kind === 'swap') [lines[i], lines[b % Math.max(1, lines.length)]] = [lines[b % Math.max(1, lines.length)] ?? '', lines[i] ?? ''];
      else if (kind === 'truncate') lines = lines.join('\n').slice(0, a % (lines.join('\n').length + 1)).split('\n');
      else {
        const tokens = (lines[i] ?? '').split(' ');
        tokens[b % Math.max(1, tokens.length)] = token;
        lines[i] = tokens.join(' ');
      }
    }
    return lines.join('\n');
  });

/** Byte mutations: bytes overwritten, the file cut short. */
const mutatedBytes = (base: Uint8Array) =>
  fc.tuple(fc.array(fc.tuple(fc.nat(), fc.integer({ min: 0, max: 255 })), { minLength: 1, maxLength: 6 }), fc.option(fc.nat())).map(([writes, cut]) => {
    const out = new Uint8Array(base);
    for (const [at, value] of writes) out[at % out.length] = value;
    return cut === null ? out : out.subarray(0, cut % (out.length + 1));
  });

/**
 * Per case: many times what the intact file takes to parse here and now (harness/work-budget.ts):
 * a busy machine slows the bound with the parse, and only one that loops on what a file promises
 * fails.
 */
const CASE_MS = budget(timeOf(() => parseObj({ obj: OBJ, objFile: 'f.obj', mtl: [{ text: MTL, file: 'm.mtl' }] }), 5), 200, 200);

function safe(mesh: MeshData) {
  const vertices = mesh.positions.length / 3;
  for (const array of [mesh.positions, mesh.normals, mesh.uvs]) if (!array.every(Number.isFinite)) throw new Error('non-finite vertex data escaped');
  for (const g of mesh.groups) for (const i of g.indices) if (i >= vertices) throw new Error(`index ${i} >= ${vertices} escaped`);
}

/** Runs `parse`; only a safe mesh or a ModelError may come out, within CASE_MS. */
function bounded(parse: () => MeshData | void) {
  const started = performance.now();
  try {
    const mesh = parse();
    if (mesh) safe(mesh);
  } catch (error) {
    if (!(error instanceof ModelError)) throw error;
  }
  expect(performance.now() - started).toBeLessThan(CASE_MS);
}

describe(`${CASES.toLocaleString('en')} mutated files per format`, () => {
  it('OBJ', () => {
    fc.assert(fc.property(mutatedText(OBJ), (obj) => bounded(() => parseObj({ obj, objFile: 'f.obj', mtl: [{ text: MTL, file: 'm.mtl' }] }))), { numRuns: CASES, seed: 11 });
  }, 120_000);
  it('MTL', () => {
    fc.assert(fc.property(mutatedText(MTL), (mtl) => bounded(() => {
      parseMtl(mtl, 'm.mtl', []);
      return parseObj({ obj: OBJ, objFile: 'f.obj', mtl: [{ text: mtl, file: 'm.mtl' }] });
    })), { numRuns: CASES, seed: 12 });
  }, 120_000);
  it('PLY, ASCII', () => {
    fc.assert(fc.property(mutatedText(PLY), (ply) => bounded(() => parsePly(ply, 'f.ply'))), { numRuns: CASES, seed: 13 });
  }, 120_000);
  it('PLY, binary', () => {
    const base = binaryPly([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 1]], [[0, 1, 2], [0, 1, 2, 3]]);
    expect(parsePly(base, 'f.ply').groups[0]!.indices.length).toBe(9);
    fc.assert(fc.property(mutatedBytes(base), (bytes) => bounded(() => parsePly(bytes, 'f.ply'))), { numRuns: CASES, seed: 14 });
  }, 120_000);
  it('PLY, binary, with extra elements in the header: none, huge or negative counts, no properties, lists', () => {
    const base = binaryPly([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 1]], [[0, 1, 2], [0, 1, 2, 3]]);
    const text = new TextDecoder('latin1').decode(base);
    const split = text.indexOf('element face');
    const count = fc.oneof(fc.constantFrom('0', '1', '4', '255', '1e300', '9007199254740993', '1000000000', '-1', '2.5', 'NaN', 'Infinity', '0x10'), fc.nat().map(String));
    const type = fc.constantFrom('char', 'uchar', 'short', 'int', 'uint', 'float', 'double', 'int8', 'float64', 'bogus');
    const property = fc.oneof(type.map((t) => `property ${t} p`), fc.tuple(type, type).map(([c, t]) => `property list ${c} ${t} l`));
    const element = fc.tuple(fc.constantFrom('pad', 'vertex', 'face', 'edge', 'material'), count, fc.array(property, { maxLength: 3 })).map(([name, n, props]) => [`element ${name} ${n}`, ...props].join('\n'));
    const withElements = fc.tuple(fc.array(element, { minLength: 1, maxLength: 3 }), fc.boolean(), fc.uint8Array({ maxLength: 64 })).map(([elements, before, tail]) => {
      const extra = `${elements.join('\n')}\n`;
      const head = before ? text.slice(0, split) + extra + text.slice(split) : text.replace('end_header', `${extra}end_header`);
      const bytes = Uint8Array.from(head, (c) => c.charCodeAt(0));
      const out = new Uint8Array(bytes.length + tail.length);
      out.set(bytes);
      out.set(tail, bytes.length);
      return out;
    });
    fc.assert(fc.property(withElements, (bytes) => bounded(() => parsePly(bytes, 'f.ply'))), { numRuns: CASES, seed: 15 });
  }, 120_000);
  it('GLB and glTF JSON', async () => {
    const glb = new Uint8Array(readFileSync(join(GLTF_FIXTURES, 'boxes.glb')));
    const json = readFileSync(join(GLTF_FIXTURES, 'boxes.gltf'), 'utf8');
    const resources = { 'boxes.bin': new Uint8Array(readFileSync(join(GLTF_FIXTURES, 'boxes.bin'))) };
    const caseMs = budget(await timeOfAsync(() => parseGltf({ file: 'boxes.glb', glb: glb.slice(), resources: {}, warnings: [] }), 5), 40, 200);
    const boundedAsync = async (parse: () => Promise<{ mesh: MeshData }>) => {
      const started = performance.now();
      try {
        safe((await parse()).mesh);
      } catch (error) {
        if (!(error instanceof ModelError)) throw error;
      }
      expect(performance.now() - started).toBeLessThan(caseMs);
    };
    await fc.assert(fc.asyncProperty(mutatedBytes(glb), (bytes) => boundedAsync(() => parseGltf({ file: 'f.glb', glb: bytes, resources: {}, warnings: [] }))), { numRuns: CASES / 2, seed: 16 });
    // The JSON's numbers and names changed: counts, offsets, indices, types.
    const numbers = [...json.matchAll(/-?\d+(\.\d+)?|"[A-Z0-9_]+"/g)].map((m) => ({ at: m.index!, text: m[0] }));
    const replacement = fc.constantFrom('0', '-1', '1', '3', '99', '65535', '1e9', '3e7', '1.5', 'null', '"SCALAR"', '"MAT4"', '9999', '"x"');
    const mutatedJson = fc.array(fc.tuple(fc.nat(numbers.length - 1), replacement), { minLength: 1, maxLength: 4 }).map((edits) => {
      let text = json;
      for (const [k, value] of [...edits].sort((a, b) => numbers[b[0]]!.at - numbers[a[0]]!.at)) {
        const { at, text: old } = numbers[k]!;
        text = text.slice(0, at) + value + text.slice(at + old.length);
      }
      return text;
    });
    // The reader parses the text itself (as the worker does): one that is no longer JSON is its ModelError.
    await fc.assert(fc.asyncProperty(mutatedJson, (text) => boundedAsync(async () => parseGltf({ file: 'f.gltf', gltf: new TextEncoder().encode(text), resources, warnings: [] }))), { numRuns: CASES / 2, seed: 17 });
  }, 300_000);
});
