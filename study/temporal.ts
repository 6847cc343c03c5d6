/**
 * npm run study:temporal: how still alchemy-ao's obscurance holds under motion, and what temporal
 * accumulation buys and costs, on the study's scenes.
 *
 * - Flicker: along each camera path (src/scene/camera.ts: a slow orbit, a dolly and a strafe,
 *   CAMERA_PATH_FRAMES frames each) from each scene's first camera, the RMS change of obscurance
 *   between consecutive frames at the surface points both see (harness/flicker.ts). The scenes
 *   are static, so the truth does not change there: every change is error.
 * - Convergence: on the same view with the camera still, the error against the thesis' reference
 *   (the same settings at 576 samples, 256 for GTAO, unfiltered: sampling error only) and against
 *   the ray-traced truth, after one frame and after 8 and 32 frames of accumulation.
 * - A moving object: the room's mover slides along the back wall in front of a still camera; each
 *   frame (at half the study's size) is scored against a ray-traced truth of that frame, over the whole image and over its
 *   trail (where it was in the last frames and is no longer), where a history that outlived its
 *   surface shows.
 * - Cost: GPU ms of the frame's passes with and without accumulation.
 *
 *   npm run study:temporal -- --out DIR     writes DIR/temporal.json
 *   npm run study:temporal -- --quick       the room only, small, short paths
 */
import { mkdirSync, writeFileSync } from 'node:fs';
import { join, resolve } from 'node:path';
import { buildMover, buildRoom, moverModel } from '../src/scene/builtin.js';
import { CAMERA_PATH_FRAMES, CAMERA_PATHS } from '../src/scene/camera.js';
import { boundingSphere, mergeMeshes } from '../src/scene/mesh.js';
import type { Params } from '../src/params.js';
import { parseArgs } from '../harness/args.js';
import type { DemoPage, FloatImage } from '../harness/demo-page.js';
import { machineInfo } from '../harness/machine.js';
import { moverMask } from '../harness/mover.js';
import { rmse } from '../harness/metrics.js';
import { repoRoot } from '../harness/paths.js';
import { groundTruth } from '../harness/truth/reference.js';
import { studyScenes } from '../harness/scenes.js';
import { openStudyBrowser, openView, type ViewOptions } from './view.js';

/** The configurations compared: today's defaults and the same with accumulation, at both resolutions, and Alchemy. */
export const TEMPORAL_CONFIGS: readonly { label: string; patch: Partial<Params> }[] = [
  { label: 'defaults', patch: {} },
  { label: 'temporal', patch: { temporal: true } },
  { label: 'half resolution', patch: { resolution: 'half' } },
  { label: 'half resolution, temporal', patch: { resolution: 'half', temporal: true } },
  { label: 'Alchemy', patch: { technique: 'alchemy' } },
  { label: 'Alchemy, temporal', patch: { technique: 'alchemy', temporal: true } },
  { label: 'bitmask', patch: { technique: 'bitmask' } },
  { label: 'bitmask, temporal', patch: { technique: 'bitmask', temporal: true } },
  { label: 'ray-traced, 4 rays', patch: { technique: 'raytraced', rays: 4 } },
  { label: 'ray-traced, 4 rays, temporal', patch: { technique: 'raytraced', rays: 4, temporal: true } },
];

/**
 * The thesis' reference per technique: many samples, no filter (GTAO's march caps at 16 steps a
 * side: src/techniques/slice/layout.ts). The ray tracer's is its own 64 rays a pixel, unfiltered:
 * its sampling error alone, as for the others.
 */
const REFERENCE: Record<'gtao' | 'bitmask' | 'alchemy' | 'raytraced', Partial<Params>> = { gtao: { samples: 256, slices: 8, filter: 'none' }, bitmask: { samples: 256, slices: 8, filter: 'none' }, alchemy: { samples: 576, filter: 'none' }, raytraced: { rays: 64, filter: 'none' } };

