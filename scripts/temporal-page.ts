/**
 * docs/temporal.md and the README's temporal line, from a study:temporal run (docs/data/temporal.json)
 * and, where the bench timed accumulation, the bench's rows. Pure functions of the data, so
 * tests/unit/docs.test.ts can hold the page to its run.
 */
import { schema, TECHNIQUES, type Technique } from '../src/params.js';
import { techniqueTitle } from '../src/techniques/names.js';
import { classOf, SCENE_CLASSES, type SceneClass } from '../harness/tuning.js';
import type { CostRow, FlickerRow, MovingRow, StillRow } from '../study/temporal.js';

export interface TemporalData {
  date: string;
  quick: boolean;
  size: { width: number; height: number };
  rays: number;
  pathFrames: number;
  renderer: string;
  browser?: string;
  machine?: { cpus?: number; cpuModel?: string; memoryGiB?: number; node?: string };
  seconds: number;
  configs: { label: string; patch: Record<string, unknown> }[];
  flicker: FlickerRow[];
  still: StillRow[];
  moving: MovingRow[];
  cost: CostRow[];
}

/** A bench frame time by configuration name (GPU ms, else wall ms), where the bench has one. */
export type BenchFrame = (config: string) => number | undefined;

const mean = (values: readonly number[]) => values.reduce((a, b) => a + b, 0) / Math.max(1, values.length);
const table = (head: readonly string[], rows: readonly (readonly string[])[]) => [`| ${head.join(' | ')} |`, `|${head.map(() => '---').join('|')}|`, ...rows.map((r) => `| ${r.join(' | ')} |`)].join('\n');
const f4 = (x: number) => x.toFixed(4);
const ratio = (x: number) => `${x.toFixed(2)}x`;

/** Mean flicker of a configuration over every scene and path (or one scene), creases dropped by the normal test, kept by depth alone, or kept and read per face (NaN where the run did not measure them). */
export function meanFlicker(data: TemporalData, label: string, scene?: string, creases: 'dropped' | 'depth' | 'faces' = 'dropped'): number {
  const of = (f: FlickerRow) => (creases === 'depth' ? (f.rmsCreases ?? NaN) : creases === 'faces' ? (f.rmsFaces ?? NaN) : f.rms);
  return mean(data.flicker.filter((f) => f.label === label && (!scene || f.scene === scene)).map(of));
}

/** The scene classes of the still views (study/configurations.ts), each class's scenes. */
function classesOf(data: TemporalData): [SceneClass, string[]][] {
  const scenes = [...new Set(data.still.map((s) => s.scene))];
  return (Object.keys(SCENE_CLASSES) as SceneClass[]).map((c): [SceneClass, string[]] => [c, scenes.filter((scene) => classOf(scene) === c)]).filter(([, s]) => s.length > 0);
}

/** The mean still-camera error of one entry over the scenes. */
/** The techniques the run's still frames measured, the default first, then in TECHNIQUES' order. */
const studied = (data: TemporalData): Technique[] => [...TECHNIQUES].sort((a, b) => Number(b === schema.technique.value) - Number(a === schema.technique.value)).filter((technique) => data.still.some((s) => s.technique === technique));

function stillMean(data: TemporalData, technique: string, label: string, key: 'rmseReference' | 'rmseTruth'): number {
  return mean(data.still.filter((s) => s.technique === technique && s.label === label).map((s) => s[key]));
}

/** The accumulating configurations of study/temporal.ts, each beside the same without accumulation. */
const ACCUMULATED = [['temporal', 'defaults'], ['bitmask, temporal', 'bitmask']] as const;

export interface TemporalTarget {
  name: string;
  value: number;
  limit: number;
  met: boolean;
}

