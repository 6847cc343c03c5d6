/**
 * npm run bench: alchemy-ao's passes timed in headless Chromium, one fixed scene and camera per
 * resolution, medians with min and max over the timed frames after a warm-up. Per pass: GPU
 * milliseconds from EXT_disjoint_timer_query_webgl2; per frame: wall milliseconds synced by a
 * readPixels. Beside them, the floor: a bare pass doing the same number of depth fetches.
 *
 *   npm run bench                      the room (and Sibenik when ../shared/models has it),
 *                                      1280x720 and 1920x1080, 20 frames after 3 of warm-up
 *   npm run bench -- --quick           a tiny size and 2 frames: every row, for the test
 *   npm run bench -- --out DIR --frames N --sizes 1280x720,640x360 --no-sibenik --no-peers
 *                    --only TEXT   (only the configurations whose name contains TEXT)
 *                    --peers A,B   (only the peers whose name contains A or B)
 *
 * Writes DIR/bench.json (default bench/out/) and the AO image of every configuration.
 */
import { existsSync, mkdirSync, writeFileSync } from 'node:fs';
import { join, resolve } from 'node:path';
import { FILTERS, type Params } from '../src/params.js';
import { launchBrowser, openPage, startDemoServer } from '../tools/harness.js';
import { repoRoot, sharedModelsDir } from '../tools/paths.js';

interface Stat {
  median: number;
  min: number;
  max: number;
}

interface Row {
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
}

const args = process.argv.slice(2);
const flag = (name: string) => args.includes(`--${name}`);
const option = (name: string) => {
  const i = args.indexOf(`--${name}`);
  return i >= 0 ? args[i + 1] : undefined;
};
const quick = flag('quick');
const outDir = resolve(option('out') ?? join(repoRoot, 'bench/out'));
const frames = Number(option('frames') ?? (quick ? 2 : 20));
const warmup = quick ? 1 : 3;
const sizes = (option('sizes') ?? (quick ? '64x36' : '1280x720,1920x1080')).split(',').map((s) => s.split('x').map(Number) as [number, number]);
const SAMPLES = [8, 16, 32];

function stat(values: number[]): Stat {
  const sorted = [...values].sort((a, b) => a - b);
  const mid = sorted.length >> 1;
  return { median: sorted.length % 2 ? sorted[mid]! : (sorted[mid - 1]! + sorted[mid]!) / 2, min: sorted[0]!, max: sorted[sorted.length - 1]! };
}

function gpuFrames(passes: Record<string, number[]>): number[] {
  const lists = Object.values(passes);
  if (lists.length === 0) return [];
  const n = Math.min(...lists.map((l) => l.length));
  return Array.from({ length: n }, (_, i) => lists.reduce((sum, l) => sum + l[i]!, 0));
}

const shared = sharedModelsDir();
const scenes: { name: string; url?: string }[] = [{ name: 'room' }];
const sibenik = shared ? join(shared, 'sibenik/sibenik.obj') : undefined;
if (!quick && !flag('no-sibenik')) {
  if (sibenik && existsSync(sibenik)) scenes.push({ name: 'sibenik', url: `/@fs${sibenik}` });
  else console.warn('[skip] Sibenik not found in ../shared/models: benchmarking the room only');
}

const only = option('only');
const configs: { config: string; patch: Partial<Params>; samples?: number; filter?: string; floor?: number }[] = [
  ...SAMPLES.map((n) => ({ config: `floor: ${n} depth fetches`, patch: {}, floor: n })),
  ...SAMPLES.flatMap((samples) => FILTERS.map((filter) => ({ config: `alchemy N=${samples} ${filter}`, patch: { samples, filter }, samples, filter }))),
  // The thesis' future-work question: is the kernel faster in a texture than in uniforms?
  ...SAMPLES.map((samples) => ({ config: `alchemy N=${samples} none, kernel in texture`, patch: { samples, filter: 'none' as const, kernelStorage: 'texture' as const }, samples, filter: 'none' })),
].filter((c) => !only || c.config.includes(only));

/** The peers run on the built-in room only: their pages build it themselves, as three meshes. */
const ALL_PEERS = ['plain render', 'three GTAOPass', 'three SAOPass', 'three SSAOPass', 'N8AO default', 'N8AO 8 samples'];
const peerFilter = option('peers');
const PEERS = peerFilter ? ALL_PEERS.filter((p) => peerFilter.split(',').some((name) => p.includes(name))) : ALL_PEERS;
const withPeers = !flag('no-peers');

const total = scenes.length * sizes.length * configs.length + (withPeers ? sizes.length * PEERS.length : 0);
let done = 0;
const started = Date.now();
const progress = (label: string) => {
  done++;
  const elapsed = (Date.now() - started) / 1000;
  const eta = (elapsed / done) * (total - done);
  const bar = '#'.repeat(Math.round((done / total) * 30)).padEnd(30, '.');
  process.stderr.write(`\r[${bar}] ${done}/${total} ${label.padEnd(44)} ${elapsed.toFixed(0)} s, ETA ${eta.toFixed(0)} s `);
};

