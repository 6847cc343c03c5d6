/**
 * The generated documentation: docs/study.md, docs/performance.md and docs/parameters.md, the
 * README's generated blocks (parameters, the headline study and bench tables), docs/three.md's
 * blocks (the pass's settings, its bench rows), and the tuned
 * presets (src/tuned-presets.ts), from the schema and from the last runs' JSON kept in docs/data/.
 *
 *   npm run docs:generate                                    regenerate everything from docs/data/
 *   npm run docs:generate -- --study study/out/study.json    first take a finished study run
 *   npm run docs:generate -- --bench bench/out/bench.json    first take a finished bench run
 *       [--bench-note TEXT]                                  with a note on how it was run
 *   npm run docs:generate -- --peers study/out/peers.json    first take a finished study:peers run
 *   npm run docs:generate -- --temporal study/out/temporal.json    first take a finished study:temporal run
 *   npm run docs:generate -- --raytraced study/out/raytraced.json  first take a finished study:raytraced run
 *
 * tests/unit/docs.test.ts fails when a generated file is stale. Every table names its run: the
 * date, the machine and the browser, in one header line.
 */
import { existsSync, readFileSync, writeFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { defaultParams, describeRange, paramNames, schema, TECHNIQUES, withParams, type ParamSpec } from '../src/params.js';
import { sliceLayout } from '../src/techniques/slice/layout.js';
import { PARAM_DOCS } from '../src/param-docs.js';
import { PASS_SETTINGS, QUALITY_MODES } from '../src/three/pass-settings.js';
import { comparisonPage, figurePanels, FIGURE_SCENES, paretoSvg, type FrameTimes, type PeersData } from '../harness/comparison.js';
import { temporalHeadline, temporalPage, type TemporalData } from './temporal-page.js';
import { decodePng, encodePng, sideBySide } from '../harness/png.js';
import { SCENE_CLASSES, classOf, type SceneClass } from '../study/configurations.js';
import { parseArgs } from '../harness/args.js';
import { machineInfo } from '../harness/machine.js';
import { repoRoot } from '../harness/paths.js';
// Types only: the imports are erased, so neither run starts.
import type { Row, Stat } from '../bench/run.js';
import type { StudyCell, SummaryRow, TuneResult } from '../study/report.js';

// ---- the runs' data ------------------------------------------------------------------------

type BenchRow = Row;

export interface BenchData {
  date: string;
  frames: number;
  rounds: number;
  warmup: number;
  renderer: string;
  browser: string;
  machine?: { cpus?: number; cpuModel?: string; memoryGiB?: number; node?: string };
  targets: { name: string; value: number; limit: number | null; met: boolean }[];
  references: Record<string, { points: number; rays: number; standardError: number }>;
  rows: BenchRow[];
  /** What a reader must know about how the run was made (e.g. that it shared the machine), given on import. */
  note?: string;
}

/** What docs/data/study.json keeps of a study run: everything but the per-cell images. */
export interface StudyData {
  date: string;
  renderer: string;
  size: { width: number; height: number };
  rays: number;
  radii: Record<string, number>;
  /** The radii the auto-tune trained and was held out at, as multiples of each scene's. */
  radiusScales?: number[];
  seconds: number;
  machine?: BenchData['machine'];
  browser?: string;
  summary: SummaryRow[];
  /** Mean RMSE against the truth per study, configuration and scene, over the views the studies ran on (camera 0 of each scene). */
  perScene: Record<string, Record<string, Record<string, number>>>;
  tuned: TuneResult['tuned'];
  heldOut: TuneResult['heldOut'];
}

const DATA = join(repoRoot, 'docs/data');

/** This machine, for a run's JSON that did not record one (the run and the import happen on one machine). */
const thisMachine = (): NonNullable<BenchData['machine']> => machineInfo();

/** A study run's study.json, trimmed to what the docs need. */
function trimStudy(file: string): StudyData {
  const run = JSON.parse(readFileSync(file, 'utf8')) as Omit<StudyData, 'perScene'> & { cells: StudyCell[]; perScene?: StudyData['perScene'] };
  // A run merged into the docs' trimmed form carries the other studies' means; its cells add its own.
  const perScene: StudyData['perScene'] = { ...run.perScene };
  const sums = new Map<string, { sum: number; n: number }>();
  for (const c of run.cells) {
    const key = JSON.stringify([c.study, c.label, c.scene]);
    const s = sums.get(key) ?? { sum: 0, n: 0 };
    s.sum += c.rmseTruth;
    s.n++;
    sums.set(key, s);
  }
  for (const [key, { sum, n }] of sums) {
    const [study, label, scene] = JSON.parse(key) as [string, string, string];
    ((perScene[study] ??= {})[label] ??= {})[scene] = sum / n;
  }
  return { date: run.date, renderer: run.renderer, size: run.size, rays: run.rays, radii: run.radii, ...(run.radiusScales ? { radiusScales: run.radiusScales } : {}), seconds: run.seconds, machine: run.machine ?? thisMachine(), ...(run.browser ? { browser: run.browser } : {}), summary: run.summary, perScene, tuned: run.tuned, heldOut: run.heldOut };
}

function trimBench(file: string, note?: string): BenchData {
  const run = JSON.parse(readFileSync(file, 'utf8')) as BenchData & { machine?: Record<string, unknown> };
  return { ...run, ...(note ? { note } : {}), machine: { ...thisMachine(), ...(run.machine as BenchData['machine']) }, rows: run.rows.map(({ scene, size, config, filter, passes, gpuFrame, wallFrame, rmse }) => ({ scene, size, config, ...(filter ? { filter } : {}), passes, ...(gpuFrame ? { gpuFrame } : {}), wallFrame, ...(rmse !== undefined ? { rmse } : {}) })) };
}

// ---- formatting ------------------------------------------------------------------------------

const f4 = (x: number | undefined) => (x === undefined ? '' : x.toFixed(4));
const f1 = (x: number | undefined) => (x === undefined ? '' : x.toFixed(1));
const spread = (s?: Stat) => (s ? `${s.median.toFixed(1)} (${s.min.toFixed(1)}-${s.max.toFixed(1)})` : '');
const table = (head: readonly string[], rows: readonly (readonly string[])[]) => [`| ${head.join(' | ')} |`, `|${head.map(() => '---').join('|')}|`, ...rows.map((r) => `| ${r.join(' | ')} |`)].join('\n');
const mean = (values: readonly number[]) => values.reduce((a, b) => a + b, 0) / Math.max(1, values.length);
const browserName = (ua: string | undefined) => (ua ? (/(HeadlessChrome|Chrome)\/[\d.]+/.exec(ua)?.[0] ?? ua) : 'headless Chromium');
const machineLine = (m: BenchData['machine']) => (m ? `${m.cpus ?? '?'} CPU cores (${m.cpuModel ?? 'unknown'}), ${m.memoryGiB ?? '?'} GiB` : 'machine not recorded');
/** The one header line every generated table carries. */
const runLine = (what: string, date: string, machine: BenchData['machine'], renderer: string, browser: string | undefined) => `${what} of ${date.replace('T', ' ').replace(/\.\d+Z$/, ' UTC')} on ${machineLine(machine)}; renderer ${renderer}; ${browserName(browser)}.`;

// ---- parameters -------------------------------------------------------------------------------

function rangeOf(spec: ParamSpec): string {
  switch (spec.kind) {
    case 'number':
      return `${describeRange(spec)}${spec.integer ? ', integer' : ''}`;
    case 'enum':
      return spec.options.map((o) => `\`${o}\``).join(', ');
    case 'boolean':
      return 'true / false';
    case 'color':
      return 'RGB, each in [0, 1]';
  }
}
const defaultOf = (spec: ParamSpec) => (spec.kind === 'color' ? `[${spec.value.join(', ')}]` : String(spec.value));
const nameOf = (name: string, spec: ParamSpec) => `\`${name}\`${spec.kind === 'number' && spec.symbol ? ` (${spec.symbol})` : ''}`;

/** Every parameter with its documentation: docs/parameters.md. */
export function parametersTable(): string {
  return table(
    ['parameter', 'group', 'default', 'range', 'what it does'],
    paramNames.map((name) => {
      const spec: ParamSpec = schema[name];
      return [nameOf(name, spec), spec.group, defaultOf(spec), rangeOf(spec), `${PARAM_DOCS[name]}${spec.compileTime ? ' Rebuilds a shader.' : ''}${spec.studyOnly ? " A study knob: not in the three.js passes' configuration." : ''}`];
    }),
  );
}

/** The README's short form: name, default, range and label. */
/** The README's table: every setting more than one technique reads (each technique's own are in docs/parameters.md). */
export function parametersSummary(): string {
  const shared = paramNames.filter((name) => ((schema[name] as ParamSpec).techniques?.length ?? 2) > 1);
  return table(
    ['parameter', 'default', 'range', ''],
    shared.map((name) => {
      const spec: ParamSpec = schema[name];
      return [nameOf(name, spec), defaultOf(spec), rangeOf(spec), spec.label];
    }),
  );
}

// ---- the study --------------------------------------------------------------------------------

const SCENE_ORDER = ['room', 'cornell_box', 'sibenik', 'sponza', 'bunny', 'teapot', 'dragon'];
const scenesOf = (study: StudyData) => SCENE_ORDER.filter((s) => s in study.radii).concat(Object.keys(study.radii).filter((s) => !SCENE_ORDER.includes(s)));

/** Rows of one study: each configuration's RMSE against the truth per scene, and the mean. */
function perSceneTable(study: StudyData, name: string, labels?: readonly string[]): string {
  const scenes = scenesOf(study);
  const rows = study.perScene[name] ?? {};
  return table(
    ['configuration', ...scenes, 'mean'],
    (labels ?? Object.keys(rows)).filter((l) => rows[l]).map((label) => [label, ...scenes.map((s) => f4(rows[label]![s])), f4(study.summary.find((r) => r.study === name && r.label === label)?.rmseTruth)]),
  );
}

/** The defaults piece by piece, the filter's normal weight, GTAO's power, the bitmask's thickness and N, the depth MIP chain and the slice layout (empty for a run without them). */
function piecesSection(study: StudyData): string {
  if (!study.perScene['defaults']) return '';
  const optional = (name: string, text: string) => (study.perScene[name] ? `\n${text}\n\n${perSceneTable(study, name)}\n` : '');
  return `
## The defaults, piece by piece

GTAO at N = 16 without the guard band and without the filter's normal weight (the defaults
before this study found them), with the normal weight, and with both (the defaults):

${perSceneTable(study, 'defaults')}
${optional('blur normal power', "The separable bilateral's normal weight (`blurNormalPower`): a crease's dark line, where the depth runs on continuously and the depth weight lets the blur cross, keeps to its own faces.")}${optional('gtao power', "GTAO's estimate raised to a power (`gtaoPower`, XeGTAO's final value power) at the truth's own range R = 1 and the default R = 2: it darkens what the march leaves too open, and the auto-tune weighs it against every scene class.")}${optional('bitmask thickness', "The visibility bitmask (`technique: 'bitmask'`) at N = 16, by its thickness t in units of r: how far behind its visible face each sample occludes. Small values let light pass behind thin objects and, in scenes of thick walls, leak; large ones approach GTAO's height field.")}${optional('bitmask samples', 'The visibility bitmask at the default thickness, by N (the same slices and steps as GTAO at that N).')}${optional('depth MIP chain', "The slice estimators with their far steps on the depth MIP chain (`depthMips`), at N = 16 and 32: each far step reads one real G-buffer point of a 2^k block instead of the point it lands on. Beside them, the same technique and N without it: `gtao` and `bitmask` in the first table, `gtao N=32` and `bitmask N=32` above.")}${optional('raytraced rays', 'The ray tracer (`technique: \'raytraced\'`) for one frame at 1, 4 and 16 rays a pixel, filtered: the error a moving view shows. A still view with `temporal` averages its frames without limit (docs/temporal.md has 8, 32 and 128 frames).')}${optional('slice layout', 'The slice estimators with their N reads spent as few slices of long marches or many slices of short ones (slices x steps a side, both sides: N = 16, 32 and 64). Two slices of 16 steps and eight of 4 read as much (N = 64); which of the two buys accuracy says whether the error of a frame is noise the 4 x 4 tile, the filter and accumulation average away (the slices turn per pixel and per frame) or a bias of the march itself.')}`;
}

/**
 * The guard band's section of the study page: RMSE per scene, and over the pixels near the edge
 * and the whole frame's GPU time beside the band's width (empty for a run without the study).
 */
function guardBandSection(study: StudyData): string {
  const rows = study.summary.filter((r) => r.study === 'guard band');
  if (!rows.length) return '';
  const cost = table(
    ['configuration', 'RMSE vs truth', 'within a tenth of the height of the edge', 'frame GPU ms', 'AO + filter ms'],
    rows.map((r) => [r.label, f4(r.rmseTruth), r.rmseEdge === undefined ? '' : f4(r.rmseEdge), r.frameMs === undefined ? '' : f1(r.frameMs), f1(r.ms)]),
  );
  return `