/** The four targets, each as measured. */
export function temporalTargets(data: TemporalData, bench?: BenchFrame): TemporalTarget[] {
  const out: TemporalTarget[] = [];
  /** A target as measured: met when the value is at most its limit; left out where the run did not measure it. */
  const target = (name: string, value: number, limit: number) => void (Number.isFinite(value) && out.push({ name, value, limit, met: value <= limit }));
  target('flicker with accumulation, against the defaults without (mean over scenes and paths)', meanFlicker(data, 'temporal') / meanFlicker(data, 'defaults'), 0.3);
  for (const technique of studied(data)) {
    const accumulated = stillMean(data, technique, 'N = 16, temporal, 8 frames', 'rmseReference');
    const n64 = stillMean(data, technique, 'N = 64, one frame', 'rmseReference');
    target(`${techniqueTitle(technique)}: RMSE against the 576-sample reference after 8 frames at N = 16, against one frame at N = 64`, accumulated / n64, 1);
  }
  // Creases kept: the taps matched by depth alone, as reprojection through depth sees them; and
  // the same points read per face, which does not charge a still jump across a crease as change.
  for (const [on, off] of ACCUMULATED) {
    for (const [creases, how] of [['depth', 'creases kept'], ['faces', 'creases kept, read per face']] as const) {
      target(`flicker with accumulation, ${how}: ${on} against ${off} (mean over scenes and paths)`, meanFlicker(data, on, undefined, creases) / meanFlicker(data, off, undefined, creases), 0.4);
    }
  }
  // Against the truth: 32 still frames against one, in the worst scene class.
  for (const technique of studied(data)) {
    const ratios = classesOf(data).map(([, scenes]) => {
      const of = (label: string) => mean(data.still.filter((s) => s.technique === technique && s.label === label && scenes.includes(s.scene)).map((s) => s.rmseTruth));
      return technique === 'raytraced' ? of('4 rays, temporal, 32 frames') / of('4 rays, one frame') : of('N = 16, temporal, 32 frames') / of('N = 16, one frame');
    });
    // The ray tracer's frames are unbiased estimates of the truth itself, so 32 of them must come far closer than one.
    target(`${techniqueTitle(technique)}: RMSE against the ray-traced truth after 32 still frames, against one frame (worst scene class)`, Math.max(...ratios), technique === 'raytraced' ? 0.35 : 0.85);
  }
  const moving = (label: string) => data.moving.find((m) => m.label === label)?.rmse ?? NaN;
  for (const [on, off] of ACCUMULATED) target(`moving object: RMSE against the per-frame truth, ${on} against ${off}`, moving(on) / moving(off), 1.05);
  const costOf = (label: string) => mean(data.cost.filter((c) => c.label === label).map((c) => c.ms));
  target('GPU frame time with accumulation against without (study views, mean)', costOf('temporal') / costOf('defaults'), 1.15);
  const benchWith = bench?.('gtao N=16 bilateral, temporal');
  const benchWithout = bench?.('gtao N=16 bilateral');
  if (benchWith && benchWithout) target('frame time with accumulation against without (bench, room 1280 x 720)', benchWith / benchWithout, 1.15);
  return out;
}

/** The README's temporal table: flicker and frame time of the defaults and the same with accumulation, and one line. */
export function temporalHeadline(data: TemporalData): string {
  const costOf = (label: string) => mean(data.cost.filter((c) => c.label === label).map((c) => c.ms));
  const base = meanFlicker(data, 'defaults');
  const rows = data.configs.filter((c) => c.patch.technique === undefined).map((c) => [c.label, f4(meanFlicker(data, c.label)), ratio(meanFlicker(data, c.label) / base), ratio(costOf(c.label) / costOf('defaults'))]);
  const moving = data.moving.find((m) => m.label === 'temporal');
  const still = data.moving.find((m) => m.label === 'defaults');
  const movingLine = moving && still ? ` With an object moving through the room, the error against each frame's ray-traced truth is ${ratio(moving.rmse / still.rmse)} that without.` : '';
  return `${table(['configuration', 'flicker (RMS change a frame)', 'against the defaults', 'GPU time against the defaults'], rows)}\n\nFlicker: the change of obscurance at fixed surface points between consecutive frames along slow camera paths through the study's static scenes (every change is error). Temporal accumulation (\`temporal: true\`) is off by default.${movingLine} Method, convergence and cost: [docs/temporal.md](docs/temporal.md).`;
}

/** What the trail column says: whether a history outlived its surface there. */
function trailLine(data: TemporalData): string {
  const on = data.moving.find((m) => m.label === 'temporal');
  const off = data.moving.find((m) => m.label === 'defaults');
  if (!on || !off) return '';
  const trail = on.trailRmse <= off.trailRmse ? 'no higher than without: the history the mover leaves behind is rejected or clamped before it shows' : 'higher than without: part of the history the mover leaves behind survives the rejection and the clamp';
  return `On the trail, with accumulation the error is ${ratio(on.trailRmse / off.trailRmse)} that without, ${trail}; over the whole frame it is ${ratio(on.rmse / off.rmse)}.`;
}

/** What the creases-kept columns say: how much of the flicker beside creases accumulation removes, read both ways. */
function creasesLine(data: TemporalData): string {
  const of = (label: string, creases: 'depth' | 'faces') => meanFlicker(data, label, undefined, creases) / meanFlicker(data, 'defaults', undefined, creases);
  const depth = of('temporal', 'depth');
  const faces = of('temporal', 'faces');
  if (!Number.isFinite(depth) || !Number.isFinite(faces)) return '';
  const half = of('half resolution, temporal', 'depth');
  const halfLine = Number.isFinite(half) ? ` At half resolution, whose depth-aware upsample softens the jump, accumulation leaves ${ratio(half)} by depth alone.` : '';
  return `\nWith the points beside creases kept, accumulation leaves ${ratio(depth)} of the defaults' flicker read by depth alone and ${ratio(faces)} read per face: most of what the depth-alone reading charges there is the still jump between the faces' obscurance, blended by the sub-pixel shift, which accumulation does not change.${halfLine}\n`;
}

