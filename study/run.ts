/**
 * npm run study: the thesis' comparative study (SPEC section 6) as one command. For each scene
 * and camera it renders the G-buffer headless, ray-traces the ground truth once (cached), renders
 * each configuration, and scores its obscurance against two references: the ray-traced ground
 * truth (the error of the screen-space approximation itself) and the same technique at 576
 * samples without a filter (the thesis' reference: sampling error only). Metrics: RMSE and SSIM
 * over the foreground, the difference image, and GPU milliseconds of the AO and filter passes.
 *
 *   npm run study                 every scene found, studies A (samplers), B (N), filters, techniques
 *   npm run study -- --quick      the room only, 64 x 64, few rays: the subset npm test runs
 *   npm run study -- --scene room --out DIR
 *
 * Writes DIR/study.json, DIR/study.csv, PNGs of every AO and difference image, and
 * DIR/report.html (default study/out/).
 */
import { existsSync, mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { join, resolve } from 'node:path';
import { PNG } from 'pngjs';
import { FILTERS, SAMPLERS, type Params } from '../src/params.js';
import { buildRoom } from '../src/scene/builtin.js';
import type { MeshData } from '../src/scene/mesh.js';
import { parseObj } from '../src/scene/obj.js';
import { openDemo } from '../tools/demo-page.js';
import { launchBrowser, startDemoServer } from '../tools/harness.js';
import { repoRoot, sharedModelsDir } from '../tools/paths.js';
import { differenceImage, rmse, structuralSimilarity } from './metrics.js';
import { groundTruth } from './reference.js';
import { writeReport, type StudyCell } from './report.js';

const args = process.argv.slice(2);
const option = (name: string) => {
  const i = args.indexOf(`--${name}`);
  return i >= 0 ? args[i + 1] : undefined;
};
const quick = args.includes('--quick');
const outDir = resolve(option('out') ?? join(repoRoot, 'study/out'));
const size = quick ? { width: 64, height: 64 } : { width: 320, height: 240 };
const rays = quick ? 64 : 256;

interface SceneSpec {
  name: string;
  /** Demo query that shows it. */
  query: Record<string, string>;
  mesh: () => MeshData;
  /** Sampling radius in scene units, and the orbits the study views it from. */
  radius: number;
  cameras: { azimuth: number; elevation: number }[];
}

const shared = sharedModelsDir();
const sharedObj = (folder: string, file: string) => (shared && existsSync(join(shared, folder, file)) ? join(shared, folder, file) : undefined);
const scenes: SceneSpec[] = [{ name: 'room', query: {}, mesh: buildRoom, radius: 1, cameras: [{ azimuth: 28, elevation: 30 }, { azimuth: -35, elevation: 22 }] }];
if (!quick) {
  const cornell = sharedObj('cornell_box', 'CornellBox-Original.obj');
  if (cornell) {
    const dir = join(shared!, 'cornell_box');
    scenes.push({
      name: 'cornell_box',
      query: { obj: `/@fs${cornell}` },
      mesh: () => parseObj({ obj: readFileSync(cornell, 'utf8'), objFile: 'CornellBox-Original.obj', mtl: [{ text: readFileSync(join(dir, 'CornellBox-Original.mtl'), 'utf8'), file: 'CornellBox-Original.mtl' }] }),
      radius: 0.25,
      cameras: [{ azimuth: 0, elevation: 10 }, { azimuth: 25, elevation: 25 }],
    });
  } else console.warn('[skip] cornell_box not found in ../shared/models');
}
const only = option('scene');
const chosen = only ? scenes.filter((s) => s.name === only) : scenes;

/** The configurations of each study; every one is scored against both references. */
function configurations(): { study: string; label: string; patch: Partial<Params> }[] {
  const out: { study: string; label: string; patch: Partial<Params> }[] = [];
  for (const sampler of SAMPLERS) out.push({ study: 'A: samplers', label: sampler, patch: { sampler, samples: 16 } });
  for (const sampler of quick ? ['random', 'hammersley'] as const : SAMPLERS) for (const samples of [8, 16, 32, 64]) out.push({ study: 'B: kernel size', label: `${sampler} N=${samples}`, patch: { sampler, samples } });
  for (const filter of FILTERS) out.push({ study: 'filters', label: filter, patch: { filter, samples: 16 } });
  out.push({ study: 'techniques', label: 'alchemy', patch: { technique: 'alchemy', samples: 16 } });
  out.push({ study: 'techniques', label: 'crytek', patch: { technique: 'crytek', samples: 16 } });
  return out;
}

function writeGrey(file: string, values: ArrayLike<number>, width: number, height: number, scale = 1) {
  const png = new PNG({ width, height });
  for (let y = 0; y < height; y++) {
    for (let x = 0; x < width; x++) {
      const v = values[(height - 1 - y) * width + x]!; // GL rows are bottom-up
      const g = Number.isNaN(v) ? 0 : Math.round(Math.min(1, Math.max(0, v * scale)) * 255);
      png.data.set([g, g, g, 255], (y * width + x) * 4);
    }
  }
  writeFileSync(file, PNG.sync.write(png));
}

const channel0 = (data: Float32Array) => Float32Array.from({ length: data.length / 4 }, (_, i) => data[i * 4]!);

mkdirSync(join(outDir, 'images'), { recursive: true });
const configs = configurations();
const total = chosen.reduce((n, s) => n + s.cameras.length, 0) * configs.length;
let done = 0;
const started = Date.now();
const cells: StudyCell[] = [];
const server = await startDemoServer(shared ? [shared] : []);
const browser = await launchBrowser();
let renderer = '';
try {
  for (const scene of chosen) {
    const mesh = scene.mesh();
    for (const [c, camera] of scene.cameras.entries()) {
      const demo = await openDemo(browser.browser, server.url, { ...scene.query, radius: scene.radius }, size);
      await demo.call('setOrbit', camera);
      const view = await demo.call<{ view: number[]; projection: number[] }>('camera');
      const buffers = { depth: await demo.target('depth'), normal: await demo.target('normal'), view: view.view, projection: view.projection };
      const truth = await groundTruth(buffers, mesh, { radius: scene.radius, rays, seed: 1 }, `${scene.name}/${c}`);
      const prefix = `${scene.name}-cam${c}`;
      writeGrey(join(outDir, 'images', `${prefix}-truth.png`), truth.ao, size.width, size.height);
      renderer ||= (await demo.page.evaluate(() => {
        const gl = (document.getElementById('canvas') as HTMLCanvasElement).getContext('webgl2')!;
        const info = gl.getExtension('WEBGL_debug_renderer_info');
        return String(gl.getParameter(info ? info.UNMASKED_RENDERER_WEBGL : gl.RENDERER));
      })) as string;
      const depth = buffers.depth.data;
      const mask = (values: Float32Array) => values.map((v, i) => (depth[i * 4]! < 0 ? v : NaN));
      for (const config of configs) {
        const patch = { radius: scene.radius, ...config.patch };
        // The thesis' reference: the same technique and sampler at 576 samples, unfiltered.
        await demo.call('setParams', { ...patch, samples: 576, filter: 'none' });
        const sampled = mask(channel0((await demo.target('aoRaw')).data));
        await demo.call('setParams', { ...defaultsFor(patch) });
        const result = channel0((await demo.target(patch.filter === 'none' ? 'aoRaw' : 'ao')).data);
        // Medians after a warm-up: the first frame of a new N also pays for its shader's JIT.
        const passes = await demo.call<Record<string, number>>('timePasses', 2, quick ? 3 : 7);
        const ms = Object.entries(passes).filter(([k]) => k !== 'gbuffer' && k !== 'shading').reduce((s, [, v]) => s + v, 0);
        const id = `${prefix}-${config.study.replace(/\W+/g, '')}-${config.label.replace(/\W+/g, '_')}`;
        writeGrey(join(outDir, 'images', `${id}.png`), mask(result), size.width, size.height);
        writeGrey(join(outDir, 'images', `${id}-diff.png`), differenceImage(truth.ao, result), size.width, size.height, 4);
        cells.push({
          scene: scene.name,
          camera: c,
          study: config.study,
          label: config.label,
          params: patch,
          rmseTruth: rmse(truth.ao, result),
          rmseSampled: rmse(sampled, result),
          ssimTruth: structuralSimilarity(truth.ao, result, size.width, size.height),
          ms,
          image: `images/${id}.png`,
          diff: `images/${id}-diff.png`,
          truth: `images/${prefix}-truth.png`,
          truthError: truth.standardError,
        });
        done++;
        const elapsed = (Date.now() - started) / 1000;
        process.stderr.write(`\r[${'#'.repeat(Math.round((done / total) * 30)).padEnd(30, '.')}] ${done}/${total} ${`${scene.name} cam${c} ${config.label}`.padEnd(36)} ETA ${((elapsed / done) * (total - done)).toFixed(0)} s `);
      }
      if (demo.problems.errors.length) throw new Error(demo.problems.errors.join('\n'));
      await demo.close();
    }
  }
} finally {
  process.stderr.write('\n');
  await browser.close();
  await server.close();
}

/** A configuration's full settings: its patch over the defaults (the page applies it whole). */
function defaultsFor(patch: Partial<Params>): Partial<Params> {
  return { technique: 'alchemy', sampler: 'random', filter: 'bilateral', ...patch };
}

const meta = { date: new Date().toISOString(), quick, size, rays, renderer, node: process.version };
writeFileSync(join(outDir, 'study.json'), `${JSON.stringify({ ...meta, cells }, null, 2)}\n`);
const columns = ['scene', 'camera', 'study', 'label', 'rmseTruth', 'rmseSampled', 'ssimTruth', 'ms'] as const;
writeFileSync(join(outDir, 'study.csv'), `${columns.join(',')}\n${cells.map((c) => columns.map((k) => JSON.stringify(c[k])).join(',')).join('\n')}\n`);
writeReport(join(outDir, 'report.html'), meta, cells);
console.log(`wrote ${outDir}: ${cells.length} cells, report.html`);