## Guard band

The G-buffer drawn past the viewport by a fraction of its height on every side (\`guardBand\`;
SAO's guard band), so that occluders just off screen count; the AO and its filter still run only
over the viewport. The defaults otherwise, on camera 0 of each scene. The frame's GPU time is
every pass's (the larger G-buffer included); the edge column scores only the pixels within a
tenth of the image's height of its edge, where the band can change anything.

${perSceneTable(study, 'guard band')}

Means over the scenes:

${cost}
`;
}

/** Per tuned variant: held-out RMSE of the defaults and of the tuned settings, by scene. */
function heldOutRows(study: StudyData, key: string) {
  const t = study.tuned[key]!;
  const held = study.heldOut.filter((h) => h.technique === t.technique && h.sampler === t.sampler);
  return { t, held, rmseDefault: mean(held.map((h) => h.rmseDefault)), rmseTuned: mean(held.map((h) => h.rmseTuned)) };
}

const CLASSES = Object.keys(SCENE_CLASSES) as SceneClass[];
const worstClass = (byClass: Record<string, number> | undefined) => (byClass ? Math.max(...Object.values(byClass)) : Infinity);

/**
 * The chosen setting per technique variant: of its samplers, the one whose worst scene class on
 * the training views is lowest (chosen on training data, like the setting itself).
 */