/** The ray tracer's still camera: one frame at 1 and 4 rays, and 4 rays accumulated over 8, 32 and 128 frames (a still view averages them without limit). */
const RAYTRACED_STILL: readonly { label: string; patch: Partial<Params>; frames: number }[] = [
  { label: '1 ray, one frame', patch: { rays: 1 }, frames: 1 },
  { label: '4 rays, one frame', patch: { rays: 4 }, frames: 1 },
  { label: '4 rays, temporal, 8 frames', patch: { rays: 4, temporal: true }, frames: 8 },
  { label: '4 rays, temporal, 32 frames', patch: { rays: 4, temporal: true }, frames: 32 },
  { label: '4 rays, temporal, 128 frames', patch: { rays: 4, temporal: true }, frames: 128 },
];

/** What a still camera is scored with: one frame at N = 16 and N = 64, and N = 16 accumulated over 8 and 32 frames. */
const STILL: readonly { label: string; patch: Partial<Params>; frames: number }[] = [
  { label: 'N = 16, one frame', patch: { samples: 16 }, frames: 1 },
  { label: 'N = 64, one frame', patch: { samples: 64 }, frames: 1 },
  { label: 'N = 16, temporal, 8 frames', patch: { samples: 16, temporal: true }, frames: 8 },
  { label: 'N = 16, temporal, 32 frames', patch: { samples: 16, temporal: true }, frames: 32 },
];

const MOVER_VIEW = { target: [0, 1, -5] as [number, number, number], distance: 7, azimuth: 10, elevation: 20, fovY: 50 };

type Answer = { width: number; height: number; data: string };
const decode = ({ width, height, data }: Answer): FloatImage => {
  const bytes = Buffer.from(data, 'base64');
  return { width, height, data: new Float32Array(bytes.buffer, bytes.byteOffset, bytes.byteLength / 4) };
};
const channel0 = (image: FloatImage) => Float32Array.from({ length: image.width * image.height }, (_, i) => Math.min(1, image.data[4 * i]!));
const mean = (values: readonly number[]) => values.reduce((a, b) => a + b, 0) / Math.max(1, values.length);

/**
 * One configuration's flicker along one path: with creases dropped by the normal test (rms), kept
 * with the taps matched by depth alone (rmsCreases), and kept but read from each point's own face
 * (rmsFaces): harness/flicker.ts. The last two are absent in runs from before they were measured.
 */
export interface FlickerRow { scene: string; path: string; label: string; rms: number; coverage: number; rmsCreases?: number; rmsFaces?: number }
export interface StillRow { scene: string; technique: string; label: string; rmseReference: number; rmseTruth: number }
export interface MovingRow { label: string; rmse: number; trailRmse: number; trailPixels: number; frames: number }
export interface CostRow { scene: string; label: string; ms: number; passes: Record<string, number> }

/** The GPU ms of each pass of the frame with `patch`, and their sum. */
async function cost(demo: DemoPage, patch: Partial<Params>, quick: boolean): Promise<{ ms: number; passes: Record<string, number> }> {
  await demo.call('setParams', patch);
  const passes = await demo.call<Record<string, number>>('timePasses', quick ? 1 : 4, quick ? 2 : 8);
  return { ms: Object.values(passes).reduce((a, b) => a + b, 0), passes };
}

/** Still-camera convergence on an open view: each technique's entries against its reference and the truth. */
async function still(demo: DemoPage, truth: Float32Array, radius: number, scene: string): Promise<StillRow[]> {
  const rows: StillRow[] = [];
  for (const technique of ['gtao', 'bitmask', 'alchemy', 'raytraced'] as const) {
    await demo.call('setParams', { technique, radius, temporal: false, ...REFERENCE[technique] });
    const reference = channel0(decode(await demo.call<Answer>('renderAndReadPipelineObscurance', 1))).map((v, i) => (Number.isNaN(truth[i]!) ? NaN : v));
    for (const entry of technique === 'raytraced' ? RAYTRACED_STILL : STILL) {
      await demo.call('setParams', { technique, radius, samples: 16, slices: 2, filter: 'bilateral', temporal: false, ...entry.patch });
      await demo.call('resetHistory');
      const ao = channel0(decode(await demo.call<Answer>('renderAndReadPipelineObscurance', entry.frames)));
      rows.push({ scene, technique, label: entry.label, rmseReference: rmse(reference, ao), rmseTruth: rmse(truth, ao) });
    }
  }
  await demo.call('setParams', { technique: 'gtao', samples: 16, slices: 2, filter: 'bilateral', temporal: false });
  return rows;
}

