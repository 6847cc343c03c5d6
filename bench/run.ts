/**
 * npm run bench: alchemy-ao's passes timed in headless Chromium, one fixed scene and camera per
 * resolution, medians with min and max over the timed frames after a warm-up. Per pass: GPU
 * milliseconds from EXT_disjoint_timer_query_webgl2; per frame: wall milliseconds synced by a
 * readPixels. Beside them, the floor: a bare pass doing the same number of depth fetches.
 *
 *   npm run bench                      the room (and Sibenik when ../shared/models has it),
 *                                      1280x720 and 1920x1080, 21 frames per configuration in
 *                                      3 rounds of 7, each after 2 of warm-up
 *   npm run bench -- --quick           a tiny size and 2 frames: every row, for the test
 *   npm run bench -- --out DIR --frames N --rounds R --sizes 1280x720,640x360 --no-sibenik --no-peers
 *                    --only TEXT   (only the configurations whose name contains TEXT)
 *                    --peers A,B   (only the peers whose name contains A or B)
 *                    --no-rmse     (skip the ray-traced reference and the RMSE column)
 *
 * Rounds: every configuration of a size (ours on each scene, and every peer, each on its own
 * page, all open at once) runs a few frames, then the next one, and the whole sequence repeats.
 * This machine's speed wanders (up to 2x within minutes, from neighbours on the host); a stall
 * that lasts a minute then lands on one round of every configuration rather than on all the
 * frames of one. A row's median is the median of its rounds' medians; min and max are over
 * every timed frame.
 *
 * Writes DIR/bench.json (default bench/out/) and the AO image of every configuration.
 */