function bestTuned(study: StudyData): ReturnType<typeof heldOutRows>[] {
  const byVariant = new Map<string, ReturnType<typeof heldOutRows>>();
  for (const key of Object.keys(study.tuned)) {
    const r = heldOutRows(study, key);
    const seen = byVariant.get(r.t.technique);
    if (!seen || worstClass(r.t.trainingByClass) < worstClass(seen.t.trainingByClass)) byVariant.set(r.t.technique, r);
  }
  return [...byVariant.values()];
}

/** Held-out mean RMSE per scene class (every held-out view and radius of the class's scenes). */
function heldOutByClass(held: StudyData['heldOut'], pick: (h: StudyData['heldOut'][number]) => number): Record<SceneClass, number | undefined> {
  return Object.fromEntries(CLASSES.map((c) => {
    const rows = held.filter((h) => classOf(h.scene) === c);
    return [c, rows.length ? mean(rows.map(pick)) : undefined];
  })) as Record<SceneClass, number | undefined>;
}

/** The study's tuned presets as TypeScript: src/tuned-presets.ts, which src/presets.ts spreads. */
export function tunedPresetsSource(study: StudyData): string {
  // A preset ships only where the held-out views confirm it: a tuned setting that scores worse
  // than the defaults there (it fit the training views' worst class and nothing else) is left out.
  const confirmed = bestTuned(study).filter((r) => !(r.rmseTuned > r.rmseDefault));
  const entries = confirmed.map(({ t }) => {
    const patch = { relativeToRadius: true, ...t.patch };
    // Only what the technique reads: a setting of another technique's would be carried for nothing.
    const technique = String((patch as { technique?: string }).technique);
    const reads = ([name]: [string, unknown]) => {
      const techniques = (schema[name as keyof typeof schema] as { techniques?: readonly string[] }).techniques;
      return !techniques || techniques.includes(technique);
    };
    const fields = Object.entries(patch)
      .filter(reads)
      .map(([k, v]) => `${k}: ${typeof v === 'string' ? `'${v}'` : String(v)}`);
    return `  'tuned: ${t.technique}': { ${fields.join(', ')} },`;
  });
  return `// Generated by scripts/docs.ts (npm run docs:generate) from docs/data/study.json, the last study
// run's auto-tune: per technique, the setting whose worst scene class (interiors, rooms,
// objects) was closest to the ray-traced truth on the training views at every radius, where the
// held-out views do not score it worse than the defaults (docs/study.md shows every one). Edit
// neither by hand; tests/unit/docs.test.ts fails when it is stale.
import type { Params } from './params.js';

export const TUNED_PRESETS = {
${entries.join('\n')}
} as const satisfies Record<string, Partial<Params>>;
`;
}

/**
 * Per tuned variant and scene class, the held-out view (and radius) where the tuned setting is
 * furthest from the truth, shown beside the truth: docs/study-worst-<variant>.png, from a study
 * run's images (beside its study.json). Returns the files written.
 */
