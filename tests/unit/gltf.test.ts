/**
 * glTF and GLB: the fixtures are what their generator writes, the reader turns them into the
 * scene they describe (node transforms applied, materials and the base-colour texture kept), the
 * loader fetches only what the reference policy allows, and a broken file is a ModelError that
 * names it.
 */
import { readFileSync, readdirSync } from 'node:fs';
import { join } from 'node:path';
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { parseGltf as parseInput, type GltfInput } from '../../src/scene/gltf.js';
import { loadModel } from '../../src/scene/load.js';
import { ModelError } from '../../src/scene/obj.js';
import { triangleCount } from '../../src/scene/mesh.js';
import { GLTF_FIXTURES, gltfFixtureFiles } from '../../scripts/generate-gltf.js';
import { budget, timeOfAsync } from '../../harness/work-budget.js';

/** A .gltf's input written as its JSON, for the tests to edit: the reader is handed its bytes, as the worker is. */
type JsonGltf = Omit<GltfInput, 'gltf'> & { json: unknown };
const parseGltf = (input: GltfInput | JsonGltf) => {
  if (!('json' in input)) return parseInput(input);
  const { json, ...rest } = input;
  return parseInput({ ...rest, gltf: new TextEncoder().encode(JSON.stringify(json)) });
};

const fixture = (name: string) => new Uint8Array(readFileSync(join(GLTF_FIXTURES, name)));

