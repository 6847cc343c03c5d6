/**
 * docs/comparison.md and its figures, from the last `npm run study:peers` run (docs/data/peers.json)
 * and the last bench run (docs/data/bench.json): every peer tuned against the ray-traced truth as
 * alchemy-ao's own auto-tune is, scored on the held-out views, beside frame time. scripts/docs.ts
 * calls this; tests/unit/docs.test.ts fails when the page is stale.
 */
import type { SceneClass } from './tuning.js';
import type { Peer } from './peer-names.js';

export interface PeersData {
  date: string;
  size: { width: number; height: number };
  rays: number;
  machine?: { cpus?: number; cpuModel?: string; memoryGiB?: number; node?: string };
  renderer: string;
  browser: string;
  radii: Record<string, number>;
  classes: Record<SceneClass, readonly string[]>;
  seconds: number;
  peers: {
    name: string;
    chosen: Record<string, number | string | boolean>;
    gridSize: number;
    onGridEdge: string[];
    trainingByClass: Partial<Record<SceneClass, number>>;
    defaultTrainingByClass: Partial<Record<SceneClass, number>>;
    heldOut: { scene: string; camera: number; rmseDefault: number; rmseTuned: number; image: string; truth: string }[];
  }[];
  ours: { name: string; scene: string; camera: number; rmse: number; image?: string }[];
  /** Where alchemy-ao's entries were re-scored after the peers' run (study:peers --ours --merge): that run's date. */
  oursRun?: { date: string; seconds: number };
}

/** What the page needs of the bench: whole-frame ms per configuration on the room at one size. */
export interface FrameTimes {
  size: string;
  /** Median GPU ms (wall ms where the GPU timer is absent) per bench configuration. */
  ms: Record<string, number>;
  line: string;
}

const CLASSES: SceneClass[] = ['interiors', 'rooms', 'objects'];
const mean = (values: readonly number[]) => values.reduce((a, b) => a + b, 0) / Math.max(1, values.length);
const f4 = (x: number | undefined) => (x === undefined || Number.isNaN(x) ? '' : x.toFixed(4));
const f1 = (x: number | undefined) => (x === undefined ? '' : x.toFixed(1));
const table = (head: readonly string[], rows: readonly (readonly string[])[]) => [`| ${head.join(' | ')} |`, `|${head.map(() => '---').join('|')}|`, ...rows.map((r) => `| ${r.join(' | ')} |`)].join('\n');

/**
 * The bench row whose frame time stands for each entry (peers at their defaults: tuning moves
 * radii, not sample counts), named from the bench's own list so a renamed row fails to compile.
 */
const BENCH_OF: Record<string, Peer> = {
  N8AO: 'N8AO default',
  'N8AO (8 samples)': 'N8AO 8 samples',
  'pmndrs SSAOEffect': 'pmndrs SSAOEffect',
  'three GTAOPass': 'three GTAOPass',
  'three SSAOPass': 'three SSAOPass',
  'three SAOPass': 'three SAOPass',
  // alchemy-ao's entries as the bench times them through its three pass; the tuned preset and
  // Alchemy have no time of their own there.
  'alchemy-ao (defaults: GTAO)': 'alchemy-ao/three multiply',
  'alchemy-ao (half resolution)': 'alchemy-ao/three half resolution',
  'alchemy-ao (N = 8)': 'alchemy-ao/three N=8',
  'alchemy-ao (bitmask at the defaults)': 'alchemy-ao/three bitmask',
  'alchemy-ao (ray-traced, 1 ray)': 'alchemy-ao/three raytraced 1 ray',
  'alchemy-ao (ray-traced, 4 rays)': 'alchemy-ao/three raytraced 4 rays',
};

interface Entry {
  name: string;
  kind: 'peer default' | 'peer tuned' | 'ours';
  /** Held-out RMSE per view. */
  views: { scene: string; rmse: number }[];
}

function entries(data: PeersData): Entry[] {
  const out: Entry[] = [];
  for (const p of data.peers) {
    out.push({ name: `${p.name} (its defaults)`, kind: 'peer default', views: p.heldOut.map((h) => ({ scene: h.scene, rmse: h.rmseDefault })) });
    out.push({ name: `${p.name} (tuned)`, kind: 'peer tuned', views: p.heldOut.map((h) => ({ scene: h.scene, rmse: h.rmseTuned })) });
  }
  for (const name of new Set(data.ours.map((o) => o.name))) out.push({ name, kind: 'ours', views: data.ours.filter((o) => o.name === name).map((o) => ({ scene: o.scene, rmse: o.rmse })) });
  return out;
}