export function writeWorstViews(study: StudyData, runDir: string): string[] {
  const written: string[] = [];
  for (const { t, held } of bestTuned(study)) {
    const panels = [];
    for (const c of CLASSES) {
      const rows = held.filter((h) => classOf(h.scene) === c);
      if (!rows.length) continue;
      const worst = rows.reduce((a, b) => (b.rmseTuned > a.rmseTuned ? b : a));
      if (!worst.image || !existsSync(join(runDir, worst.image)) || !existsSync(join(runDir, worst.truth))) continue;
      panels.push(decodePng(readFileSync(join(runDir, worst.truth))), decodePng(readFileSync(join(runDir, worst.image))));
    }
    if (!panels.length) continue;
    const file = `docs/study-worst-${t.technique.replace(/\W+/g, '-')}.png`;
    writeFileSync(join(repoRoot, file), encodePng(sideBySide(panels)));
    written.push(file);
  }
  return written;
}

/** The README's study table: RMSE against the ray-traced truth per scene for the headline configurations. */
export function studyHeadline(study: StudyData): string {
  return `${perSceneTable(study, 'techniques', ['gtao', 'bitmask', 'alchemy', 'alchemy, hemisphere samples', 'crytek', 'raytraced', 'AO off'])}\n\nRMSE of the obscurance against ray-traced AO (lower is better) at the defaults (GTAO; the others with the same shared settings), N = 16, each scene at its own radius; \`raytraced\` is one frame of 4 rays a pixel, filtered (a still view accumulates it towards 0). The run, the settings tuned against the truth at several radii and every other study: [docs/study.md](docs/study.md).`;
}

/** A study:raytraced run (study/raytraced.ts). */
export interface RaytracedData {
  date: string;
  size: { width: number; height: number };
  rays: number;
  renderer: string;
  browser?: string;
  machine: Parameters<typeof runLine>[2];
  entries: { label: string }[];
  rows: { scene: string; sceneClass: string; label: string; rmseTruth: number; truthError: number }[];
}

/** docs/study.md's section on the ray tracer: each entry's RMSE per scene class on the held-out views, and the truth's own noise. */
export function raytracedSection(data: RaytracedData): string {
  const classes = CLASSES.filter((c) => data.rows.some((r) => r.sceneClass === c));
  const meanOf = (rows: { rmseTruth: number }[]) => (rows.length ? rows.reduce((s, r) => s + r.rmseTruth, 0) / rows.length : undefined);
  const body = table(
    ['configuration', ...classes.map((c) => `${c}, held out`), 'mean'],
    data.entries.map(({ label }) => [label, ...classes.map((c) => f4(meanOf(data.rows.filter((r) => r.label === label && r.sceneClass === c)))), f4(meanOf(data.rows.filter((r) => r.label === label)))]),
  );
  const views = [...new Set(data.rows.map((r) => r.scene))];
  const noise = views.map((s) => data.rows.find((r) => r.scene === s)!.truthError);
  return `
## Ray-traced AO on the held-out views

The ray tracer (\`technique: 'raytraced'\`) against GTAO at its defaults, on each scene's held-out camera at its own radius (${views.length} views): one filtered frame at 1 and 4 rays a pixel, and a still view with \`temporal\` accumulating 4 rays a frame. RMSE of the obscurance against the ray-traced truth, the mean over each class's views. The truth has noise of its own (${data.rays} stratified rays a pixel: a mean standard error of ${f4(Math.min(...noise))} to ${f4(Math.max(...noise))} per view), which sets the floor an accumulated frame approaches.

${body}

${runLine('Ray-traced run', data.date, data.machine, data.renderer, data.browser)} Regenerate: \`npm run study:raytraced\`, then \`npm run docs:generate -- --raytraced study/out/raytraced.json\`.
`;
}