import { existsSync, mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { join, resolve } from 'node:path';
import { PNG } from 'pngjs';
import { FILTERS, type Params } from '../src/params.js';
import { TECHNIQUES } from '../src/techniques/names.js';
import { buildRoom } from '../src/scene/builtin.js';
import type { MeshData } from '../src/scene/mesh.js';
import { parseObj } from '../src/scene/obj.js';
import { parseArgs } from '../harness/args.js';
import { machineInfo } from '../harness/machine.js';
import { rmse, srgbToLinear } from '../harness/metrics.js';
import { groundTruthAt, pointsAt } from '../harness/truth/reference.js';
import { launchBrowser, openPage, startDemoServer, withoutKnownSceneNoise } from '../harness/browser.js';
import { repoRoot, sharedModelsDir } from '../harness/paths.js';
import { isOurs, PEERS as PEER_NAMES } from '../harness/peer-names.js';
import { ratioTable, type PeersData } from '../harness/comparison.js';

/** Exported as types only (scripts/docs.ts reads bench.json with them). */
export interface Stat {
  median: number;
  min: number;
  max: number;
}

export interface Row {
  scene: string;
  size: string;
  config: string;
  samples?: number;
  filter?: string;
  /** GPU ms per pass (timer queries). */
  passes: Record<string, Stat>;
  /** GPU ms of the whole frame: the sum of its passes, per frame. */
  gpuFrame?: Stat;
  /** Wall ms per readPixels-synced frame. */
  wallFrame: Stat;
  image?: string;
  /** RMSE of the frame's obscurance against the ray-traced reference (Rouabeh 2018, §4.5), over the sampled foreground pixels. */
  rmse?: number;
}

const { flag, option } = parseArgs();
const quick = flag('quick');
const outDir = resolve(option('out') ?? join(repoRoot, 'bench/out'));
const frames = Number(option('frames') ?? (quick ? 2 : 21));
const rounds = Math.max(1, Number(option('rounds') ?? (quick ? 1 : 3)));
const framesPerRound = Math.max(1, Math.ceil(frames / rounds));
const warmup = quick ? 1 : 2;
const sizes = (option('sizes') ?? (quick ? '64x36' : '1280x720,1920x1080')).split(',').map((s) => s.split('x').map(Number) as [number, number]);
const SAMPLES = [8, 16, 32];

function median(values: readonly number[]): number {
  const sorted = [...values].sort((a, b) => a - b);
  const mid = sorted.length >> 1;
  return sorted.length % 2 ? sorted[mid]! : (sorted[mid - 1]! + sorted[mid]!) / 2;
}

/** Per round, the timed frames' values: the median of the rounds' medians, min and max over all frames. */
function stat(perRound: readonly number[][]): Stat {
  const rounds = perRound.filter((r) => r.length > 0);
  const all = rounds.flat();
  return { median: median(rounds.map(median)), min: Math.min(...all), max: Math.max(...all) };
}

/** One frame's GPU ms, the sum of its passes, for each frame of a round. */
function gpuFrames(passes: Record<string, number[]>): number[] {
  const lists = Object.values(passes);
  if (lists.length === 0) return [];
  const n = Math.min(...lists.map((l) => l.length));
  return Array.from({ length: n }, (_, i) => lists.reduce((sum, l) => sum + l[i]!, 0));
}

/** What one configuration's rounds collected. */
interface Timings {
  passes: Record<string, number[][]>;
  gpu: number[][];
  wall: number[][];
}

function addRound(t: Timings, result: { passes: Record<string, number[]>; wall: number[] }): void {
  for (const [k, v] of Object.entries(result.passes)) (t.passes[k] ??= []).push(v);
  t.gpu.push(gpuFrames(result.passes));
  t.wall.push(result.wall);
}

function timed(t: Timings): Pick<Row, 'passes' | 'gpuFrame' | 'wallFrame'> {
  const gpu = t.gpu.filter((r) => r.length > 0);
  return { passes: Object.fromEntries(Object.entries(t.passes).map(([k, v]) => [k, stat(v)])), ...(gpu.length ? { gpuFrame: stat(gpu) } : {}), wallFrame: stat(t.wall) };
}

const shared = sharedModelsDir();
const scenes: { name: string; url?: string; mesh: () => MeshData }[] = [{ name: 'room', mesh: buildRoom }];
const sibenik = shared ? join(shared, 'sibenik/sibenik.obj') : undefined;
if (!quick && !flag('no-sibenik')) {
  if (sibenik && existsSync(sibenik)) {
    const dir = join(shared!, 'sibenik');
    scenes.push({ name: 'sibenik', url: `/@fs${sibenik}`, mesh: () => parseObj({ obj: readFileSync(sibenik, 'utf8'), objFile: 'sibenik.obj', mtl: [{ text: readFileSync(join(dir, 'sibenik.mtl'), 'utf8'), file: 'sibenik.mtl' }] }) });
  } else console.warn('[skip] Sibenik not found in ../shared/models: benchmarking the room only');
}
/** The RMSE column: the reference is traced at about this many pixels of each frame (a regular grid), with this many rays each. */
const RMSE_POINTS = quick ? 400 : 57_600;
const RMSE_RAYS = quick ? 16 : 256;
const withRmse = !flag('no-rmse');

const only = option('only');
const configs: { config: string; patch: Partial<Params>; samples?: number; filter?: string; floor?: number; unrolled?: boolean }[] = [
  ...SAMPLES.flatMap((n) => [
    { config: `floor: ${n} depth fetches`, patch: {}, floor: n },
    { config: `floor: ${n} depth fetches, unrolled`, patch: {}, floor: n, unrolled: true },
  ]),
  // GTAO, the default technique, at each N with and without its filter, and at half resolution.
  ...SAMPLES.flatMap((samples) => (['none', 'bilateral'] as const).map((filter) => ({ config: `gtao N=${samples} ${filter}`, patch: { technique: 'gtao' as const, samples, filter }, samples, filter }))),
  ...(['none', 'bilateral'] as const).map((filter) => ({ config: `gtao N=16 ${filter}, half resolution`, patch: { technique: 'gtao' as const, samples: 16, filter, resolution: 'half' as const }, samples: 16, filter })),
  // The depth MIP chain: its own pass, and what it saves GTAO's far steps at each N.
  ...SAMPLES.map((samples) => ({ config: `gtao N=${samples} bilateral, depth MIP chain`, patch: { technique: 'gtao' as const, samples, filter: 'bilateral' as const, depthMips: true }, samples, filter: 'bilateral' })),
  // GTAO's thickness model (XeGTAO's thin occluder compensation): one multiply a step, beside the row without.
  { config: 'gtao N=16 bilateral, thin compensation 1', patch: { technique: 'gtao' as const, samples: 16, filter: 'bilateral' as const, gtaoThinCompensation: 1 }, samples: 16, filter: 'bilateral' },
  // Its slabs (on by default): the row without them is what the second elevation a step costs.
  { config: 'gtao N=16 bilateral, height field (no slabs)', patch: { technique: 'gtao' as const, samples: 16, filter: 'bilateral' as const, gtaoThickness: 0 }, samples: 16, filter: 'bilateral' },
  // The march's reach past r (the default): the row at r is what the longer steps cost in cache.
  { config: 'gtao N=16 bilateral, reach r (the paper\'s march)', patch: { technique: 'gtao' as const, samples: 16, filter: 'bilateral' as const, reach: 1 }, samples: 16, filter: 'bilateral' },
  { config: 'bitmask N=16 bilateral', patch: { technique: 'bitmask' as const, samples: 16, filter: 'bilateral' as const }, samples: 16, filter: 'bilateral' },
  { config: 'bitmask N=16 bilateral, depth MIP chain', patch: { technique: 'bitmask' as const, samples: 16, filter: 'bilateral' as const, depthMips: true }, samples: 16, filter: 'bilateral' },
  // What the defaults' guard band and the filter's normal weight cost: the defaults without each.
  { config: 'gtao N=16 bilateral, no guard band', patch: { technique: 'gtao' as const, samples: 16, filter: 'bilateral' as const, guardBand: 0 }, samples: 16, filter: 'bilateral' },
  { config: 'gtao N=16 bilateral, no guard band, no normal weight', patch: { technique: 'gtao' as const, samples: 16, filter: 'bilateral' as const, guardBand: 0, blurNormalPower: 0 }, samples: 16, filter: 'bilateral' },
  // Temporal accumulation's cost: the motion target and the temporal pass, beside the same rows without.
  { config: 'gtao N=16 bilateral, temporal', patch: { technique: 'gtao' as const, samples: 16, filter: 'bilateral' as const, temporal: true }, samples: 16, filter: 'bilateral' },
  { config: 'gtao N=16 bilateral, half resolution, temporal', patch: { technique: 'gtao' as const, samples: 16, filter: 'bilateral' as const, resolution: 'half' as const, temporal: true }, samples: 16, filter: 'bilateral' },
  ...SAMPLES.flatMap((samples) => FILTERS.map((filter) => ({ config: `alchemy N=${samples} ${filter}`, patch: { technique: 'alchemy' as const, samples, filter }, samples, filter }))),
  ...SAMPLES.flatMap((samples) =>
    (['none', 'bilateral'] as const).map((filter) => ({ config: `alchemy N=${samples} ${filter}, half resolution`, patch: { technique: 'alchemy' as const, samples, filter, resolution: 'half' as const }, samples, filter })),
  ),
  { config: 'crytek N=16 bilateral', patch: { technique: 'crytek' as const, samples: 16, filter: 'bilateral' as const }, samples: 16, filter: 'bilateral' },
  // The ray tracer: one frame at 1 and 4 rays a pixel, filtered, and 4 rays raw.
  ...[1, 4].map((rays) => ({ config: `raytraced ${rays} ray${rays > 1 ? 's' : ''} bilateral`, patch: { technique: 'raytraced' as const, rays, filter: 'bilateral' as const }, filter: 'bilateral' })),
  { config: 'raytraced 4 rays none', patch: { technique: 'raytraced' as const, rays: 4, filter: 'none' as const }, filter: 'none' },
  // The thesis' sampling, a normal-oriented hemisphere, against the default screen-space disk.
  ...(['none', 'bilateral'] as const).map((filter) => ({ config: `alchemy N=16 ${filter}, hemisphere samples`, patch: { technique: 'alchemy' as const, samples: 16, filter, sampleSpace: 'hemisphere' as const }, samples: 16, filter })),
  // The thesis' future-work question: is the kernel faster in a texture than in uniforms?
  ...[16].map((samples) => ({ config: `alchemy N=${samples} none, kernel in uniforms`, patch: { technique: 'alchemy' as const, samples, filter: 'none' as const, kernelStorage: 'uniforms' as const }, samples, filter: 'none' })),
].filter((c) => !only || c.config.includes(only));

/** The peers run on the built-in room only: their pages build it themselves, as three meshes. */
const ALL_PEERS: readonly string[] = PEER_NAMES;
const peerFilter = option('peers');
const PEERS = peerFilter ? ALL_PEERS.filter((p) => peerFilter.split(',').some((name) => p.includes(name))) : ALL_PEERS;
const withPeers = !flag('no-peers');

const total = rounds * sizes.length * (scenes.length * configs.length + (withPeers ? PEERS.length : 0));
let done = 0;
const started = Date.now();
const progress = (label: string) => {
  done++;
  const elapsed = (Date.now() - started) / 1000;
  const eta = (elapsed / done) * (total - done);
  const bar = '#'.repeat(Math.round((done / total) * 30)).padEnd(30, '.');
  process.stderr.write(`\r[${bar}] ${done}/${total} ${label.padEnd(52)} ${elapsed.toFixed(0)} s, ETA ${eta.toFixed(0)} s `);
};

type Call = <T>(method: string, ...callArgs: unknown[]) => Promise<T>;

/**
 * The ray-traced reference of this scene's bench frame (study/reference.ts), traced at every
 * stride-th pixel of every stride-th row (about RMSE_POINTS of them) and cached like the study's.
 */
async function reference(scene: (typeof scenes)[number], width: number, height: number, call: Call): Promise<{ ao: Float32Array; stride: number; standardError: number }> {
  const stride = Math.max(1, Math.round(Math.sqrt((width * height) / RMSE_POINTS)));
  const g = await call<{ pixels: { x: number; y: number }[]; z: number[]; n: number[]; view: number[]; projection: number[] }>('gbufferSamples', stride);
  const started = Date.now();
  const truth = await groundTruthAt(
    () => pointsAt(g.pixels, width, height, (i) => g.z[i]!, (i) => g.n.slice(i * 3, i * 3 + 3), g.projection),
    scene.mesh(),
    g.view,
    { radius: 1, rays: RMSE_RAYS, seed: 1 },
    { bench: scene.name, width, height, stride, projection: g.projection },
  );
  process.stderr.write(`\rreference ${scene.name} ${width}x${height}: ${g.pixels.length} points x ${RMSE_RAYS} rays, standard error ${truth.standardError.toFixed(4)}, ${((Date.now() - started) / 1000).toFixed(0)} s\n`);
  return { ao: truth.ao, stride, standardError: truth.standardError };
}

/**
 * A peer's AO-only canvas at the reference's pixels, as linear obscurance. The canvas went
 * through three's OutputPass, which encodes sRGB, so it is decoded; rows are top-down there.
 */
function peerSamples(png: Buffer, stride: number): Float32Array {
  const image = PNG.sync.read(png);
  const out: number[] = [];
  for (let y = stride >> 1; y < image.height; y += stride) {
    for (let x = stride >> 1; x < image.width; x += stride) {
      const c = image.data[((image.height - 1 - y) * image.width + x) * 4]! / 255;
      out.push(srgbToLinear(c));
    }
  }
  return Float32Array.from(out);
}

const truths = new Map<string, { ao: Float32Array; stride: number; standardError: number }>();
const server = await startDemoServer(shared ? [shared] : []);
const browser = await launchBrowser();
const rows: Row[] = [];
let info: Record<string, unknown> = {};
const empty = (): Timings => ({ passes: {}, gpu: [], wall: [] });

/** Opens one of the bench's pages and returns a caller for its window API, checked for page errors at the end. */
async function open(file: string, ready: string, api: string, width: number, height: number) {
  const { page, problems } = await openPage(browser.browser, `${server.url}/bench/${file}`, { width, height });
  await page.waitForFunction((name) => name in window, { timeout: 120_000 }, ready);
  const call = <T>(method: string, ...callArgs: unknown[]) =>
    page.evaluate((name, m, a) => (window as unknown as Record<string, Record<string, (...x: unknown[]) => unknown>>)[name]![m]!(...a), api, method, callArgs) as Promise<T>;
  // Each timed call brings its page to the front, so no page runs as a throttled background tab.
  const front = async <T>(method: string, ...callArgs: unknown[]) => {
    await page.bringToFront();
    return call<T>(method, ...callArgs);
  };
  return { page, problems, call, front };
}

mkdirSync(outDir, { recursive: true });

try {
  for (const [width, height] of sizes) {
    // Every page of this size is opened and settled first, then the rounds run over all of them.
    const ours = [];
    for (const scene of scenes) {
      const p = await open('index.html', 'alchemyBenchReady', 'alchemyBench', width, height);
      info = { ...info, ...(await p.call<Record<string, unknown>>('info')) };
      const { triangles, bvh } = await p.call<{ triangles: number; bvh: { buildMs: number; uploadMs: number; bytes: number; nodes: number } }>('setup', width, height, scene.url);
      info = { ...info, [`${scene.name}Triangles`]: triangles, [`${scene.name}Bvh`]: bvh };
      const truth = withRmse ? await reference(scene, width, height, p.call) : undefined;
      if (truth) truths.set(`${scene.name} ${width}x${height}`, truth);
      // Settle: a fresh page renders its first frames (shader JIT, the renderer's threads
      // starting) slower, and those must not be charged to whichever configuration comes first
      // (in one run the 16-fetch floor read 212 ms this way, against 83-107 ms settled).
      await p.front('run', {}, quick ? 1 : 15, quick ? 0 : 5);
      ours.push({ scene, truth, ...p, timings: configs.map(empty) });
    }
    const peers = [];
    for (const peer of withPeers ? PEERS : []) {
      // A page per peer: each brings its own renderer and GL state.
      const p = await open('peers.html', 'alchemyPeersReady', 'alchemyPeers', width, height);
      await p.call('setup', width, height, peer);
      await p.front('run', 1, quick ? warmup : 10);
      peers.push({ peer, ...p, timings: empty() });
    }
    for (let round = 0; round < rounds; round++) {
      for (const o of ours) {
        for (const [i, c] of configs.entries()) {
          addRound(
            o.timings[i]!,
            c.floor
              ? await o.front<{ passes: Record<string, number[]>; wall: number[] }>('floor', c.floor, framesPerRound, warmup, c.unrolled ?? false)
              : await o.front<{ passes: Record<string, number[]>; wall: number[] }>('run', c.patch, framesPerRound, warmup),
          );
          progress(`round ${round + 1}/${rounds} ${o.scene.name} ${width}x${height} ${c.config}`);
        }
      }
      for (const p of peers) {
        addRound(p.timings, await p.front<{ passes: Record<string, number[]>; wall: number[] }>('run', framesPerRound, warmup));
        progress(`round ${round + 1}/${rounds} room ${width}x${height} ${p.peer}`);
      }
    }
    for (const o of ours) {
      for (const [i, c] of configs.entries()) {
        const row: Row = { scene: o.scene.name, size: `${width}x${height}`, config: c.config, ...(c.samples ? { samples: c.samples } : {}), ...(c.filter ? { filter: c.filter } : {}), ...timed(o.timings[i]!) };
        if (!c.floor) {
          const file = `${o.scene.name}-${width}x${height}-${c.config.replace(/\W+/g, '-')}.png`;
          writeFileSync(join(outDir, file), Buffer.from(await o.call<string>('aoImage', c.patch), 'base64'));
          row.image = file;
          if (o.truth) row.rmse = rmse(o.truth.ao, Float32Array.from(await o.call<number[]>('aoSamples', c.patch, o.truth.stride)));
        }
        rows.push(row);
      }
      const errors = withoutKnownSceneNoise(o.problems.errors);
      if (errors.length) throw new Error(`bench page errors:\n${errors.join('\n')}`);
      await o.page.close();
    }
    for (const p of peers) {
      // Last: the AO-only view changes the peer's output for good.
      const file = `room-${width}x${height}-${p.peer.replace(/\W+/g, '-')}.png`;
      const png = Buffer.from(await p.call<string>('aoImage'), 'base64');
      writeFileSync(join(outDir, file), png);
      const truth = truths.get(`room ${width}x${height}`);
      const peerRmse = truth && p.peer !== 'plain render' ? rmse(truth.ao, peerSamples(png, truth.stride)) : undefined;
      rows.push({ scene: 'room', size: `${width}x${height}`, config: p.peer, ...timed(p.timings), image: file, ...(peerRmse !== undefined ? { rmse: peerRmse } : {}) });
      // three and n8ao warn on the console about their own settings; only page errors count.
      if (p.problems.errors.some((e) => e.startsWith('pageerror'))) throw new Error(`${p.peer}: ${p.problems.errors.join('\n')}`);
      await p.page.close();
    }
  }
} finally {
  process.stderr.write('\n');
  await browser.close();
  await server.close();
}

/** The speed issue's targets, as same-run ratios on the room at 1280x720 (or the first size run). */
function targets(): { name: string; value: number; limit: number; met: boolean }[] {
  const size = rows.some((r) => r.size === '1280x720') ? '1280x720' : `${sizes[0]![0]}x${sizes[0]![1]}`;
  const row = (config: string) => rows.find((r) => r.scene === 'room' && r.size === size && r.config === config);
  const frame = (config: string) => row(config)?.gpuFrame?.median;
  const pass = (config: string, name: string) => row(config)?.passes[name]?.median;
  const stage = (config: string) => {
    const r = row(config);
    return r ? Object.entries(r.passes).filter(([k]) => k !== 'gbuffer' && k !== 'shading').reduce((sum, [, v]) => sum + v.median, 0) : undefined;
  };
  const out: { name: string; value: number; limit: number; met: boolean }[] = [];
  const add = (name: string, value: number | undefined, limit: number) => {
    if (value !== undefined && Number.isFinite(value)) out.push({ name, value, limit, met: value <= limit });
  };
  // The defaults (GTAO), and Alchemy, the default before it, for the AO pass's own ratios.
  const full = 'gtao N=16 bilateral';
  const half = 'gtao N=16 bilateral, half resolution';
  const alchemy = 'alchemy N=16 bilateral';
  const n8ao = frame('N8AO default');
  if (n8ao) {
    add(`frame (${full}) / N8AO default frame`, frame(full)! / n8ao, 0.25);
    add(`frame (${half}) / N8AO default frame`, frame(half)! / n8ao, 0.25);
  }
  // "Below every other peer": against the fastest of them.
  // alchemy-ao's own three.js pass is not a peer: it is the rows above, in three's composer.
  const others = PEERS.filter((p) => p !== 'plain render' && p !== 'N8AO default' && !isOurs(p)).flatMap((p) => (frame(p) ? [{ p, ms: frame(p)! }] : []));
  if (others.length) {
    const fastest = others.reduce((a, b) => (b.ms < a.ms ? b : a));
    add(`frame (${full}) / fastest other peer (${fastest.p})`, frame(full)! / fastest.ms, 1);
    add(`frame (${half}) / fastest other peer (${fastest.p})`, frame(half)! / fastest.ms, 1);
  }
  add(`AO pass (${alchemy}) / floor, 16 fetches`, pass(alchemy, 'alchemy')! / pass('floor: 16 depth fetches', 'floor16')!, 1.5);
  add(`AO pass (${full}) / floor, 16 fetches (for information)`, pass(full, 'gtao')! / pass('floor: 16 depth fetches', 'floor16')!, Infinity);
  add(`AO pass (${full}) / AO pass (${alchemy}) (for information)`, pass(full, 'gtao')! / pass(alchemy, 'alchemy')!, Infinity);
  add(`frame (${full}) / frame (${alchemy})`, frame(full)! / frame(alchemy)!, 1);
  add(`bilateral / AO pass (${full})`, pass(full, 'bilateral')! / pass(full, 'gtao')!, 0.25);
  add(`obscurance stage, half / full resolution`, stage(half)! / stage(full)!, 0.5);
  const rmseFull = row(full)?.rmse;
  const rmseHalf = row(half)?.rmse;
  if (rmseFull && rmseHalf) add('RMSE vs ray-traced reference, half / full resolution', rmseHalf / rmseFull, 1.1);
  return out;
}

const targetList = targets();
const report = { date: new Date().toISOString(), quick, frames, rounds, framesPerRound, warmup, machine: machineInfo(), ...info, references: Object.fromEntries([...truths].map(([k, t]) => [k, { points: t.ao.length, rays: RMSE_RAYS, standardError: t.standardError }])), targets: targetList, rows };
writeFileSync(join(outDir, 'bench.json'), `${JSON.stringify(report, null, 2)}\n`);

// The terminal table: per-pass GPU medians (min-max), and the synced wall time.
const ms = (s?: Stat) => (s ? `${s.median.toFixed(1)} (${s.min.toFixed(1)}-${s.max.toFixed(1)})` : 'n/a');
console.log(`\n${String(info.renderer)}\n`);
console.log('| scene | size | configuration | G-buffer | AO | filter | resampling | shading | GPU frame | wall frame | RMSE |');
console.log('|---|---|---|---|---|---|---|---|---|---|---|');
for (const r of rows) {
  const floorPass = Object.entries(r.passes).find(([k]) => k.startsWith('floor'))?.[1];
  // The AO pass is timed under its technique's name.
  const ao = TECHNIQUES.map((t) => r.passes[t]).find(Boolean) ?? floorPass;
  const resampling = r.passes.downsample && r.passes.upsample ? `${(r.passes.downsample.median + r.passes.upsample.median).toFixed(1)}` : '-';
  console.log(`| ${r.scene} | ${r.size} | ${r.config} | ${ms(r.passes.gbuffer)} | ${ms(ao)} | ${r.filter && r.filter !== 'none' ? ms(r.passes[r.filter]) : '-'} | ${resampling} | ${ms(r.passes.shading)} | ${ms(r.gpuFrame)} | ${ms(r.wallFrame)} | ${r.rmse !== undefined ? r.rmse.toFixed(4) : '-'} |`);
}
console.log('\n| target | value | limit | met |\n|---|---|---|---|');
for (const t of targetList) console.log(`| ${t.name} | ${t.value.toFixed(3)} | ${Number.isFinite(t.limit) ? `<= ${t.limit}` : '-'} | ${Number.isFinite(t.limit) ? (t.met ? 'yes' : 'no') : '-'} |`);
// Quality per millisecond, as docs/comparison.md gives it: each tuned peer's held-out error from
// the last peers study (docs/data/peers.json) against this run's frame times.
const peersFile = join(repoRoot, 'docs/data/peers.json');
const mainSize = rows.some((r) => r.size === '1280x720') ? '1280x720' : `${sizes[0]![0]}x${sizes[0]![1]}`;
if (existsSync(peersFile) && rows.some((r) => r.config === 'alchemy-ao/three multiply')) {
  const frameMs = Object.fromEntries(rows.filter((r) => r.scene === 'room' && r.size === mainSize).map((r) => [r.config, r.gpuFrame?.median ?? r.wallFrame.median]));
  console.log(`\nQuality per ms: held-out RMSE from ${peersFile}, frame times (room ${mainSize}) from this run\n`);
  console.log(ratioTable(JSON.parse(readFileSync(peersFile, 'utf8')) as PeersData, { size: mainSize, ms: frameMs, line: 'this run' }));
}
console.log(`\nwrote ${join(outDir, 'bench.json')} (${rows.length} rows)`);