/** A fetch over the fixture folder that records what was asked for. */
function recordingFetch() {
  const asked: string[] = [];
  const fetch: typeof globalThis.fetch = (async (input: RequestInfo | URL) => {
    const url = new URL(typeof input === 'string' ? input : input instanceof URL ? input.href : input.url);
    asked.push(url.href);
    const name = decodeURIComponent(url.pathname.replace(/^\/models\//, ''));
    try {
      return new Response(fixture(name));
    } catch {
      return new Response(null, { status: 404 });
    }
  }) as typeof globalThis.fetch;
  return { fetch, asked };
}

describe('glTF and GLB', () => {
  it('the committed fixtures are what scripts/generate-gltf.ts writes (npm run generate)', async () => {
    const files = await gltfFixtureFiles();
    expect(readdirSync(GLTF_FIXTURES).sort()).toEqual(Object.keys(files).sort());
    for (const [name, bytes] of Object.entries(files)) expect(Buffer.from(fixture(name)).equals(Buffer.from(bytes)), name).toBe(true);
  });

  for (const form of ['gltf', 'glb'] as const) {
    it(`reads the ${form === 'gltf' ? '.gltf (with its .bin and .png)' : '.glb'} as the scene it describes: node transforms applied, materials and the base-colour texture kept`, async () => {
      const input: GltfInput | JsonGltf = form === 'glb' ? { file: 'boxes.glb', glb: fixture('boxes.glb'), resources: {}, warnings: [] } : { file: 'boxes.gltf', json: JSON.parse(readFileSync(join(GLTF_FIXTURES, 'boxes.gltf'), 'utf8')), resources: { 'boxes.bin': fixture('boxes.bin'), 'checker.png': fixture('checker.png') }, warnings: [] };
      const { mesh, images } = await parseGltf(input);
      expect(mesh.positions.length / 3).toBe(72);
      expect(triangleCount(mesh)).toBe(36);
      // The floor's top at 0, the unit box's top at 1; the turned half-size box (centre x 0.9,
      // turned 45 degrees) reaches 0.9 + 0.25 sqrt 2 along x.
      expect(mesh.bounds.min[1]).toBeCloseTo(-0.1, 6);
      expect(mesh.bounds.max[1]).toBeCloseTo(1, 6);
      let maxX = -Infinity;
      for (let i = 0; i < mesh.positions.length; i += 3) if (mesh.positions[i + 1]! > 0.01 && mesh.positions[i]! > 0) maxX = Math.max(maxX, mesh.positions[i]!);
      expect(maxX).toBeCloseTo(0.9 + 0.25 * Math.SQRT2, 5);
      for (let i = 0; i < mesh.normals.length; i += 3) expect(Math.hypot(mesh.normals[i]!, mesh.normals[i + 1]!, mesh.normals[i + 2]!)).toBeCloseTo(1, 5);
      const floor = mesh.materials.find((m) => m.name === 'floor')!;
      const box = mesh.materials.find((m) => m.name === 'box')!;
      // A .gltf's texture goes by its file name, an embedded one by its name.
      const map = form === 'gltf' ? 'checker.png' : 'checker';
      expect(floor.diffuseMap).toBe(map);
      expect(box.diffuse).toEqual([0.6, 0.6, 0.6]);
      expect(images.map((i) => [i.name, i.mimeType])).toEqual([[map, 'image/png']]);
      expect(Buffer.from(images[0]!.bytes).equals(Buffer.from(fixture('checker.png')))).toBe(true);
    });
  }

  it('reads a meshopt-compressed GLB (EXT_meshopt_compression, required) as the same scene', async () => {
    const plain = await parseGltf({ file: 'boxes.glb', glb: fixture('boxes.glb'), resources: {}, warnings: [] });
    const { mesh } = await parseGltf({ file: 'boxes-meshopt.glb', glb: fixture('boxes-meshopt.glb'), resources: {}, warnings: [] });
    expect(triangleCount(mesh)).toBe(36);
    expect(mesh.positions.length).toBe(plain.mesh.positions.length);
    let worst = 0;
    for (let i = 0; i < mesh.positions.length; i++) worst = Math.max(worst, Math.abs(mesh.positions[i]! - plain.mesh.positions[i]!));
    expect(worst).toBeLessThan(1e-3);
  });

  it('reads a quantized GLB (KHR_mesh_quantization, required: 16-bit positions under a scaling node, normalized 8-bit normals and 16-bit texture coordinates) as the same scene', async () => {
    const plain = await parseGltf({ file: 'boxes.glb', glb: fixture('boxes.glb'), resources: {}, warnings: [] });
    const { mesh } = await parseGltf({ file: 'boxes-quantized.glb', glb: fixture('boxes-quantized.glb'), resources: {}, warnings: [] });
    expect(triangleCount(mesh)).toBe(36);
    const worst = (a: ArrayLike<number>, b: ArrayLike<number>) => {
      expect(a.length).toBe(b.length);
      let out = 0;
      for (let i = 0; i < a.length; i++) out = Math.max(out, Math.abs(a[i]! - b[i]!));
      return out;
    };
    // Half a millimetre of rounding, placed by the node's scale (without it the boxes would be a thousand times too big).
    expect(worst(mesh.positions, plain.mesh.positions)).toBeLessThanOrEqual(0.0005 + 1e-6);
    // The axis-aligned normals and the corner texture coordinates are exact in the integers' steps.
    expect(worst(mesh.normals!, plain.mesh.normals!)).toBeLessThan(1e-6);
    expect(worst(mesh.uvs!, plain.mesh.uvs!)).toBeLessThan(1e-6);
  });

  it('loads a .gltf by URL through the loader: fetches its .bin and image beside it, and nothing the policy refuses', async () => {
    const { fetch, asked } = recordingFetch();
    const { mesh } = await loadModel('http://example.test/models/boxes.gltf', { fetch, mainThread: true });
    expect(triangleCount(mesh)).toBe(36);
    expect(asked).toEqual(['http://example.test/models/boxes.gltf', 'http://example.test/models/boxes.bin', 'http://example.test/models/checker.png']);
    // A buffer named outside the model's folder is not fetched; its file name beside the model is tried instead.
    const json = JSON.parse(readFileSync(join(GLTF_FIXTURES, 'boxes.gltf'), 'utf8'));
    json.buffers[0].uri = '../../secret/boxes.bin';
    const escaping = recordingFetch();
    const patched = (async (input: RequestInfo | URL) => (String(input).endsWith('escape.gltf') ? new Response(JSON.stringify(json)) : escaping.fetch(input))) as typeof globalThis.fetch;
    const loaded = await loadModel('http://example.test/models/escape.gltf', { fetch: patched, mainThread: true });
    expect(escaping.asked).not.toContain('http://example.test/secret/boxes.bin');
    expect(loaded.mesh.warnings.join('\n')).toMatch(/'\.\.\/\.\.\/secret\/boxes\.bin' resolves to http:\/\/example\.test\/secret\/boxes\.bin, outside the model's folder; not fetched/);
    // Where no file of that name lies beside the model either, the error says the policy refused it, not only the 404.
    json.buffers[0].uri = '../../secret/elsewhere.bin';
    const refusing = (async (input: RequestInfo | URL) => (String(input).endsWith('escape.gltf') ? new Response(JSON.stringify(json)) : escaping.fetch(input))) as typeof globalThis.fetch;
    await expect(loadModel('http://example.test/models/escape.gltf', { fetch: refusing, mainThread: true })).rejects.toThrow(/its buffer 0 '\.\.\/\.\.\/secret\/elsewhere\.bin' could not be loaded \(HTTP 404\): .*outside the model's folder; not fetched/);
  });

  it('a broken file is a ModelError that names it and says what is wrong', async () => {
    const { fetch } = recordingFetch();
    await expect(loadModel('http://example.test/models/broken.glb', { fetch, mainThread: true })).rejects.toThrow(ModelError);
    await expect(loadModel('http://example.test/models/broken.glb', { fetch, mainThread: true })).rejects.toThrow(/^broken\.glb: is not a glTF this reader can read/);
    const notJson = (async () => new Response('{ "asset": ')) as typeof globalThis.fetch;
    await expect(loadModel('http://example.test/models/x.gltf', { fetch: notJson, mainThread: true })).rejects.toThrow(/^x\.gltf: is not glTF JSON/);
    const notGlb = (async () => new Response(new Uint8Array(64))) as typeof globalThis.fetch;
    await expect(loadModel('http://example.test/models/x.glb', { fetch: notGlb, mainThread: true })).rejects.toThrow(/^x\.glb: is not a GLB \(no glTF magic/);
    // A missing buffer is fatal; a missing image is a warning and the material colour.
    const noBin = (async (input: RequestInfo | URL) => (String(input).endsWith('.bin') ? new Response(null, { status: 404 }) : fetch(input))) as typeof globalThis.fetch;
    await expect(loadModel('http://example.test/models/boxes.gltf', { fetch: noBin, mainThread: true })).rejects.toThrow(/^boxes\.gltf: its buffer 0 'boxes\.bin' could not be loaded \(HTTP 404\)/);
    const noPng = (async (input: RequestInfo | URL) => (String(input).endsWith('.png') ? new Response(null, { status: 404 }) : fetch(input))) as typeof globalThis.fetch;
    const { mesh } = await loadModel('http://example.test/models/boxes.gltf', { fetch: noPng, mainThread: true });
    expect(mesh.warnings.join('\n')).toMatch(/boxes\.gltf: image 0 'checker\.png' could not be loaded \(HTTP 404\); its materials use their colour/);
  });

  it('a mutated GLB or glTF JSON either reads or is a ModelError, in bounded time, never another error', async () => {
    const glb = fixture('boxes.glb');
    const json = readFileSync(join(GLTF_FIXTURES, 'boxes.gltf'), 'utf8');
    const resources = { 'boxes.bin': fixture('boxes.bin'), 'checker.png': fixture('checker.png') };
    const outcome = async (run: () => Promise<unknown>) => {
      const started = performance.now();
      try {
        await run();
      } catch (error) {
        if (!(error instanceof ModelError)) throw error;
      }
      return performance.now() - started;
    };
    // Each case within many times what the intact file takes to read here and now (harness/work-budget.ts).
    const bound = budget(await timeOfAsync(() => parseGltf({ file: 'boxes.glb', glb: glb.slice(), resources: {}, warnings: [] }), 5), 40, 200);
    await fc.assert(
      fc.asyncProperty(fc.array(fc.tuple(fc.nat(glb.length - 1), fc.integer({ min: 0, max: 255 })), { minLength: 1, maxLength: 8 }), fc.nat(glb.length), async (edits, cut) => {
        const bytes = glb.slice(0, Math.max(20, cut));
        for (const [at, value] of edits) if (at < bytes.length) bytes[at] = value;
        expect(await outcome(() => parseGltf({ file: 'fuzz.glb', glb: bytes, resources: {}, warnings: [] }))).toBeLessThan(bound);
      }),
      { numRuns: 300, seed: 29 },
    );
    await fc.assert(
      fc.asyncProperty(fc.nat(json.length), fc.string({ maxLength: 12 }), async (at, insert) => {
        const text = json.slice(0, at) + insert + json.slice(at + insert.length);
        let parsed: unknown;
        try {
          parsed = JSON.parse(text);
        } catch {
          return;
        }
        expect(await outcome(() => parseGltf({ file: 'fuzz.gltf', json: parsed, resources, warnings: [] }))).toBeLessThan(bound);
      }),
      { numRuns: 300, seed: 29 },
    );
  }, 120_000);
});

/** A .gltf of one primitive (positions, optional indices and UVs, a mode) placed by `nodes` nodes, its buffer handed over beside it. */
function tinyGltf(options: { positions: number[]; indices?: number[]; mode?: number; positionType?: string; uvs?: number[]; nodes?: number }): JsonGltf {
  const p = Float32Array.from(options.positions);
  const i = options.indices ? Uint32Array.from(options.indices) : undefined;
  const t = options.uvs ? Float32Array.from(options.uvs) : undefined;
  const parts = [p, ...(i ? [i] : []), ...(t ? [t] : [])];
  const bytes = new Uint8Array(parts.reduce((n, a) => n + a.byteLength, 0));
  const views: { buffer: number; byteOffset: number; byteLength: number }[] = [];
  let offset = 0;
  for (const a of parts) {
    bytes.set(new Uint8Array(a.buffer), offset);
    views.push({ buffer: 0, byteOffset: offset, byteLength: a.byteLength });
    offset += a.byteLength;
  }
  const type = options.positionType ?? 'VEC3';
  const size = type === 'VEC3' ? 3 : 1;
  const accessors: Record<string, unknown>[] = [{ bufferView: 0, componentType: 5126, count: p.length / size, type, ...(size === 3 ? { min: [-1e3, -1e3, -1e3], max: [1e3, 1e3, 1e3] } : {}) }];
  const attributes: Record<string, number> = { POSITION: 0 };
  let indicesAccessor: number | undefined;
  if (i) {
    indicesAccessor = accessors.length;
    accessors.push({ bufferView: 1, componentType: 5125, count: i.length, type: 'SCALAR' });
  }
  if (t) {
    attributes.TEXCOORD_0 = accessors.length;
    accessors.push({ bufferView: views.length - 1, componentType: 5126, count: t.length / 2, type: 'VEC2' });
  }
  const nodeCount = options.nodes ?? 1;
  const json = {
    asset: { version: '2.0' },
    scene: 0,
    scenes: [{ nodes: Array.from({ length: nodeCount }, (_, k) => k) }],
    nodes: Array.from({ length: nodeCount }, (_, k) => ({ mesh: 0, translation: [k, 0, 0] })),
    meshes: [{ name: 'm', primitives: [{ attributes, ...(indicesAccessor !== undefined ? { indices: indicesAccessor } : {}), mode: options.mode ?? 4 }] }],
    accessors,
    bufferViews: views,
    buffers: [{ uri: 'b.bin', byteLength: bytes.byteLength }],
  };
  return { file: 'tiny.gltf', json, resources: { 'b.bin': bytes }, warnings: [] };
}

describe('glTF that lies about its size or shape', () => {
  const quad = [0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0];
  it('refuses an index at or past the vertex count, naming the mesh, primitive and index', async () => {
    await expect(parseGltf(tinyGltf({ positions: quad.slice(0, 9), indices: [0, 1, 7] }))).rejects.toThrow(/tiny\.gltf.*mesh 'm', primitive 0: index 2 is 7, past its 3 vertices/);
    await expect(parseGltf(tinyGltf({ positions: quad.slice(0, 9), indices: [0, 1, 65535] }))).rejects.toThrow(/index 2 is 65535, past its 3 vertices/);
  });
  it('draws triangle strips and fans (modes 5 and 6) with the winding of their first triangle', async () => {
    for (const mode of [5, 6]) {
      const { mesh } = await parseGltf(tinyGltf({ positions: quad, indices: mode === 5 ? [0, 1, 3, 2] : [0, 1, 2, 3], mode }));
      expect(triangleCount(mesh), `mode ${mode}`).toBe(2);
      // Both triangles face +z (counter-clockwise seen from +z), as the quad's first does.
      const idx = mesh.groups[0]!.indices;
      for (let t = 0; t < 2; t++) {
        const [a, b, c] = [idx[3 * t]!, idx[3 * t + 1]!, idx[3 * t + 2]!].map((v) => [mesh.positions[3 * v]!, mesh.positions[3 * v + 1]!]);
        expect((b![0]! - a![0]!) * (c![1]! - a![1]!) - (b![1]! - a![1]!) * (c![0]! - a![0]!), `mode ${mode}, triangle ${t}`).toBeGreaterThan(0);
      }
    }
  });
  it('refuses a SCALAR POSITION and a TEXCOORD_0 shorter than POSITION, naming them', async () => {
    await expect(parseGltf(tinyGltf({ positions: quad.slice(0, 9), positionType: 'SCALAR' }))).rejects.toThrow(/POSITION is SCALAR, not VEC3/);
    await expect(parseGltf(tinyGltf({ positions: quad.slice(0, 9), indices: [0, 1, 2], uvs: [0, 0, 1, 0] }))).rejects.toThrow(/TEXCOORD_0 holds 2 VEC2 for 3 positions/);
  });
  it('stops instancing at its stated budget: one mesh under many nodes is refused once they place more than MAX_VERTICES, in bounded time', async () => {
    const grid = 1000;
    const positions: number[] = [];
    for (let k = 0; k < grid * 3; k++) positions.push(k % 7, k % 5, k % 3);
    const started = performance.now();
    await expect(parseGltf(tinyGltf({ positions, nodes: 2000 }))).rejects.toThrow(/its nodes place 6000000 vertices, more than the 4000000 the reader takes/);
    // Reported, not held to a wall-clock limit (timings belong in benchmarks).
    console.log(`[gltf] 2000 nodes x ${grid * 3} vertices refused in ${Math.round(performance.now() - started)} ms`);
  });

  it("takes an app's own budget (LoadOptions.limits): lower refuses what the default reads, and the message names the option", async () => {
    const positions = [0, 0, 0, 1, 0, 0, 0, 1, 0];
    const { mesh } = await parseGltf(tinyGltf({ positions, indices: [0, 1, 2], nodes: 10 }));
    expect(mesh.positions.length / 3).toBe(30);
    await expect(parseGltf({ ...tinyGltf({ positions, indices: [0, 1, 2], nodes: 10 }), limits: { vertices: 20, triangles: 100 } })).rejects.toThrow(/its nodes place 30 vertices, more than the 20 the reader takes .*LoadOptions\.limits raises it/);
    await expect(parseGltf({ ...tinyGltf({ positions, indices: [0, 1, 2], nodes: 10 }), limits: { vertices: 100, triangles: 5 } })).rejects.toThrow(/its nodes place more than 5 triangles .*LoadOptions\.limits raises it/);
    // Through loadModel, on the page's thread here (Node): the option reaches the reader, and a bad one is refused by name.
    const input = tinyGltf({ positions, indices: [0, 1, 2], nodes: 10 });
    const files: Record<string, Uint8Array> = { 'http://example.test/m/tiny.gltf': new TextEncoder().encode(JSON.stringify(input.json)), 'http://example.test/m/b.bin': input.resources['b.bin']! };
    const fetch = (async (url: string) => (files[url] ? new Response(files[url] as Uint8Array<ArrayBuffer>) : new Response('', { status: 404 }))) as typeof globalThis.fetch;
    await expect(loadModel('http://example.test/m/tiny.gltf', { fetch, mainThread: true, limits: { vertices: 20 } })).rejects.toThrow(/more than the 20 the reader takes/);
    expect((await loadModel('http://example.test/m/tiny.gltf', { fetch, mainThread: true, limits: { vertices: 30 } })).mesh.positions.length).toBe(90);
    await expect(loadModel('http://example.test/m/tiny.gltf', { fetch, limits: { vertices: -1 } })).rejects.toThrow(/option 'limits\.vertices' = -1 must be a whole number above 0/);
    await expect(loadModel('http://example.test/m/tiny.gltf', { fetch, limits: { meshes: 3 } as never })).rejects.toThrow(/option 'limits' has 'meshes'; it takes 'vertices' and 'triangles'/);
  });
});

describe('glTF whose JSON claims more than its bytes hold', () => {
  const base = () => tinyGltf({ positions: [0, 0, 0, 1, 0, 0, 0, 1, 0], indices: [0, 1, 2] });
  const withJson = (edit: (json: Record<string, any>) => void) => {
    const input = base();
    edit(input.json as Record<string, any>);
    return input;
  };
  const cases: [string, (json: Record<string, any>) => void, RegExp][] = [
    ['a sparse accessor with no view claiming 3e7 elements', (j) => j.accessors.push({ componentType: 5126, count: 3e7, type: 'VEC3', sparse: { count: 1, indices: { bufferView: 1, componentType: 5125 }, values: { bufferView: 0 } } }), /accessors\[2\] has no buffer view and claims 30000000 elements, more than the 4000000/],
    ['sparse.count 1e9 on a small view', (j) => (j.accessors[0].sparse = { count: 1e9, indices: { bufferView: 1, componentType: 5125 }, values: { bufferView: 0 } }), /accessors\[0\]\.sparse\.count is 1000000000, for 3 elements/],
    ['an accessor counting past its view', (j) => (j.accessors[0].count = 1e6), /accessors\[0\] needs 12000000 bytes of bufferViews\[0\], which holds 36/],
    ['a dangling bufferView', (j) => (j.accessors[0].bufferView = 99), /accessors\[0\]\.bufferView is 99, of 2 bufferViews/],
    ['a dangling buffer', (j) => (j.bufferViews[0].buffer = 99), /bufferViews\[0\]\.buffer is 99, of 1 buffers/],
    ['a dangling node', (j) => (j.scenes[0].nodes = [99]), /scenes\[0\]\.nodes\[0\] is 99, of 1 nodes/],
    ['a dangling scene', (j) => (j.scene = 99), /scene is 99, of 1 scenes/],
    ['componentType 9999', (j) => (j.accessors[0].componentType = 9999), /accessors\[0\]\.componentType is 9999, not one glTF defines/],
    ['no asset', (j) => delete j.asset, /has no asset\.version/],
    ['a buffer claiming more than its file', (j) => (j.buffers[0].byteLength = 1e6), /buffers\[0\] claims 1000000 bytes and holds 48/],
  ];
  for (const [label, edit, message] of cases) {
    it(`refuses ${label}, naming the field, before anything is allocated`, async () => {
      const error = await parseGltf(withJson(edit)).then(() => undefined, (e: Error) => e);
      expect(error).toBeInstanceOf(ModelError);
      expect(error!.message).toMatch(/tiny\.gltf/);
      expect(error!.message).toMatch(message);
    });
  }
});

describe('a GLB whose buffer and image are files beside it (valid glTF)', () => {
  it('reads as the same scene as the .gltf that names the same files', async () => {
    const text = readFileSync(join(GLTF_FIXTURES, 'boxes.gltf'), 'utf8');
    const jsonBytes = new TextEncoder().encode(text.padEnd(Math.ceil(text.length / 4) * 4, ' '));
    const glb = new Uint8Array(20 + jsonBytes.length);
    const view = new DataView(glb.buffer);
    view.setUint32(0, 0x46546c67, true);
    view.setUint32(4, 2, true);
    view.setUint32(8, glb.length, true);
    view.setUint32(12, jsonBytes.length, true);
    view.setUint32(16, 0x4e4f534a, true);
    glb.set(jsonBytes, 20);
    const resources = { 'boxes.bin': fixture('boxes.bin'), 'checker.png': fixture('checker.png') };
    const fromGlb = await parseGltf({ file: 'beside.glb', glb, resources, warnings: [] });
    const fromGltf = await parseGltf({ file: 'boxes.gltf', json: JSON.parse(text), resources, warnings: [] });
    expect(Array.from(fromGlb.mesh.positions)).toEqual(Array.from(fromGltf.mesh.positions));
    expect(fromGlb.images.map((i) => i.name)).toEqual(fromGltf.images.map((i) => i.name));
  });
});

describe('glTF buffers in data: URIs', () => {
  const input = (uri: string) => {
    const base = tinyGltf({ positions: [0, 0, 0, 1, 0, 0, 0, 1, 0], indices: [0, 1, 2] });
    const json = base.json as Record<string, any>;
    json.buffers[0].uri = uri;
    return { ...base, resources: {} };
  };
  it('read when the base64 holds the bytes; refused by name when it is not base64 or holds fewer bytes than claimed', async () => {
    const bytes = (tinyGltf({ positions: [0, 0, 0, 1, 0, 0, 0, 1, 0], indices: [0, 1, 2] }).resources['b.bin'])!;
    const good = `data:application/octet-stream;base64,${Buffer.from(bytes).toString('base64')}`;
    const { mesh } = await parseGltf(input(good));
    expect(mesh.positions.length).toBe(9);
    await expect(parseGltf(input('data:application/octet-stream;base64,!!!not base64!!!'))).rejects.toThrow(/buffers\[0\]'s data: URI holds characters that are not base64/);
    await expect(parseGltf(input('data:application/octet-stream;base64,AAAA'))).rejects.toThrow(/buffers\[0\] claims 48 bytes and holds 3/);
    await expect(parseGltf(input('data:text/plain,hello'))).rejects.toThrow(/buffers\[0\] is a data: URI that is not base64/);
  });
});