export function studyPage(study: StudyData, raytraced?: RaytracedData): string {
  const summary = table(
    ['study', 'configuration', 'views', 'RMSE vs truth', 'vs falloff truth', 'shaded image', 'vs 576 samples', 'SSIM', 'SSIM, shaded', 'AO + filter ms'],
    study.summary.map((r) => [r.study, r.label, String(r.views), f4(r.rmseTruth), f4(r.rmseFalloff), f4(r.rmseShaded), f4(r.rmseSampled), r.ssimTruth.toFixed(3), r.ssimShaded.toFixed(3), f1(r.ms)]),
  );
  const classHead = CLASSES.map((c) => `${c}, held out (default -> tuned)`);
  const tuned = table(
    ['technique', 'sampler', 'chosen', 'worst class, training (default -> tuned)', ...classHead, 'held out, mean (default -> tuned)'],
    Object.keys(study.tuned).map((key) => {
      const { t, held, rmseDefault, rmseTuned } = heldOutRows(study, key);
      const { technique: _t, sampler: _s, samples: _n, ...chosen } = t.patch;
      const byDefault = heldOutByClass(held, (h) => h.rmseDefault);
      const byTuned = heldOutByClass(held, (h) => h.rmseTuned);
      return [
        t.technique,
        t.sampler,
        `\`${JSON.stringify(chosen)}\`${t.onGridEdge.length ? ` (grid edge: ${t.onGridEdge.join(', ')})` : ''}`,
        `${f4(worstClass(t.defaultTrainingByClass))} -> ${f4(worstClass(t.trainingByClass))}`,
        ...CLASSES.map((c) => (byTuned[c] === undefined ? '' : `${f4(byDefault[c])} -> ${f4(byTuned[c])}`)),
        `${f4(rmseDefault)} -> ${f4(rmseTuned)}`,
      ];
    }),
  );
  const scales = study.radiusScales ?? [1];
  const best = table(
    ['technique', 'sampler', ...scenesOf(study).map((s) => `${s} (default -> tuned)`)],
    bestTuned(study).map(({ t, held }) => [t.technique, t.sampler, ...scenesOf(study).map((s) => {
      const rows = held.filter((x) => x.scene === s);
      return rows.length ? `${mean(rows.map((h) => h.rmseDefault)).toFixed(3)} -> ${mean(rows.map((h) => h.rmseTuned)).toFixed(3)}` : '';
    })]),
  );
  const worstFigures = bestTuned(study)
    .map(({ t }) => `docs/study-worst-${t.technique.replace(/\W+/g, '-')}.png`)
    .filter((file) => existsSync(join(repoRoot, file)))
    .map((file) => `![${file.slice(5)}: per class (${CLASSES.join(', ')}), the truth and the tuned setting at its worst held-out view](${file.slice(5)})`)
    .join('\n');
  const radii = scenesOf(study).map((s) => `${s} ${study.radii[s]}`).join(', ');
  // The figures npm run study:figures made from a run (truth, GTAO, Alchemy, Crytek, difference x 4).
  const figures = scenesOf(study).filter((s) => existsSync(join(repoRoot, 'docs', `study-${s}.png`))).map((s) => `![${s}: truth, GTAO, Alchemy, Crytek, |truth - GTAO| x 4](study-${s}.png)`).join('\n');
  return `# The study

<!-- Generated by scripts/docs.ts from docs/data/study.json: edit the script, not this page. -->

${runLine('Study run', study.date, study.machine, study.renderer, study.browser)} ${study.size.width} x ${study.size.height}, ${study.rays} stratified rays per pixel for the truth, ${Math.round(study.seconds / 60)} minutes.

\`npm run study\` runs the thesis' comparative study (Rouabeh 2018, §4.5) as one command
(\`study/run.ts\`). For every scene and camera it renders the G-buffer headless and ray-traces a
ground truth against the scene's real triangles (\`harness/truth/\`): cosine-weighted AO with
rays bounded at r, and the same weighed by the Alchemy paper's falloff rho(t) = u t / max(u, t)^2
(u = r / 10). Each configuration is scored against both truths, against the thesis' own
reference (the same settings at 576 samples, unfiltered: sampling error only), and as a final
shaded image against the frame shaded with the ray-traced AO: RMSE over the foreground, SSIM,
and GPU milliseconds of the AO and filter passes. It writes \`study/out/\` (study.json, study.csv,
every image, report.html with image grids and error-against-time plots).

Scenes and radii (scene units; a tenth of the bounding radius unless the scene has its own):
${radii}. Three cameras each: the studies below run on the first, the auto-tune trains on the
first two at every radius, and the last is held out of it.

## Each scene, at the defaults

RMSE against the ray-traced truth (lower is better) on camera 0 of each scene:

${perSceneTable(study, 'techniques')}

Camera 0 of each scene: the ray-traced truth, GTAO (the defaults), Alchemy, Crytek, and
|truth - GTAO| x 4.

${figures}

## Every configuration

Means over camera 0 of the scenes.

${summary}

## Samplers and kernel size, per scene

${perSceneTable(study, 'A: samplers')}

${perSceneTable(study, 'B: kernel size')}

## Filters and resolution, per scene

${perSceneTable(study, 'filters')}

${perSceneTable(study, 'resolution')}
${piecesSection(study)}${guardBandSection(study)}${raytraced ? raytracedSection(raytraced) : ''}
## Auto-tune against the truth

Grid search per technique, sample space and sampler (N = 16, the default filter, settings
relative to r, the range R included), each candidate scored on every training view at
${scales.length} radii per scene (${scales.map((k) => `${k} r`).join(', ')}). The choice minimises
the worst scene class (${CLASSES.map((c) => `${c}: ${SCENE_CLASSES[c].join(', ')}`).join('; ')}),
the mean of that class's training views at every radius: one setting that serves every kind of
scene at any radius, rather than the one that fits the study's cameras best on average. It is
then scored on the held-out views (the last camera of each scene) at the same radii. A parameter
at the edge of its grid is marked: the optimum may lie beyond. \`npm run docs:generate\` writes
the chosen settings to \`src/tuned-presets.ts\`: the presets \`tuned: ...\` are read from this
run's output, not copied by hand.

${tuned}

Each technique's chosen setting on the held-out views, per scene (the mean over the radii):

${best}

Where each falls furthest from the truth: per scene class, the worst held-out view and radius,
the truth beside the tuned setting.

${worstFigures}

Regenerate: \`npm run study\`, then \`npm run docs:generate -- --study study/out/study.json\`.
`;
}

// ---- performance ------------------------------------------------------------------------------

const HEADLINE = ['gtao N=16 bilateral', 'gtao N=16 bilateral, half resolution', 'raytraced 1 ray bilateral', 'raytraced 4 rays bilateral', 'alchemy N=16 bilateral', 'alchemy-ao/three multiply', 'alchemy-ao/three indirect', 'N8AO default', 'N8AO 8 samples', 'three GTAOPass', 'three SAOPass', 'three SSAOPass', 'plain render'];

function mainSize(bench: BenchData): string {
  return bench.rows.some((r) => r.size === '1280x720') ? '1280x720' : bench.rows[0]?.size ?? '';
}

/** The README's bench table: whole-frame GPU ms and RMSE, ours against the peers at their defaults. */
export function benchHeadline(bench: BenchData, compared = false): string {
  const size = mainSize(bench);
  const rows = HEADLINE.flatMap((config) => bench.rows.filter((r) => r.scene === 'room' && r.size === size && r.config === config));
  const body = table(['configuration (the room, ' + size.replace('x', ' x ') + ')', 'GPU ms per frame', 'RMSE vs ray-traced'], rows.map((r) => [r.config, f1(r.gpuFrame?.median ?? r.wallFrame.median), f4(r.rmse)]));
  return `${body}\n\nOn SwiftShader, a CPU renderer: on a GPU every number is far smaller and only ratios carry over${bench.note ? ` (${bench.note.charAt(0).toLowerCase()}${bench.note.slice(1).replace(/\.$/, '')})` : ''}. The peers run at their own defaults here, so the RMSE column says how far each default is from cosine AO at r = 1, not which algorithm is better${compared ? ': every peer tuned against the truth as alchemy-ao is, scored on held-out views, is [docs/comparison.md](docs/comparison.md)' : ''}. The run, every pass and configuration: [docs/performance.md](docs/performance.md).`;
}