/** The moving-object scene: the room's mover in front of a still camera, each frame against its own ray-traced truth. */
async function moving(demo: DemoPage, options: ViewOptions, frames: number, step: (label: string) => void): Promise<MovingRow[]> {
  const dt = 1 / 15;
  const trailFrames = 6;
  await demo.call('setOrbit', MOVER_VIEW);
  await demo.call('setParams', { temporal: false });
  const room = buildRoom();
  const mover = buildMover();
  const truths: Float32Array[] = [];
  const masks: Uint8Array[] = [];
  const camera = await demo.call<{ view: number[]; projection: number[] }>('camera');
  // The mover's own frames start before the scored ones, so the trail has a past from frame 0.
  const times = Array.from({ length: frames + trailFrames }, (_, k) => (k - trailFrames) * dt);
  for (const [k, seconds] of times.entries()) {
    await demo.call('setMover', true, seconds);
    const depth = await demo.target('depth');
    masks.push(moverMask(depth, camera, seconds));
    if (k < trailFrames) continue;
    const normal = await demo.target('normal');
    const mesh = mergeMeshes('room with mover', [{ mesh: room }, { mesh: mover, model: moverModel(seconds, new Float32Array(16)) }]);
    truths.push((await groundTruth({ depth, normal, view: camera.view, projection: camera.projection }, mesh, { radius: 1, rays: options.rays, seed: 1 }, `mover/${k}`)).ao);
    step(`mover truth ${k - trailFrames + 1}/${frames}`);
  }
  const rows: MovingRow[] = [];
  for (const config of TEMPORAL_CONFIGS.filter((c) => c.patch.technique === undefined || c.patch.technique === 'bitmask')) {
    await demo.call('setParams', { temporal: false, resolution: 'full', ...config.patch });
    await demo.call('resetHistory');
    // A settled history first: 2 / alpha frames of the mover moving towards frame 0.
    for (let w = 30; w > trailFrames; w--) {
      await demo.call('setMover', true, -w * dt);
      await demo.call('render', 1);
    }
    const errors: number[] = [];
    let trailSum = 0;
    let trailPixels = 0;
    for (const [k, seconds] of times.entries()) {
      await demo.call('setMover', true, seconds);
      const ao = channel0(decode(await demo.call<Answer>('renderAndReadPipelineObscurance', 1)));
      if (k < trailFrames) continue;
      const truth = truths[k - trailFrames]!;
      errors.push(rmse(truth, ao));
      for (let i = 0; i < ao.length; i++) {
        if (masks[k]![i] || Number.isNaN(truth[i]!)) continue;
        let trail = false;
        for (let j = k - trailFrames; j < k && !trail; j++) trail = masks[j]![i] === 1;
        if (!trail) continue;
        trailSum += (ao[i]! - truth[i]!) ** 2;
        trailPixels++;
      }
    }
    rows.push({ label: config.label, rmse: mean(errors), trailRmse: Math.sqrt(trailSum / Math.max(1, trailPixels)), trailPixels, frames });
    step(`mover ${config.label}`);
  }
  await demo.call('setMover', false);
  await demo.call('setParams', { temporal: false, resolution: 'full' });
  return rows;
}