const classMean = (data: PeersData, e: Entry, c: SceneClass) => {
  const values = e.views.filter((v) => data.classes[c].includes(v.scene)).map((v) => v.rmse);
  return values.length ? mean(values) : undefined;
};
const worstClass = (data: PeersData, e: Entry) => Math.max(...CLASSES.map((c) => classMean(data, e, c) ?? 0));
const baseName = (e: Entry) => e.name.replace(/ \((its defaults|tuned)\)$/, '');
const msOf = (times: FrameTimes, e: Entry) => times.ms[BENCH_OF[baseName(e)] ?? BENCH_OF[e.name] ?? ''];

/** The scatter of each class's held-out RMSE against frame ms, one panel per class, as SVG text. */
export function paretoSvg(data: PeersData, times: FrameTimes): string {
  const all = entries(data).filter((e) => e.kind !== 'peer default' && msOf(times, e) !== undefined);
  const w = 300;
  const h = 220;
  const pad = { l: 46, r: 95, t: 24, b: 34 };
  const msValues = all.map((e) => msOf(times, e)!);
  const lo = Math.log10(Math.min(...msValues) / 1.3);
  const hi = Math.log10(Math.max(...msValues) * 1.3);
  const panels = CLASSES.map((c, k) => {
    const points = all.map((e) => ({ e, x: msOf(times, e)!, y: classMean(data, e, c) })).filter((p): p is { e: Entry; x: number; y: number } => p.y !== undefined);
    const yMax = Math.max(0.05, ...points.map((p) => p.y)) * 1.15;
    const px = (x: number) => pad.l + ((Math.log10(x) - lo) / (hi - lo)) * (w - pad.l - pad.r);
    const py = (y: number) => h - pad.b - (y / yMax) * (h - pad.t - pad.b);
    const ticks =
      [0, yMax / 2, yMax].map((y) => `<text x="${pad.l - 4}" y="${py(y) + 3}" text-anchor="end">${y.toFixed(2)}</text>`).join('') +
      [Math.min(...msValues), Math.max(...msValues)].map((x) => `<text x="${px(x).toFixed(1)}" y="${h - pad.b + 12}" text-anchor="middle">${x.toFixed(0)}</text>`).join('');
    const dots = points
      .map((p) => `<circle cx="${px(p.x).toFixed(1)}" cy="${py(p.y).toFixed(1)}" r="4" fill="${p.e.kind === 'ours' ? '#1565c0' : '#c62828'}"><title>${p.e.name}: ${p.y.toFixed(4)}, ${p.x.toFixed(0)} ms</title></circle><text x="${(px(p.x) + 6).toFixed(1)}" y="${(py(p.y) + 3).toFixed(1)}">${p.e.name.replace(/ \(tuned\)$/, '').replace(/^alchemy-ao \((.*)\)$/, '$1')}</text>`)
      .join('');
    return `<g transform="translate(${k * w},0)"><text x="${w / 2}" y="14" text-anchor="middle" font-weight="bold">${c}</text><line x1="${pad.l}" y1="${h - pad.b}" x2="${w - pad.r}" y2="${h - pad.b}" stroke="#888"/><line x1="${pad.l}" y1="${pad.t}" x2="${pad.l}" y2="${h - pad.b}" stroke="#888"/>${ticks}<text x="${w / 2}" y="${h - 8}" text-anchor="middle">frame ms (log scale); held-out RMSE of the class up</text>${dots}</g>`;
  }).join('');
  return `<svg xmlns="http://www.w3.org/2000/svg" width="${w * 3}" height="${h}" font-family="sans-serif" font-size="9"><rect width="100%" height="100%" fill="#fff"/>${panels}</svg>\n`;
}

/** The images of the comparison figures: per scene, the held-out view's truth, each tuned peer and alchemy-ao's defaults. */
export function figurePanels(data: PeersData, scene: string): { files: string[]; labels: string[] } | undefined {
  const held = data.peers.map((p) => p.heldOut.find((h) => h.scene === scene));
  const ours = data.ours.find((o) => o.scene === scene && o.image);
  if (held.some((h) => !h) || !ours) return undefined;
  return { files: [held[0]!.truth, ...held.map((h) => h!.image), ours.image!], labels: ['ray-traced truth', ...data.peers.map((p) => `${p.name} (tuned)`), 'alchemy-ao (defaults)'] };
}