function benchLine(r: BenchRow, withScene: boolean): string[] {
  const floor = Object.entries(r.passes).find(([k]) => k.startsWith('floor'))?.[1];
  // The row's AO pass is timed under its technique's name.
  const ao = TECHNIQUES.map((technique) => r.passes[technique]).find((pass) => pass !== undefined) ?? floor;
  const resampling = r.passes.downsample && r.passes.upsample ? f1(r.passes.downsample.median + r.passes.upsample.median) : '';
  const filter = r.filter && r.filter !== 'none' ? f1(r.passes[r.filter]?.median) : '';
  return [...(withScene ? [`${r.scene} ${r.size}`] : []), r.config, f1(r.passes.gbuffer?.median), spread(ao), filter, resampling, f1(r.passes.shading?.median), spread(r.gpuFrame), f4(r.rmse)];
}

/**
 * docs/three.md's quality table: each level of setQualityMode, what it sets, its error against the
 * ray-traced truth per scene class and its AO + filter time, from the study's 'quality modes' rows.
 */
export function qualityModesTable(study: StudyData): string {
  const rows = study.perScene['quality modes'];
  if (!rows) return 'No study run with the quality levels yet: `npm run study -- --study quality --merge study/out/study.json` (a full run), then `npm run docs:generate -- --study` with its output.';
  const classes = Object.keys(SCENE_CLASSES) as (keyof typeof SCENE_CLASSES)[];
  const classMean = (label: string, c: keyof typeof SCENE_CLASSES) => {
    const values = SCENE_CLASSES[c].map((scene) => rows[label]?.[scene]).filter((v): v is number => v !== undefined);
    return values.length ? values.reduce((a, b) => a + b, 0) / values.length : undefined;
  };
  return `${table(
    ['level', 'sets', 'GTAO and the bitmask read', ...classes.map((c) => `RMSE, ${c}`), 'AO + filter ms'],
    Object.entries(QUALITY_MODES).map(([level, patch]) => {
      const { slices, steps } = sliceLayout(withParams(defaultParams(), patch));
      return [
        level,
        Object.entries(patch).map(([k, v]) => `${k} ${String(v)}`).join(', ') || 'the defaults',
        `${slices} ${slices === 1 ? 'slice' : 'slices'} x 2 sides x ${steps} steps = ${2 * slices * steps}`,
        ...classes.map((c) => f4(classMean(level, c))),
        f1(study.summary.find((r) => r.study === 'quality modes' && r.label === level)?.ms),
      ];
    }),
  )}\n\nRMSE of the obscurance against ray-traced AO on each scene's first camera at its own radius, averaged per class; milliseconds of the AO and filter passes on the study's renderer (${study.renderer.replace(/^ANGLE \((.*)\)$/, '$1').split(',')[1]?.trim() ?? study.renderer}), for comparing the levels with each other. The full pipeline with the defaults (GTAO) otherwise; the pass runs the same estimator.`;
}

/** docs/three.md's settings table: the pass's own settings, from src/three/settings.ts. */
export function threeSettingsTable(): string {
  return table(
    ['setting', 'default', 'values', 'what it does'],
    Object.entries(PASS_SETTINGS).map(([name, spec]) => [
      `\`${name}\``,
      Array.isArray(spec.value) ? `[${spec.value.join(', ')}]` : String(spec.value),
      'options' in spec ? spec.options.map((o) => `\`${o}\``).join(', ') : 'min' in spec ? `[${spec.min}, ${spec.max}]` : Array.isArray(spec.value) ? 'RGB, each in [0, 1]' : 'true / false',
      spec.doc,
    ]),
  );
}

/** The rows of the pass and of the peers it replaces, from the bench run: same scene, camera and composer. */
const THREE_ROWS = ['alchemy-ao/three multiply', 'alchemy-ao/three indirect', 'alchemy-ao/three half resolution', 'alchemy-ao/three N=8', 'alchemy-ao/three bitmask', 'alchemy-ao/three raytraced 1 ray', 'alchemy-ao/three raytraced 4 rays', 'N8AO default', 'three GTAOPass', 'plain render'];
export function threeBenchTable(bench: BenchData): string {
  const size = mainSize(bench);
  const rows = THREE_ROWS.flatMap((config) => bench.rows.filter((r) => r.scene === 'room' && r.size === size && r.config === config));
  if (!rows.length) return 'The last bench run has no three.js rows: `npm run bench`, then `npm run docs:generate -- --bench bench/out/bench.json`.';
  const body = table(['configuration (the room, ' + size.replace('x', ' x ') + ')', 'GPU ms per frame', 'RMSE of the AO vs ray-traced'], rows.map((r) => [r.config, f1(r.gpuFrame?.median ?? r.wallFrame.median), f4(r.rmse)]));
  return `${runLine('Bench run', bench.date, bench.machine, bench.renderer, bench.browser)} Whole frames (scene, AO, output pass), on SwiftShader: only the ratios carry over to a GPU. Both modes compute the same obscurance, so their AO has the same RMSE; they differ in what the frame does with it.\n\n${body}`;
}

/** The rows that price the defaults' guard band and normal weight against the defaults without them. */
const DEFAULT_PIECES = ['gtao N=16 bilateral, no guard band, no normal weight', 'gtao N=16 bilateral, no guard band', 'gtao N=16 bilateral'];

