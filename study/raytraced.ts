/**
 * npm run study:raytraced: the ray tracer on the study's held-out views (each scene's last
 * camera, at its own radius), against GTAO at its defaults on the same views: one filtered frame
 * at 1 and 4 rays, and a still view accumulating 4 rays over 8, 32 and 128 frames. The truths are
 * the study's own (cached), traced with the same rays at the same pixels.
 *
 *   npm run study:raytraced -- --out DIR     writes DIR/raytraced.json
 *   npm run study:raytraced -- --quick       the room only, small
 */
import { mkdirSync, writeFileSync } from 'node:fs';
import { join, resolve } from 'node:path';
import type { Params } from '../src/params.js';
import { boundingSphere } from '../src/scene/mesh.js';
import { parseArgs } from '../harness/args.js';
import { machineInfo } from '../harness/machine.js';
import { rmse } from '../harness/metrics.js';
import { repoRoot } from '../harness/paths.js';
import { studyScenes } from '../harness/scenes.js';
import { classOf } from '../harness/tuning.js';
import { openStudyBrowser, openView, type ViewOptions } from './view.js';

/** What is scored on each view: a label, the settings over the defaults, and the frames rendered (the last one read). */
export const RAYTRACED_ENTRIES: readonly { label: string; patch: Partial<Params>; frames: number }[] = [
  { label: 'gtao (the defaults), one frame', patch: {}, frames: 1 },
  { label: 'raytraced, 1 ray, one frame', patch: { technique: 'raytraced', rays: 1 }, frames: 1 },
  { label: 'raytraced, 4 rays, one frame', patch: { technique: 'raytraced', rays: 4 }, frames: 1 },
  { label: 'raytraced, 4 rays, 8 still frames', patch: { technique: 'raytraced', rays: 4, temporal: true }, frames: 8 },
  { label: 'raytraced, 4 rays, 32 still frames', patch: { technique: 'raytraced', rays: 4, temporal: true }, frames: 32 },
  { label: 'raytraced, 4 rays, 128 still frames', patch: { technique: 'raytraced', rays: 4, temporal: true }, frames: 128 },
];

export interface RaytracedRow { scene: string; sceneClass: string; camera: number; label: string; rmseTruth: number; truthError: number }

type Answer = { width: number; height: number; data: string };
const channel0 = ({ data }: Answer) => {
  const bytes = Buffer.from(data, 'base64');
  const floats = new Float32Array(bytes.buffer, bytes.byteOffset, bytes.byteLength / 4);
  return Float32Array.from({ length: floats.length / 4 }, (_, i) => Math.min(1, floats[4 * i]!));
};

async function main() {
  const { flag, option } = parseArgs();
  const quick = flag('quick');
  const outDir = resolve(option('out') ?? join(repoRoot, 'study/out'));
  const options: ViewOptions = { outDir, size: quick ? { width: 64, height: 64 } : { width: 320, height: 240 }, rays: quick ? 64 : 256, quick };
  mkdirSync(join(outDir, 'images'), { recursive: true });
  const started = Date.now();
  const rows: RaytracedRow[] = [];
  const session = await openStudyBrowser(options.size);
  let renderer = '';
  let browser = '';
  try {
    for (const scene of studyScenes(quick)) {
      const mesh = scene.mesh();
      const radius = scene.radius ?? Number((0.1 * boundingSphere(mesh.bounds).radius).toPrecision(2));
      const camera = scene.cameras.length - 1;
      const view = await openView((query) => session.open(query), scene, mesh, camera, radius, options);
      renderer ||= await view.demo.call<string>('renderer');
      browser ||= await view.demo.page.browser().version();
      for (const entry of RAYTRACED_ENTRIES) {
        await view.demo.call('setParams', { radius, temporal: false, technique: 'gtao', ...entry.patch });
        await view.demo.call('resetHistory');
        const ao = channel0(await view.demo.call<Answer>('renderAndReadPipelineObscurance', entry.frames));
        rows.push({ scene: scene.name, sceneClass: classOf(scene.name) ?? 'other', camera, label: entry.label, rmseTruth: rmse(view.truth, ao), truthError: view.truthError });
        process.stderr.write(`\r${((Date.now() - started) / 1000).toFixed(0).padStart(5)} s  ${scene.name} ${entry.label}`.padEnd(80));
      }
      await session.closeChecked(view.demo);
    }
  } finally {
    process.stderr.write('\n');
    await session.close();
  }
  const meta = { date: new Date().toISOString(), quick, size: options.size, rays: options.rays, renderer, browser, machine: machineInfo(), seconds: Math.round((Date.now() - started) / 1000) };
  writeFileSync(join(outDir, 'raytraced.json'), `${JSON.stringify({ ...meta, entries: RAYTRACED_ENTRIES, rows }, null, 2)}\n`);
  console.log(`wrote ${join(outDir, 'raytraced.json')}`);
}

await main();