mkdirSync(outDir, { recursive: true });
const server = await startDemoServer(shared ? [shared] : []);
const browser = await launchBrowser();
const rows: Row[] = [];
let info: Record<string, unknown> = {};
try {
  for (const scene of scenes) {
    for (const [width, height] of sizes) {
      const { page, problems } = await openPage(browser.browser, `${server.url}/bench/index.html`, { width, height });
      await page.waitForFunction(() => 'alchemyBenchReady' in window, { timeout: 120_000 });
      const call = <T>(method: string, ...callArgs: unknown[]) =>
        page.evaluate((m, a) => (window as unknown as { alchemyBench: Record<string, (...x: unknown[]) => unknown> }).alchemyBench[m]!(...a), method, callArgs) as Promise<T>;
      info = await call('info');
      const { triangles } = await call<{ triangles: number }>('setup', width, height, scene.url);
      info = { ...info, [`${scene.name}Triangles`]: triangles };
      for (const c of configs) {
        const result = c.floor
          ? await call<{ passes: Record<string, number[]>; wall: number[] }>('floor', c.floor, frames, warmup)
          : await call<{ passes: Record<string, number[]>; wall: number[] }>('run', c.patch, frames, warmup);
        const passes = Object.fromEntries(Object.entries(result.passes).map(([k, v]) => [k, stat(v)]));
        const gpu = gpuFrames(result.passes);
        const row: Row = { scene: scene.name, size: `${width}x${height}`, config: c.config, ...(c.samples ? { samples: c.samples } : {}), ...(c.filter ? { filter: c.filter } : {}), passes, ...(gpu.length ? { gpuFrame: stat(gpu) } : {}), wallFrame: stat(result.wall) };
        if (!c.floor) {
          const file = `${scene.name}-${width}x${height}-N${c.samples}-${c.filter}.png`;
          writeFileSync(join(outDir, file), Buffer.from(await call<string>('aoImage', c.patch), 'base64'));
          row.image = file;
        }
        rows.push(row);
        progress(`${scene.name} ${width}x${height} ${c.config}`);
      }
      if (problems.errors.length) throw new Error(`bench page errors:\n${problems.errors.join('\n')}`);
      await page.close();
    }
  }
  if (withPeers) {
    for (const [width, height] of sizes) {
      for (const peer of PEERS) {
        // A fresh page per peer: each brings its own renderer and GL state.
        const { page, problems } = await openPage(browser.browser, `${server.url}/bench/peers.html`, { width, height });
        await page.waitForFunction(() => 'alchemyPeersReady' in window, { timeout: 120_000 });
        const call = <T>(method: string, ...callArgs: unknown[]) =>
          page.evaluate((m, a) => (window as unknown as { alchemyPeers: Record<string, (...x: unknown[]) => unknown> }).alchemyPeers[m]!(...a), method, callArgs) as Promise<T>;
        await call('setup', width, height, peer);
        const result = await call<{ passes: Record<string, number[]>; wall: number[] }>('run', frames, warmup);
        const file = `room-${width}x${height}-${peer.replace(/\W+/g, '-')}.png`;
        writeFileSync(join(outDir, file), Buffer.from(await call<string>('aoImage'), 'base64'));
        const passes = Object.fromEntries(Object.entries(result.passes).map(([k, v]) => [k, stat(v)]));
        rows.push({ scene: 'room', size: `${width}x${height}`, config: peer, passes, ...(result.passes.frame ? { gpuFrame: stat(result.passes.frame) } : {}), wallFrame: stat(result.wall), image: file });
        // three and n8ao warn on the console about their own settings; only page errors count.
        if (problems.errors.some((e) => e.startsWith('pageerror'))) throw new Error(`${peer}: ${problems.errors.join('\n')}`);
        await page.close();
        progress(`room ${width}x${height} ${peer}`);
      }
    }
  }
} finally {
  process.stderr.write('\n');
  await browser.close();
  await server.close();
}

const report = { date: new Date().toISOString(), quick, frames, warmup, machine: { node: process.version, platform: process.platform, arch: process.arch }, ...info, rows };
writeFileSync(join(outDir, 'bench.json'), `${JSON.stringify(report, null, 2)}\n`);

// The terminal table: per-pass GPU medians (min-max), and the synced wall time.
const ms = (s?: Stat) => (s ? `${s.median.toFixed(1)} (${s.min.toFixed(1)}-${s.max.toFixed(1)})` : 'n/a');
console.log(`\n${String(info.renderer)}\n`);
console.log('| scene | size | configuration | G-buffer | AO | filter | shading | GPU frame | wall frame |');
console.log('|---|---|---|---|---|---|---|---|---|');
for (const r of rows) {
  const floorPass = Object.entries(r.passes).find(([k]) => k.startsWith('floor'))?.[1];
  const ao = r.passes.alchemy ?? floorPass;
  console.log(`| ${r.scene} | ${r.size} | ${r.config} | ${ms(r.passes.gbuffer)} | ${ms(ao)} | ${r.filter && r.filter !== 'none' ? ms(r.passes[r.filter]) : '-'} | ${ms(r.passes.shading)} | ${ms(r.gpuFrame)} | ${ms(r.wallFrame)} |`);
}
console.log(`\nwrote ${join(outDir, 'bench.json')} (${rows.length} rows)`);