/** docs/temporal.md. */
export function temporalPage(data: TemporalData, runLine: string, bench?: BenchFrame): string {
  const labels = data.configs.map((c) => c.label);
  const scenes = [...new Set(data.flicker.map((f) => f.scene))];
  const paths = [...new Set(data.flicker.map((f) => f.path))];
  const base = meanFlicker(data, 'defaults');
  const baseKept = meanFlicker(data, 'defaults', undefined, 'depth');
  const baseFaces = meanFlicker(data, 'defaults', undefined, 'faces');
  const measuredKept = Number.isFinite(baseKept) && Number.isFinite(baseFaces);
  const flickerTable = table(
    ['configuration', ...paths, 'mean', 'against the defaults', ...(measuredKept ? ['creases kept', 'against the defaults', 'creases kept, per face', 'against the defaults'] : []), ...scenes],
    labels.map((label) => {
      const byPath = paths.map((path) => mean(data.flicker.filter((f) => f.label === label && f.path === path).map((f) => f.rms)));
      const all = meanFlicker(data, label);
      const kept = meanFlicker(data, label, undefined, 'depth');
      const faces = meanFlicker(data, label, undefined, 'faces');
      return [label, ...byPath.map(f4), f4(all), ratio(all / base), ...(measuredKept ? [f4(kept), ratio(kept / baseKept), f4(faces), ratio(faces / baseFaces)] : []), ...scenes.map((scene) => f4(meanFlicker(data, label, scene)))];
    }),
  );
  const stillTable = table(
    ['technique', 'entry', 'RMSE against the thesis reference', 'RMSE against the ray-traced truth'],
    studied(data).flatMap((technique) =>
      [...new Set(data.still.filter((s) => s.technique === technique).map((s) => s.label))].map((label) => [techniqueTitle(technique), label, f4(stillMean(data, technique, label, 'rmseReference')), f4(stillMean(data, technique, label, 'rmseTruth'))]),
    ),
  );
  const movingTable = table(
    ['configuration', 'RMSE against each frame\'s truth', 'on the trail', 'trail pixels'],
    data.moving.map((m) => [m.label, f4(m.rmse), f4(m.trailRmse), String(m.trailPixels)]),
  );
  const costLabels = [...new Set(data.cost.map((c) => c.label))];
  const costTable = table(
    ['configuration', 'GPU ms a frame (mean over the views)', 'temporal pass', 'against the defaults'],
    costLabels.map((label) => {
      const rows = data.cost.filter((c) => c.label === label);
      const ms = mean(rows.map((c) => c.ms));
      return [label, ms.toFixed(1), mean(rows.map((c) => c.passes.temporal ?? 0)).toFixed(1), ratio(ms / mean(data.cost.filter((c) => c.label === 'defaults').map((c) => c.ms)))];
    }),
  );
  const targets = temporalTargets(data, bench);
  const targetTable = table(['target', 'measured', 'limit', 'met'], targets.map((t) => [t.name, t.value.toFixed(2), t.limit.toFixed(2), t.met ? 'yes' : 'no']));
  return `# Temporal stability

<!-- Generated by scripts/docs.ts from docs/data/temporal.json (npm run study:temporal): edit the generator, not this page. -->

${runLine}

Ray-traced AO at a surface point does not depend on the camera; screen-space AO does, and a
fixed 4 x 4 noise tile dragged across moving surfaces shows as shimmer. In a static scene every
change of the obscurance at a surface point from one frame to the next is error, and
\`npm run study:temporal\` measures it.

## Method

- **Flicker.** From the first camera of each of the study's scenes, ${data.pathFrames} frames along
  each of three slow paths (\`cameraPath\` in \`src/scene/camera.ts\`: an orbit of 0.5 degrees a
  frame, a dolly of 0.5% of the distance a frame, a strafe of 0.4% of the distance a frame), at
  ${data.size.width} x ${data.size.height}. Each frame's points are carried back into the frame
  before through depth and both cameras; the earlier obscurance is read there with four bilinear
  taps, and the change counts only where all four taps saw the same surface (view z within 1%
  plus twice the local depth step, normals within 18 degrees). The number is the RMS change over
  every such point and frame pair (\`harness/flicker.ts\`, tested on hand-made frames in
  \`tests/unit/flicker.test.ts\`). The normal test also drops the points beside creases and
  edges; the *creases kept* columns match the taps by depth alone, as an app reprojecting
  through depth would, so those points count too, read with all four taps; *per face* counts the
  same points but reads each from the taps on its own face. A still image whose obscurance jumps
  across a crease reads as steady per face, while by depth alone the sub-pixel shift blends the
  jump into the reading and charges it as change (the unit test holds both). An accumulating configuration first rests at the path's start
  for 16 frames, as it would after the camera stood still.
- **Still camera.** On the same views, the error after one frame and after 8 and 32 frames of
  accumulation, against the thesis' reference (the same settings at 576 samples, 256 for GTAO,
  unfiltered: sampling error alone) and against the ray-traced truth (${data.rays} rays).
- **Moving object.** The room's mover (\`buildMover\`) slides along the back wall in front of a
  still camera at up to 8 cm a frame; each frame, at half the size above, is scored against a
  ray-traced truth traced for that frame's geometry, over the whole image and over its trail (where the mover was in the last
  6 frames and is no longer), where a history that outlived its surface shows.
- **Cost.** GPU milliseconds of all the frame's passes (timer queries), with and without.

## Targets

${targetTable}

## Flicker (RMS change between consecutive frames; lower is steadier)

${flickerTable}
${creasesLine(data)}
## Still camera: convergence

${stillTable}

Against the thesis' reference the filter's blur is most of the error of a filtered frame (the
reference is unfiltered), so one frame at N = 64 gains little on N = 16 for Alchemy; for GTAO the
longer march of N = 64 (16 steps a side against 4) finds occluders that no number of
4-step frames finds, since a horizon is a maximum, not a mean: an occluder a 4-step march lands
on in one frame out of four is found a quarter of the time, where a 16-step march finds it
always, so turning the steps from frame to frame converges to the 4-step march's expectation,
not to the 16-step answer (the study's slice layout sweep shows the same on one frame: eight
slices of 4 steps score as two of 4, two of 16 far better). For GTAO and Alchemy, accumulation
changes little against the ray-traced truth: its gain is steadiness, not bias.

The visibility bitmask's occlusion is a union too, of the sectors its samples mark, but a union
can be grown where a maximum of frames cannot be averaged: in a still view the pipeline keeps the
slices' angles and the sector grid, moves only the steps, and ORs each frame's masks into the
last frame's (\`shaders/bitmask.frag.glsl\`), so its frames converge on the dense march of those
slices: after 8 frames it comes close to one frame of N = 64 against the 576-sample reference
(the targets above), and against the truth it gains what the longer march gains. Where a dense march errs dark (the
objects, whose thin parts a slab of the default thickness fills behind their silhouettes: N = 64
in one frame errs there too), 32 frames err as it does. When the camera moves again the
masks start afresh, and the frames that follow are lighter than the refined history, which the
flicker table above counts against the bitmask with accumulation.

## Moving object

${movingTable}

${trailLine(data)}

## Cost

${costTable}

The price is the G-buffer's fourth target (the motion vector: for a static object one matrix per
fragment, for one that moved a matrix per vertex and one more varying) and the temporal pass (about a dozen reads a pixel: the motion vector, four history texels, five
raw estimates, the normal and the filtered value). The pass is per pixel and does not grow with N
or the radius, while the AO pass's cost does; on SwiftShader, where every texture read costs CPU
time, it weighs more against the AO pass than a GPU's texture caches make it. The study's views
are small and many of their scenes heavy, so the G-buffer's vertex work dominates their frames;
the bench's room at 1280 x 720 is fragment-bound, and there both additions show in full (the
targets above). Not done yet: a frame in which no object moved could skip the motion target and
reproject through depth alone, as the AO-only mode does.

## How it works

\`temporal: true\` turns each frame's sampling pattern by the R2 sequence (the kernel's rotation
for Alchemy and Crytek; the slice and step strata for GTAO), and blends the filtered obscurance
with last frame's, carried to this frame by the G-buffer's motion vectors (the camera's motion and
each object's: \`GpuScene.model\` as last drawn, or \`previousModel\` where the app sets it). A
history texel is kept only where its view z and world normal match the surface's, and is clamped
to the range of this frame's raw obscurance around the pixel, which removes what no surface here
can hold (a mover's trail). The blend is a running mean over the first 1 / alpha frames and
exponential after (\`temporalBlend\`). It restarts on a resize, a change of any AO or filter
setting, and \`pipeline.resetHistory()\` (a camera cut); at half resolution it accumulates the
upsampled obscurance at full size. The AO-only mode and the three.js pass take the camera's view
matrix and reproject through depth (no per-object motion there: the clamp handles a mover).
Shader: \`shaders/temporal.frag.glsl\`; tests: \`tests/browser/temporal.test.ts\`.
`;
}