/**
 * Quality per millisecond: for each tuned peer, alchemy-ao's fastest entry at equal or lower
 * worst-class held-out RMSE and the time ratio (the issue's target: at most 0.5). The bench
 * prints it with its own run's times.
 */
export function ratioTable(data: PeersData, times: FrameTimes): string {
  const list = entries(data);
  const ourEntries = list.filter((e) => e.kind === 'ours');
  const ratioRows = list
    .filter((e) => e.kind === 'peer tuned')
    .map((peer) => {
      const peerMs = msOf(times, peer);
      const matches = ourEntries.filter((o) => worstClass(data, o) <= worstClass(data, peer) && msOf(times, o) !== undefined);
      const fastest = matches.reduce<Entry | undefined>((a, b) => (!a || msOf(times, b)! < msOf(times, a)! ? b : a), undefined);
      const ratio = fastest && peerMs ? msOf(times, fastest)! / peerMs : undefined;
      return [baseName(peer), f4(worstClass(data, peer)), f1(peerMs), fastest ? fastest.name : 'none at equal or lower error', fastest ? f4(worstClass(data, fastest)) : '', fastest ? f1(msOf(times, fastest)) : '', ratio !== undefined ? ratio.toFixed(2) : '', ratio !== undefined ? (ratio <= 0.5 ? 'yes' : 'no') : 'no'];
    });
  return table(['peer (tuned)', 'worst class', 'frame ms', "alchemy-ao's fastest at equal or lower error", 'worst class', 'frame ms', 'time ratio', '<= 0.5'], ratioRows);
}

/** Where the time target is missed: the peers for which alchemy-ao's fastest entry at equal or lower error takes more than half the peer's time. */
function slower(data: PeersData, times: FrameTimes): string {
  const ours = entries(data).filter((e) => e.kind === 'ours' && msOf(times, e) !== undefined);
  const missed = entries(data)
    .filter((e) => e.kind === 'peer tuned' && msOf(times, e) !== undefined)
    .filter((peer) => {
      const matches = ours.filter((o) => worstClass(data, o) <= worstClass(data, peer));
      return matches.length === 0 || Math.min(...matches.map((o) => msOf(times, o)!)) > 0.5 * msOf(times, peer)!;
    });
  return missed.length ? `Where the time target is missed: for ${missed.map(baseName).join(', ')}, alchemy-ao's fastest entry at equal or lower worst-class error takes more than half the peer's frame time (the table above).\n\n` : '';
}

export const FIGURE_SCENES = ['sibenik', 'cornell_box', 'dragon'];