/** What each extra millisecond of the defaults buys on the room: frame time and RMSE beside the defaults without their two additions. */
function defaultsCost(bench: BenchData, size: string): string {
  const rows = DEFAULT_PIECES.map((config) => bench.rows.find((r) => r.scene === 'room' && r.size === size && r.config === config));
  if (rows.some((r) => !r)) return '';
  const ms = (r: (typeof rows)[number]) => r!.gpuFrame?.median ?? r!.wallFrame.median;
  const base = rows[0]!;
  const body = table(
    ['configuration', 'GPU frame ms', 'extra ms', 'RMSE vs ray-traced', 'RMSE change'],
    rows.map((r) => [r!.config, f1(ms(r)), f1(ms(r) - ms(base)), f4(r!.rmse), r!.rmse === undefined || base.rmse === undefined ? '' : (r!.rmse - base.rmse).toFixed(4)]),
  );
  return `## What the defaults' additions cost

The defaults filter with the normal weight (\`blurNormalPower\` ${schema.blurNormalPower.value}) and draw a guard band
(\`guardBand\` ${schema.guardBand.value}); below, the same frame without either and without the band alone. The
room is one view, whose edges hold little: what the two buy inside buildings is in
[study.md](study.md) (the defaults piece by piece, per scene).

${body}

`;
}

export function performancePage(bench: BenchData): string {
  const size = mainSize(bench);
  const head = ['configuration', 'G-buffer', 'AO', 'filter', 'resampling', 'shading', 'GPU frame', 'RMSE'];
  const main = table(head, bench.rows.filter((r) => r.scene === 'room' && r.size === size).map((r) => benchLine(r, false)));
  const others = bench.rows.filter((r) => !(r.scene === 'room' && r.size === size));
  const rest = others.length ? `## The other scenes and sizes\n\n${table(['scene and size', ...head], others.map((r) => benchLine(r, true)))}\n\n` : '';
  const targets = table(['target (the room, ' + size + ')', 'value', 'limit', 'met'], bench.targets.map((t) => [t.name, t.value.toFixed(3), t.limit === null || !Number.isFinite(t.limit) ? '-' : `<= ${t.limit}`, t.limit === null || !Number.isFinite(t.limit) ? '-' : t.met ? 'yes' : 'no']));
  const references = Object.entries(bench.references).map(([k, v]) => `${k}: ${v.points} points x ${v.rays} rays, standard error ${v.standardError.toFixed(4)}`).join('; ');
  return `# Performance

<!-- Generated by scripts/docs.ts from docs/data/bench.json: edit the script, not this page. -->

${runLine('Bench run', bench.date, bench.machine, bench.renderer, bench.browser)} ${bench.rounds} rounds of ${Math.ceil(bench.frames / bench.rounds)} timed frames after ${bench.warmup} of warm-up per configuration.${bench.note ? ` ${bench.note}` : ''}

\`npm run bench\` (\`bench/run.ts\`) times every pass in headless Chromium with GPU timer queries
(\`EXT_disjoint_timer_query_webgl2\`), on the built-in room (and Sibenik, when ../shared/models
has it): alchemy-ao at N = 8, 16 and 32 with every filter and at half resolution, the two sample
spaces, the two kernel storages, a floor pass that does nothing but N depth reads (as a loop,
and unrolled), and the peers a user would pick instead (three.js GTAOPass, SAOPass and
SSAOPass, N8AO at its default and at 8 samples) in three's EffectComposer, at their own
defaults, on the same geometry and camera, beside alchemy-ao's own three.js pass in both its
modes (\`alchemy-ao/three multiply\` and \`indirect\`, [three.md](three.md)). Each AO image gets
its RMSE against the ray-traced truth (cosine AO bounded at r = 1), read as linear light after
three's OutputPass (N8AO's own gamma correction is off, as its README asks when a later pass
encodes: with it on, its AO was encoded twice and read too light). Every peer tuned against the
truth on held-out views: [comparison.md](comparison.md).

Every configuration of a size runs a few frames, then the next one, and the whole sequence
repeats: a stall of the machine lands on one round of every row rather than on all of one row's
frames. A row's median is the median of its rounds' medians; min and max are over every frame.

This machine renders WebGL with SwiftShader, on the CPU. There every full-screen pass carries a
fixed cost of several milliseconds and memory traffic dominates; on a GPU the numbers are far
smaller and the ratios between passes differ. The bench runs unchanged where a GPU is present
(the same command): compare runs only on the same machine.

## The room at ${size.replace('x', ' x ')}

GPU ms, median (min-max); RMSE against the ray-traced truth.

${main}

${defaultsCost(bench, size)}${rest}## Targets

Same-run ratios the project holds itself to:

${targets}

References: ${references}.

Regenerate: \`npm run bench\`, then \`npm run docs:generate -- --bench bench/out/bench.json\`.
`;
}

// ---- writing ----------------------------------------------------------------------------------

/** Replaces the text between `<!-- name:start -->` and `<!-- name:end -->` in `text`. */
export function replaceBlock(text: string, name: string, body: string): string {
  const start = `<!-- ${name}:start -->`;
  const end = `<!-- ${name}:end -->`;
  const a = text.indexOf(start);
  const b = text.indexOf(end);
  if (a < 0 || b < a) throw new Error(`no ${name} markers (<!-- ${name}:start --> ... <!-- ${name}:end -->)`);
  return `${text.slice(0, a + start.length)}\n${body}\n${text.slice(b)}`;
}

/** The bench's whole-frame ms per configuration on the room, for the comparison's time axis. */
function frameTimes(bench: BenchData): FrameTimes {
  const size = mainSize(bench);
  const ms = Object.fromEntries(bench.rows.filter((r) => r.scene === 'room' && r.size === size).map((r) => [r.config, r.gpuFrame?.median ?? r.wallFrame.median]));
  return { size, ms, line: runLine('bench run', bench.date, bench.machine, bench.renderer, bench.browser).replace(/\.$/, '') };
}

/** A peers run's side-by-side figures (docs/comparison-<scene>.png) from its images. */
function writeComparisonFigures(peers: PeersData, runDir: string): string[] {
  const written: string[] = [];
  for (const scene of FIGURE_SCENES) {
    const panels = figurePanels(peers, scene);
    if (!panels) continue;
    const file = join(repoRoot, 'docs', `comparison-${scene}.png`);
    writeFileSync(file, encodePng(sideBySide(panels.files.map((f) => decodePng(readFileSync(join(runDir, f)))))));
    written.push(file);
  }
  return written;
}