async function main() {
  const { flag, option } = parseArgs();
  const quick = flag('quick');
  const outDir = resolve(option('out') ?? join(repoRoot, 'study/out'));
  const options: ViewOptions = { outDir, size: quick ? { width: 64, height: 48 } : { width: 320, height: 240 }, rays: quick ? 32 : 256, quick };
  const pathFrames = quick ? 6 : CAMERA_PATH_FRAMES;
  const only = option('scene');
  const scenes = studyScenes(quick).filter((s) => !only || s.name === only);
  if (scenes.length === 0) throw new Error(`--scene ${only}: no such scene`);
  mkdirSync(join(outDir, 'images'), { recursive: true });
  const started = Date.now();
  const flicker: FlickerRow[] = [];
  const stillRows: StillRow[] = [];
  const costs: CostRow[] = [];
  let movingRows: MovingRow[] = [];
  let renderer = '';
  let browserVersion = '';
  const session = await openStudyBrowser(options.size);
  const open = (query: Record<string, string | number>) => session.open(query);
  const checkedClose = (demo: DemoPage) => session.closeChecked(demo);
  const step = (label: string) => process.stderr.write(`\r${((Date.now() - started) / 1000).toFixed(0).padStart(5)} s  ${label.padEnd(60).slice(0, 60)}`);
  try {
    for (const scene of scenes) {
      const mesh = scene.mesh();
      const radius = scene.radius ?? Number((0.1 * boundingSphere(mesh.bounds).radius).toPrecision(2));
      const view = await openView(open, scene, mesh, 0, radius, options);
      renderer ||= await view.demo.call<string>('renderer');
      browserVersion ||= await view.demo.page.browser().version();
      stillRows.push(...(await still(view.demo, view.truth, radius, scene.name)));
      step(`${scene.name} still camera`);
      for (const path of CAMERA_PATHS) {
        const results = await view.demo.call<{ rms: number; coverage: number; rmsCreases: number; rmsFaces: number }[]>('flicker', path, pathFrames, TEMPORAL_CONFIGS.map((c) => ({ radius, temporal: false, resolution: 'full', technique: 'gtao', ...c.patch })), quick ? 4 : 16);
        for (const [i, r] of results.entries()) flicker.push({ scene: scene.name, path, label: TEMPORAL_CONFIGS[i]!.label, rms: r.rms, coverage: r.coverage, rmsCreases: r.rmsCreases, rmsFaces: r.rmsFaces });
        step(`${scene.name} ${path}`);
      }
      for (const config of TEMPORAL_CONFIGS) costs.push({ scene: scene.name, label: config.label, ...(await cost(view.demo, { radius, temporal: false, resolution: 'full', technique: 'gtao', ...config.patch }, quick)) });
      step(`${scene.name} cost`);
      await checkedClose(view.demo);
      if (scene.name === 'room') {
        // Its own page at half the size: a truth per frame is the run's most expensive part.
        const small = { ...options, size: { width: options.size.width / 2, height: options.size.height / 2 } };
        const demo = await session.open({}, small.size);
        movingRows = await moving(demo, small, quick ? 4 : 16, step);
        await checkedClose(demo);
      }
    }
  } finally {
    process.stderr.write('\n');
    await session.close();
  }
  const meta = { date: new Date().toISOString(), quick, size: options.size, rays: options.rays, pathFrames, renderer, browser: browserVersion, machine: machineInfo(), seconds: Math.round((Date.now() - started) / 1000) };
  writeFileSync(join(outDir, 'temporal.json'), `${JSON.stringify({ ...meta, configs: TEMPORAL_CONFIGS, flicker, still: stillRows, moving: movingRows, cost: costs }, null, 2)}\n`);
  for (const label of TEMPORAL_CONFIGS.map((c) => c.label)) console.log(`flicker ${label.padEnd(28)} ${mean(flicker.filter((f) => f.label === label).map((f) => f.rms)).toFixed(4)}, creases kept ${mean(flicker.filter((f) => f.label === label).map((f) => f.rmsCreases ?? NaN)).toFixed(4)}, per face ${mean(flicker.filter((f) => f.label === label).map((f) => f.rmsFaces ?? NaN)).toFixed(4)}`);
  for (const r of movingRows) console.log(`mover ${r.label.padEnd(28)} rmse ${r.rmse.toFixed(4)} trail ${r.trailRmse.toFixed(4)} (${r.trailPixels} px)`);
  console.log(`wrote ${join(outDir, 'temporal.json')}`);
}

await main();
