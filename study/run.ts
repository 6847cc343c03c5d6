/**
 * npm run study: the thesis' comparative study (Rouabeh 2018, §4.5) as one command. For each scene
 * and camera it renders the G-buffer headless, ray-traces the ground truth once (cached), renders
 * each configuration, and scores its obscurance against two references: the ray-traced ground
 * truth (the error of the screen-space approximation itself) and the same settings at 576
 * samples without a filter (the thesis' reference: sampling error only). Metrics: RMSE and SSIM
 * over the foreground, the difference image, and GPU milliseconds of the AO and filter passes.
 * An auto-tune then picks, per technique and sampler, the settings whose worst scene class
 * (interiors, rooms, objects) is closest to the truth on the training views at several radii
 * per scene, and scores them on the held-out views at the same radii.
 *
 *   npm run study                 every scene found, studies A (samplers), B (N), filters, techniques
 *   npm run study -- --quick      the room only, 64 x 64, few rays: the subset npm test runs
 *   npm run study -- --scene room --study filters --out DIR
 *   npm run study -- --study quality --merge study/out/study.json --out DIR   (one study, into an earlier run's)
 *
 * Writes DIR/study.json, DIR/study.csv, DIR/tuned.json, PNGs of every AO and difference image,
 * and DIR/report.html (default study/out/). scripts/docs.ts turns study.json into docs/study.md.
 */
import { mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { join, resolve } from 'node:path';
import type { Params } from '../src/params.js';
import { aoRadiusFor } from '../src/scene/mesh.js';
import { parseArgs } from '../harness/args.js';
import { machineInfo } from '../harness/machine.js';
import { repoRoot } from '../harness/paths.js';
import { candidates, classOf, configurations, onGridEdge, radiusScales, TUNE_VARIANTS, tuneGrid, type Candidate, type SceneClass, type TuneGrid } from './configurations.js';
import { writeReport, type StudyCell, type SummaryRow, type TuneResult } from './report.js';
import { isTraining, studyScenes } from '../harness/scenes.js';
import { openStudyBrowser, openView, scoreConfigurations, scoreInPage, writeObscurance, type View, type ViewOptions } from './view.js';

/** Two significant digits: a radius a person can read and type. */
const roundRadius = (r: number) => Number(r.toPrecision(2));
const mean = (values: readonly number[]) => values.reduce((a, b) => a + b, 0) / Math.max(1, values.length);

/** A progress bar on stderr with an ETA. */
function progress(total: number) {
  let done = 0;
  const started = Date.now();
  return (label: string) => {
    done++;
    const elapsed = (Date.now() - started) / 1000;
    process.stderr.write(`\r[${'#'.repeat(Math.round((done / total) * 30)).padEnd(30, '.')}] ${done}/${total} ${label.padEnd(40).slice(0, 40)} ETA ${((elapsed / done) * (total - done)).toFixed(0)} s `);
  };
}

/** Where one training score came from: the scene (for its class) and the radius scale. */
interface TrainingSlot {
  scene: string;
  scale: number;
}

/** Mean RMSE per scene class over the training slots (every view at every radius). */
function byClass(errors: readonly number[], slots: readonly TrainingSlot[]): Partial<Record<SceneClass, number>> {
  const sums: Partial<Record<SceneClass, number[]>> = {};
  for (const [i, slot] of slots.entries()) {
    const c = classOf(slot.scene) ?? 'rooms';
    (sums[c] ??= []).push(errors[i]!);
  }
  return Object.fromEntries(Object.entries(sums).map(([c, v]) => [c, mean(v)]));
}
const worstOf = (classes: Partial<Record<SceneClass, number>>) => Math.max(...Object.values(classes));

/**
 * Per technique and sampler, the candidate whose worst scene class (interiors, rooms, objects:
 * the mean over that class's training views at every radius) is lowest: one setting that must
 * serve every kind of scene and every radius, beside the defaults with that sampler.
 */
function chooseTuned(grid: TuneGrid, tuning: readonly Candidate[], errors: readonly number[][], slots: readonly TrainingSlot[]): TuneResult['tuned'] {
  const tuned: TuneResult['tuned'] = {};
  for (const { name: technique } of TUNE_VARIANTS) {
    for (const sampler of grid.samplers) {
      const indices = tuning.map((t, i) => ({ t, i })).filter(({ t }) => t.technique === technique && t.sampler === sampler);
      if (indices.length === 0 || errors[0]!.length === 0) continue;
      const score = (i: number) => worstOf(byClass(errors[i]!, slots));
      const best = indices.reduce((a, b) => (score(b.i) < score(a.i) ? b : a));
      const baseline = indices.find(({ t }) => t.baseline)!;
      tuned[`${technique}/${sampler}`] = {
        technique,
        sampler,
        patch: best.t.patch,
        trainingRmse: mean(errors[best.i]!),
        defaultTrainingRmse: mean(errors[baseline.i]!),
        trainingByClass: byClass(errors[best.i]!, slots),
        defaultTrainingByClass: byClass(errors[baseline.i]!, slots),
        onGridEdge: best.t.baseline ? [] : onGridEdge(grid, best.t.patch),
      };
    }
  }
  return tuned;
}

/** Per study and configuration, the means over every training view: the numbers the docs quote. */
function summarise(cells: readonly StudyCell[]): SummaryRow[] {
  return [...new Set(cells.map((c) => `${c.study}\u0000${c.label}`))].map((key) => {
    const [study, label] = key.split('\u0000') as [string, string];
    const group = cells.filter((c) => c.study === study && c.label === label);
    const of = (pick: (c: StudyCell) => number) => mean(group.map(pick));
    // Over the views where it is defined (the edge RMSE is not for an object seen whole).
    const ofDefined = (pick: (c: StudyCell) => number | null | undefined) => mean(group.map(pick).filter((v): v is number => typeof v === 'number' && Number.isFinite(v)));
    return { study, label, views: group.length, rmseTruth: of((c) => c.rmseTruth), rmseEdge: ofDefined((c) => c.rmseEdge), rmseFalloff: of((c) => c.rmseFalloff), rmseShaded: of((c) => c.rmseShaded), rmseSampled: of((c) => c.rmseSampled), ssimTruth: of((c) => c.ssimTruth), ssimShaded: of((c) => c.ssimShaded), ms: of((c) => c.ms), frameMs: of((c) => c.frameMs) };
  });
}

function printSummary(summary: readonly SummaryRow[], tuned: TuneResult['tuned'], heldOut: TuneResult['heldOut']) {
  console.log('\n| study | configuration | views | RMSE vs truth | vs falloff truth | shaded | vs 576 samples | SSIM | SSIM, shaded | AO + filter ms |\n|---|---|---|---|---|---|---|---|---|---|');
  for (const r of summary) console.log(`| ${r.study} | ${r.label} | ${r.views} | ${r.rmseTruth.toFixed(4)} | ${r.rmseFalloff.toFixed(4)} | ${r.rmseShaded.toFixed(4)} | ${r.rmseSampled.toFixed(4)} | ${r.ssimTruth.toFixed(3)} | ${r.ssimShaded.toFixed(3)} | ${r.ms.toFixed(1)} |`);
  for (const [key, t] of Object.entries(tuned)) {
    const held = heldOut.filter((h) => h.technique === t.technique && h.sampler === t.sampler);
    const { technique: _t, sampler: _s, samples: _n, ...chosen } = t.patch;
    const classes = Object.entries(t.trainingByClass).map(([c, v]) => `${c} ${v.toFixed(4)}`).join(', ');
    console.log(`auto-tune ${key}: ${JSON.stringify(chosen)}${t.onGridEdge.length ? ` (at the grid's edge: ${t.onGridEdge.join(', ')})` : ''}; training RMSE ${t.defaultTrainingRmse.toFixed(4)} -> ${t.trainingRmse.toFixed(4)} (${classes}); held out ${mean(held.map((h) => h.rmseDefault)).toFixed(4)} -> ${mean(held.map((h) => h.rmseTuned)).toFixed(4)}`);
  }
}

function writeOutputs(outDir: string, meta: Record<string, unknown>, cells: StudyCell[], tune: TuneResult, summary: SummaryRow[]) {
  writeFileSync(join(outDir, 'study.json'), `${JSON.stringify({ ...meta, ...tune, summary, cells }, null, 2)}\n`);
  writeFileSync(join(outDir, 'tuned.json'), `${JSON.stringify(tune.tuned, null, 2)}\n`);
  const columns = ['scene', 'camera', 'study', 'label', 'rmseTruth', 'rmseEdge', 'rmseFalloff', 'rmseShaded', 'rmseSampled', 'ssimTruth', 'ssimShaded', 'ms', 'frameMs'] as const;
  writeFileSync(join(outDir, 'study.csv'), `${columns.join(',')}\n${cells.map((c) => columns.map((k) => JSON.stringify(c[k])).join(',')).join('\n')}\n`);
  writeReport(join(outDir, 'report.html'), meta, cells, tune, summary);
}

async function main() {
  const { flag, option } = parseArgs();
  const quick = flag('quick');
  const outDir = resolve(option('out') ?? join(repoRoot, 'study/out'));
  const options: ViewOptions = { outDir, size: quick ? { width: 64, height: 64 } : { width: 320, height: 240 }, rays: quick ? 64 : 256, quick };
  const all = studyScenes(quick);
  const only = option('scene');
  const scenes = only ? all.filter((s) => s.name === only) : all;
  if (only && scenes.length === 0) throw new Error(`--scene ${only}: no such scene (known: ${all.map((s) => s.name).join(', ')})`);
  const studyFilter = option('study');
  const configs = configurations(quick, studyFilter);
  const grid = tuneGrid(quick);
  const tuning = studyFilter && !'auto-tune'.includes(studyFilter.toLowerCase()) ? [] : candidates(grid);
  const scales = radiusScales(quick);
  const trainingViews = scenes.reduce((n, sc) => n + sc.cameras.length - 1, 0);
  const heldOutViews = scenes.length;
  const step = progress(scenes.length * configs.length + trainingViews * scales.length + heldOutViews * scales.length);
  mkdirSync(join(outDir, 'images'), { recursive: true });

  const started = Date.now();
  const cells: StudyCell[] = [];
  /** tuneErrors[candidate][training slot] = RMSE against the truth; slots[k] says which view and radius. */
  const tuneErrors: number[][] = tuning.map(() => []);
  const slots: TrainingSlot[] = [];
  const radii: Record<string, number> = {};
  const heldOut: TuneResult['heldOut'] = [];
  let tuned: TuneResult['tuned'] = {};
  let renderer = '';
  let browserVersion = '';
  const session = await openStudyBrowser(options.size);
  const open = (query: Record<string, string | number>) => session.open(query);
  const closeChecked = (view: View) => session.closeChecked(view.demo);
  const radiusOf = (scene: (typeof scenes)[number], mesh: ReturnType<(typeof scenes)[number]['mesh']>) => scene.radius ?? aoRadiusFor(mesh.bounds);
  try {
    for (const scene of scenes) {
      const mesh = scene.mesh();
      const radius = radiusOf(scene, mesh);
      radii[scene.name] = radius;
      for (const camera of scene.cameras.keys()) {
        // Held out: scored once the auto-tune has chosen, below.
        if (!isTraining(scene, camera)) continue;
        for (const scale of scales) {
          const view = await openView(open, scene, mesh, camera, roundRadius(radius * scale), options, scale);
          renderer ||= await view.demo.call<string>('renderer');
          browserVersion ||= await view.demo.page.browser().version();
          // The studies on the first camera at the scene's own radius; the auto-tune on every
          // training camera at every radius.
          if (scale === 1 && camera === 0) cells.push(...(await scoreConfigurations(view, configs, options, step)));
          if (tuning.length) {
            for (const [i, score] of (await scoreInPage(view, tuning.map((t) => t.patch))).entries()) tuneErrors[i]!.push(score);
            slots.push({ scene: scene.name, scale });
          }
          step(`${view.prefix} auto-tune, ${tuning.length} candidates`);
          await closeChecked(view);
        }
      }
    }
    tuned = chooseTuned(grid, tuning, tuneErrors, slots);
    // The held-out views at every radius: the defaults with each chosen sampler, and the tuned
    // settings; the tuned obscurance is kept as an image, so the report can show the worst view.
    const entries = Object.values(tuned);
    const baselineOf = (t: (typeof entries)[number]) => tuning.find((c) => c.baseline && c.technique === t.technique && c.sampler === t.sampler)!.patch;
    for (const scene of scenes) {
      const mesh = scene.mesh();
      const camera = scene.cameras.length - 1;
      for (const scale of scales) {
        const view = await openView(open, scene, mesh, camera, roundRadius(radii[scene.name]! * scale), options, scale);
        const scores = await scoreInPage(view, entries.flatMap((t) => [baselineOf(t), t.patch as Partial<Params>]));
        for (const [i, t] of entries.entries()) {
          const image = await writeObscurance(view, t.patch as Partial<Params>, options, `${view.prefix}-tuned-${t.technique.replace(/\W+/g, '_')}-${t.sampler}`);
          heldOut.push({ scene: scene.name, camera, scale, radius: view.radius, technique: t.technique, sampler: t.sampler, rmseDefault: scores[2 * i]!, rmseTuned: scores[2 * i + 1]!, image, truth: `images/${view.prefix}-truth.png` });
        }
        await closeChecked(view);
        step(`${view.prefix} held-out scores`);
      }
    }
  } finally {
    process.stderr.write('\n');
    await session.close();
  }
  const meta = { date: new Date().toISOString(), quick, size: options.size, rays: options.rays, renderer, browser: browserVersion, machine: machineInfo(), radii, radiusScales: scales, seconds: Math.round((Date.now() - started) / 1000) };
  // --merge FILE: this run's studies replace theirs in an earlier run's study.json, which keeps the
  // rest (its other studies, its auto-tune and its meta), so one study can be rerun or added alone.
  const merge = option('merge');
  if (merge) {
    const earlier = JSON.parse(readFileSync(resolve(merge), 'utf8')) as typeof meta & TuneResult & { cells?: StudyCell[]; summary: ReturnType<typeof summarise>; perScene?: Record<string, unknown> };
    const ran = new Set(cells.map((c) => c.study));
    if (!earlier.cells) {
      // The docs' trimmed form (docs/data/study.json: summary rows and per-scene means, no cells):
      // its other studies' rows and means are kept as they are, beside this run's cells.
      const { summary: earlierSummary, perScene = {}, tuned: earlierTuned, heldOut: earlierHeldOut, ...earlierMeta } = earlier;
      const summary = [...earlierSummary.filter((r) => !ran.has(r.study)), ...summarise(cells)];
      printSummary(summarise(cells), {}, []);
      const kept = Object.fromEntries(Object.entries(perScene).filter(([study]) => !ran.has(study)));
      writeOutputs(outDir, { ...earlierMeta, perScene: kept, merged: { date: meta.date, studies: [...ran], seconds: meta.seconds } }, cells, { tuned: earlierTuned, heldOut: earlierHeldOut }, summary);
      console.log(`wrote ${outDir}: ${merge}'s studies with ${[...ran].join(', ')} from this run (${cells.length} cells)`);
      return;
    }
    const all = [...earlier.cells.filter((c) => !ran.has(c.study)), ...cells];
    const summary = summarise(all);
    printSummary(summary.filter((r) => ran.has(r.study)), {}, []);
    const { cells: _cells, summary: _summary, tuned: earlierTuned, heldOut: earlierHeldOut, ...earlierMeta } = earlier as typeof earlier & { summary: unknown };
    writeOutputs(outDir, { ...earlierMeta, merged: { date: meta.date, studies: [...ran], seconds: meta.seconds } }, all, { tuned: earlierTuned, heldOut: earlierHeldOut }, summary);
    console.log(`wrote ${outDir}: ${merge}'s run with ${[...ran].join(', ')} from this one, ${all.length} cells`);
    return;
  }
  const summary = summarise(cells);
  printSummary(summary, tuned, heldOut);
  writeOutputs(outDir, meta, cells, { tuned, heldOut }, summary);
  console.log(`wrote ${outDir}: ${cells.length} cells, report.html`);
}

await main();