/** Every generated file's path and expected content, from docs/data/ and the schema. */
export function generated(): { file: string; content: string }[] {
  const study = JSON.parse(readFileSync(join(DATA, 'study.json'), 'utf8')) as StudyData;
  const bench = JSON.parse(readFileSync(join(DATA, 'bench.json'), 'utf8')) as BenchData;
  let readme = readFileSync(join(repoRoot, 'README.md'), 'utf8');
  readme = replaceBlock(readme, 'params', parametersSummary());
  readme = replaceBlock(readme, 'study', studyHeadline(study));
  readme = replaceBlock(readme, 'bench', benchHeadline(bench, existsSync(join(DATA, 'peers.json'))));
  let three = readFileSync(join(repoRoot, 'docs/three.md'), 'utf8');
  three = replaceBlock(three, 'three-settings', threeSettingsTable());
  three = replaceBlock(three, 'three-bench', threeBenchTable(bench));
  three = replaceBlock(three, 'three-quality', qualityModesTable(study));
  const comparison: { file: string; content: string }[] = [];
  if (existsSync(join(DATA, 'peers.json'))) {
    const peers = JSON.parse(readFileSync(join(DATA, 'peers.json'), 'utf8')) as PeersData;
    const times = frameTimes(bench);
    const figures = FIGURE_SCENES.map((scene) => `comparison-${scene}.png`).filter((f) => existsSync(join(repoRoot, 'docs', f)));
    comparison.push(
      { file: 'docs/comparison.md', content: comparisonPage(peers, times, runLine('Peers run', peers.date, peers.machine, peers.renderer, peers.browser), figures) },
      { file: 'docs/comparison-pareto.svg', content: paretoSvg(peers, times) },
    );
  }
  const temporal: { file: string; content: string }[] = [];
  if (existsSync(join(DATA, 'temporal.json'))) {
    const data = JSON.parse(readFileSync(join(DATA, 'temporal.json'), 'utf8')) as TemporalData;
    readme = replaceBlock(readme, 'temporal', temporalHeadline(data));
    const size = mainSize(bench);
    const benchFrame = (config: string) => {
      const row = bench.rows.find((r) => r.scene === 'room' && r.size === size && r.config === config);
      return row ? (row.gpuFrame ?? row.wallFrame).median : undefined;
    };
    temporal.push({ file: 'docs/temporal.md', content: temporalPage(data, runLine('Temporal study run', data.date, data.machine, data.renderer, data.browser), benchFrame) });
  }
  return [
    ...comparison,
    ...temporal,
    { file: 'docs/three.md', content: three },
    { file: 'README.md', content: readme },
    { file: 'docs/parameters.md', content: `# Parameters\n\n<!-- Generated by scripts/docs.ts from src/params.ts: edit the schema, not this page. -->\n\nEvery setting of the schema (\`src/params.ts\`): its default, its range and what it does. A\nsetting outside its range is refused with a RangeError that names it. Lengths in scene units\nhave no upper bound: scenes come in any unit.\n\n${parametersTable()}\n` },
    { file: 'docs/study.md', content: studyPage(study, existsSync(join(DATA, 'raytraced.json')) ? (JSON.parse(readFileSync(join(DATA, 'raytraced.json'), 'utf8')) as RaytracedData) : undefined) },
    { file: 'docs/performance.md', content: performancePage(bench) },
    { file: 'src/tuned-presets.ts', content: tunedPresetsSource(study) },
  ];
}

if (process.argv[1] === fileURLToPath(import.meta.url)) {
  const { option } = parseArgs();
  const studyRun = option('study');
  const benchRun = option('bench');
  if (studyRun) {
    const trimmed = trimStudy(studyRun);
    writeFileSync(join(DATA, 'study.json'), `${JSON.stringify(trimmed, null, 1)}\n`);
    for (const file of writeWorstViews(trimmed, dirname(studyRun))) console.log(`wrote ${file}`);
  }
  if (benchRun) writeFileSync(join(DATA, 'bench.json'), `${JSON.stringify(trimBench(benchRun, option('bench-note')), null, 1)}\n`);
  const peersRun = option('peers');
  if (peersRun) {
    const peers = JSON.parse(readFileSync(peersRun, 'utf8')) as PeersData;
    writeFileSync(join(DATA, 'peers.json'), `${JSON.stringify(peers, null, 1)}\n`);
    // A run that re-scored alchemy-ao alone (--ours --merge) has no peers' images: the figures stay the peers' run's.
    if (peers.oursRun) console.log('peers: alchemy-ao re-scored beside an earlier run; docs/comparison-*.png kept (a full study:peers run redraws them)');
    else for (const file of writeComparisonFigures(peers, dirname(peersRun))) console.log(`wrote ${file}`);
  }
  const raytracedRun = option('raytraced');
  if (raytracedRun) writeFileSync(join(DATA, 'raytraced.json'), `${JSON.stringify(JSON.parse(readFileSync(raytracedRun, 'utf8')), null, 1)}\n`);
  const temporalRun = option('temporal');
  if (temporalRun) writeFileSync(join(DATA, 'temporal.json'), `${JSON.stringify(JSON.parse(readFileSync(temporalRun, 'utf8')), null, 1)}\n`);
  if (!existsSync(join(DATA, 'study.json')) || !existsSync(join(DATA, 'bench.json'))) throw new Error('docs/data/ needs study.json and bench.json: pass --study and --bench once');
  for (const { file, content } of generated()) writeFileSync(join(repoRoot, file), content);
  console.log('wrote README.md (generated blocks), docs/three.md (generated blocks), docs/comparison.md (with a peers run), docs/temporal.md (with a temporal run), docs/parameters.md, docs/study.md, docs/performance.md, src/tuned-presets.ts');
}