export function comparisonPage(data: PeersData, times: FrameTimes, runLine: string, figures: readonly string[]): string {
  const list = entries(data);
  const classRow = (e: Entry) => [e.name, ...CLASSES.map((c) => f4(classMean(data, e, c))), f4(worstClass(data, e)), f4(mean(e.views.map((v) => v.rmse)))];
  const scenes = [...new Set(list.flatMap((e) => e.views.map((v) => v.scene)))];
  const sceneRow = (e: Entry) => [e.name, ...scenes.map((s) => f4(e.views.find((v) => v.scene === s)?.rmse))];
  const chosen = table(
    ['peer', 'settings chosen (radius-like ones as multiples of r; SAO\'s scale of far / r, its intensity of 1 / r; SSAO\'s distances of r / far)', 'grid', 'worst class, training: defaults -> tuned'],
    data.peers.map((p) => [p.name, Object.entries(p.chosen).map(([k, v]) => `${k} ${v}`).join(', ') + (p.onGridEdge.length ? ` (at the grid's edge: ${p.onGridEdge.join(', ')})` : ''), String(p.gridSize), `${f4(Math.max(...Object.values(p.defaultTrainingByClass)))} -> ${f4(Math.max(...Object.values(p.trainingByClass)))}`]),
  );
  // Against the timed entries only: an entry without a time can neither dominate nor be dominated.
  const timedOurs = list.filter((e) => e.kind === 'ours' && msOf(times, e) !== undefined);
  const dominated = list
    .filter((e) => e.kind === 'peer tuned' && msOf(times, e) !== undefined)
    .filter((peer) => timedOurs.length > 0 && timedOurs.every((o) => msOf(times, peer)! < msOf(times, o)! && worstClass(data, peer) < worstClass(data, o)));
  return `# A fair comparison: every peer tuned against the truth

<!-- Generated by harness/comparison.ts from docs/data/peers.json and docs/data/bench.json: edit the script, not this page. -->

${runLine}${data.oursRun ? ` alchemy-ao's entries re-scored on ${data.oursRun.date.slice(0, 19).replace('T', ' ')} UTC, in the same harness on the same views (\`npm run study:peers -- --ours --merge\`), beside the peers' scores of that run.` : ''}

## Method

- **The truth.** The study's ray-traced AO: cosine-weighted visibility bounded at the scene's
  radius r, ${data.rays} rays per pixel, on the study's ${scenes.length} scenes at ${data.size.width} x ${data.size.height} (r per scene: ${Object.entries(data.radii).map(([s, r]) => `${s} ${r}`).join(', ')}).
- **The peers** (three.js GTAOPass, SAOPass and SSAOPass and N8AO, at its defaults and at its
  8-sample setting, in three's EffectComposer; pmndrs postprocessing's SSAOEffect in its own, after
  its NormalPass) run on the study's own meshes, through the study's own view and projection matrices, and show their
  AO alone (\`bench/peers.html\`, the bench's page). alchemy-ao's three.js pass runs through the
  same page, so both sides share the harness. Its ray-traced entries are not screen space: one
  frame of rays against the scene's own triangles (a BVH the page builds from the mesh it shows),
  which no peer reads; they stand here as what an app with a static scene can pick instead.
- **The tuning** is alchemy-ao's: each peer's own parameters span a grid around r (radius at
  0.5, 1 and 2 r, its other shape parameters around their defaults; \`study/peers.ts\`), and the
  setting whose worst scene class (interiors, rooms, objects) is lowest on the training views
  (the first two cameras of every scene) is chosen. Every score below is on the held-out views
  (the third camera), which no tuning saw. alchemy-ao's tuned preset came from its own study the
  same way (\`npm run study\`), at two radii rather than one, a harder test than the peers got.
- **Time** is the bench's whole frame on the built-in room at ${times.size.replace('x', ' x ')} (${times.line}): each
  peer at its defaults (the tuning changes radii and weights, not sample counts; N8AO's 8-sample
  setting is its cheaper point, tuned on its own), alchemy-ao as its three.js pass in the same
  composer.

## Held-out RMSE per scene class

Mean RMSE against the truth over each class's held-out views (lower is better); the worst class
is what the tuning minimised.

${table(['configuration', ...CLASSES, 'worst class', 'mean'], list.map(classRow))}

## Per scene (held out)

${table(['configuration', ...scenes], list.map(sceneRow))}

## What the tuning chose

${chosen}

## Quality per millisecond

![Held-out RMSE of each scene class against frame ms: alchemy-ao blue, tuned peers red](comparison-pareto.svg)

For each tuned peer, alchemy-ao's fastest entry at equal or lower worst-class held-out RMSE, and
the time ratio (the target: at most 0.5).

${ratioTable(data, times)}

${dominated.length ? `Peers that beat every alchemy-ao entry on both error and time: ${dominated.map(baseName).join(', ')}.` : 'No tuned peer has both a lower worst-class error and a lower frame time than every alchemy-ao entry.'}

${slower(data, times)}alchemy-ao is timed as its three.js pass in the same composer as the peers, at its defaults, at
half resolution, at N = 8, with the bitmask estimator and with the ray tracer at 1 and 4 rays; each peer at its defaults, and N8AO also at its 8-sample setting.

## The held-out views side by side

${figures.map((f) => `![${f.replace(/^comparison-(.*)\.png$/, '$1')}: truth, each tuned peer, alchemy-ao](${f})`).join('\n\n')}

Left to right: the ray-traced truth, ${data.peers.map((p) => `${p.name} tuned`).join(', ')}, alchemy-ao at its defaults.

Regenerate: \`npm run study:peers -- --out DIR\`, then \`npm run docs:generate -- --peers DIR/peers.json\`.
`;
}
