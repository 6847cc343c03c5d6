/**
 * The study's report: one HTML page a person opens in a browser (no network needed). Per study,
 * a table of every cell (RMSE against the ray-traced truth and against the 576-sample reference,
 * SSIM of the AO and of the shaded image, GPU ms), image grids in the manner of the thesis' figures 4.14-4.21 (truth, result,
 * difference x 4), and per scene an error-vs-milliseconds plot drawn with Chart.js (copied
 * beside the report). Every string from a cell is escaped.
 */
import { copyFileSync, writeFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { dirname, join } from 'node:path';

export interface StudyCell {
  scene: string;
  camera: number;
  study: string;
  label: string;
  params: Record<string, unknown>;
  rmseTruth: number;
  /** Against the truth weighed by the Alchemy falloff. */
  rmseFalloff: number;
  /** Final shaded image (sRGB) against the frame shaded with the truth as its AO. */
  rmseShaded: number;
  rmseSampled: number;
  ssimTruth: number;
  /** SSIM of the final shaded image's luma against the frame shaded with the truth. */
  ssimShaded: number;
  /** Against the truth over the pixels within a tenth of the image's height of its edge, where off-screen occluders count. */
  rmseEdge: number;
  /** AO and filter GPU ms: the sum of the passes' medians. */
  ms: number;
  /** The whole frame's GPU ms (G-buffer and shading too): the sum of every pass's median. */
  frameMs: number;
  /** Every pass's GPU ms over the timed frames: median, min and max. */
  passes: Record<string, { median: number; min: number; max: number }>;
  image: string;
  diff: string;
  truth: string;
  truthError: number;
}

const escape = (text: unknown) => String(text).replace(/[&<>"']/g, (c) => `&#${c.charCodeAt(0)};`);

export interface TuneResult {
  /** Keyed "technique/sampler": the settings chosen, their mean training RMSE and the defaults'. */
  tuned: Record<
    string,
    {
      technique: string;
      sampler: string;
      patch: Record<string, unknown>;
      trainingRmse: number;
      defaultTrainingRmse: number;
      /** Mean training RMSE per scene class (interiors, rooms, objects), every radius: the choice minimises the worst. */
      trainingByClass: Record<string, number>;
      defaultTrainingByClass: Record<string, number>;
      onGridEdge: string[];
    }
  >;
  /** Per held-out view, radius scale and tuned variant; image = the tuned obscurance there, truth = the truth's image. */
  heldOut: { scene: string; camera: number; scale: number; radius: number; technique: string; sampler: string; rmseDefault: number; rmseTuned: number; image: string; truth: string }[];
}

/** One configuration's means over the views it was scored on. */
export type SummaryRow = Pick<StudyCell, 'study' | 'label' | 'rmseTruth' | 'rmseFalloff' | 'rmseShaded' | 'rmseSampled' | 'ssimTruth' | 'ssimShaded' | 'ms'> & Partial<Pick<StudyCell, 'rmseEdge' | 'frameMs'>> & { views: number };

export function writeReport(file: string, meta: Record<string, unknown>, cells: StudyCell[], tune?: TuneResult, summary: SummaryRow[] = []): void {
  // chart.js exports no path to its UMD build: find the package, then the file beside its entry.
  const entry = createRequire(import.meta.url).resolve('chart.js');
  copyFileSync(join(dirname(entry), 'chart.umd.js'), join(dirname(file), 'chart.umd.js'));
  const studies = [...new Set(cells.map((c) => c.study))];
  const scenes = [...new Set(cells.map((c) => c.scene))];
  const table = (rows: StudyCell[]) => `<table><tr><th>scene</th><th>camera</th><th>configuration</th><th>RMSE vs ray-traced</th><th>RMSE vs ray-traced, Alchemy falloff</th><th>RMSE, shaded image</th><th>RMSE vs 576 samples</th><th>SSIM vs ray-traced</th><th>SSIM, shaded image</th><th>AO + filter ms</th><th>per pass, median (min-max)</th></tr>${rows
    .map((c) => `<tr><td>${escape(c.scene)}</td><td>${c.camera}</td><td>${escape(c.label)}</td><td>${c.rmseTruth.toFixed(4)}</td><td>${c.rmseFalloff.toFixed(4)}</td><td>${c.rmseShaded.toFixed(4)}</td><td>${c.rmseSampled.toFixed(4)}</td><td>${c.ssimTruth.toFixed(4)}</td><td>${c.ssimShaded.toFixed(4)}</td><td>${c.ms.toFixed(2)}</td><td>${escape(Object.entries(c.passes).map(([k, v]) => `${k} ${v.median.toFixed(1)} (${v.min.toFixed(1)}-${v.max.toFixed(1)})`).join(', '))}</td></tr>`)
    .join('')}</table>`;
  const grid = (rows: StudyCell[]) => `<div class="grid">${rows
    .filter((c) => c.camera === 0)
    .map((c) => `<figure><img src="${escape(c.truth)}"><img src="${escape(c.image)}"><img src="${escape(c.diff)}"><figcaption>${escape(c.scene)}: ${escape(c.label)} (truth, result, |difference| x 4)</figcaption></figure>`)
    .join('')}</div>`;
  const charts = scenes.map((scene, i) => {
    const data = studies.map((study) => ({ label: study, data: cells.filter((c) => c.scene === scene && c.study === study).map((c) => ({ x: c.ms, y: c.rmseTruth, label: c.label })) }));
    return `<h3>${escape(scene)}: error against the ray-traced truth vs GPU milliseconds</h3><canvas id="chart${i}" width="800" height="360"></canvas>
<script>new Chart(document.getElementById('chart${i}'), { type: 'scatter', data: { datasets: ${JSON.stringify(data).replace(/</g, '\\u003c')} },
  options: { responsive: false, scales: { x: { title: { display: true, text: 'AO + filter, GPU ms' } }, y: { title: { display: true, text: 'RMSE vs ray-traced' } } },
    plugins: { tooltip: { callbacks: { label: (c) => c.raw.label + ': ' + c.raw.y.toFixed(4) + ' at ' + c.raw.x.toFixed(2) + ' ms' } } } } });</script>`;
  });
  const html = `<!doctype html><html lang="en"><head><meta charset="utf-8"><title>alchemy-ao study</title><script src="chart.umd.js"></script>
<style>body{font:14px/1.4 system-ui,sans-serif;margin:24px;max-width:1200px}table{border-collapse:collapse;margin:8px 0 24px}td,th{border:1px solid #ccc;padding:3px 8px;text-align:right}td:nth-child(3),th:nth-child(3){text-align:left}
.grid{display:flex;flex-wrap:wrap;gap:12px}figure{margin:0}figure img{width:160px;image-rendering:pixelated;margin-right:2px}figcaption{font-size:12px}</style></head><body>
<h1>alchemy-ao: the comparative study</h1>
<p>${escape(JSON.stringify(meta))}</p>
<p>RMSE = sqrt(sum (ref - res)^2 / n) over the foreground (Rouabeh 2018, §4.5). References: obscurance ray-traced against the scene's triangles (cosine-weighted, rays bounded at r; its mean standard error is in each cell of study.json); the same weighed by the Alchemy falloff rho(t) = u t / max(u, t)^2, u = r / 10; the final shaded image (sRGB, all three channels) against the frame shaded with the ray-traced AO; and the same technique at 576 samples without a filter, as the thesis did. Radii, in scene units: ${escape(JSON.stringify(meta.radii ?? {}))}.</p>
<h2>Summary: means over the studies' views (camera 0 of each scene)</h2>
<table><tr><th>study</th><th>views</th><th>configuration</th><th>RMSE vs ray-traced</th><th>vs falloff truth</th><th>shaded image</th><th>vs 576 samples</th><th>SSIM</th><th>SSIM, shaded</th><th>AO + filter ms</th></tr>${summary
    .map((r) => `<tr><td>${escape(r.study)}</td><td>${r.views}</td><td>${escape(r.label)}</td><td>${r.rmseTruth.toFixed(4)}</td><td>${r.rmseFalloff.toFixed(4)}</td><td>${r.rmseShaded.toFixed(4)}</td><td>${r.rmseSampled.toFixed(4)}</td><td>${r.ssimTruth.toFixed(3)}</td><td>${r.ssimShaded.toFixed(3)}</td><td>${r.ms.toFixed(1)}</td></tr>`)
    .join('')}</table>
${studies.map((study) => `<h2>${escape(study)}</h2>${table(cells.filter((c) => c.study === study))}${grid(cells.filter((c) => c.study === study))}`).join('\n')}
${tune ? tuneSection(tune) : ''}
<h2>Error against speed</h2>${charts.join('\n')}
</body></html>`;
  writeFileSync(file, html);
}

/** The auto-tune: what it chose per technique and sampler, its training error, and the held-out views' errors with the defaults and with it. */
function tuneSection({ tuned, heldOut }: TuneResult): string {
  const mean = (values: number[]) => values.reduce((a, b) => a + b, 0) / Math.max(1, values.length);
  const rows = Object.values(tuned)
    .map((t) => {
      const held = heldOut.filter((h) => h.technique === t.technique && h.sampler === t.sampler);
      const { technique: _t, sampler: _s, samples: _n, ...chosen } = t.patch;
      return `<tr><td>${escape(t.technique)}</td><td>${escape(t.sampler)}</td><td>${escape(JSON.stringify(chosen))}${t.onGridEdge.length ? ` (grid edge: ${escape(t.onGridEdge.join(', '))})` : ''}</td><td>${t.defaultTrainingRmse.toFixed(4)}</td><td>${t.trainingRmse.toFixed(4)}</td><td>${mean(held.map((h) => h.rmseDefault)).toFixed(4)}</td><td>${mean(held.map((h) => h.rmseTuned)).toFixed(4)}</td></tr>`;
    })
    .join('');
  const held = heldOut.map((h) => `<tr><td>${escape(h.scene)}</td><td>${h.camera}</td><td>${h.scale} (r = ${h.radius})</td><td>${escape(h.technique)}</td><td>${escape(h.sampler)}</td><td>${h.rmseDefault.toFixed(4)}</td><td>${h.rmseTuned.toFixed(4)}</td></tr>`).join('');
  return `<h2>Auto-tune against the ray-traced truth</h2>
<p>Grid search per technique and sampler (N = 16, default filter, parameters relative to r) for the lowest worst-class RMSE (the mean over a scene class's training views, every camera but the last of each scene, at every radius scale), then scored on the held-out views at the same radii. A parameter at the edge of its grid is marked: the optimum may lie beyond it.</p>
<table><tr><th>technique</th><th>sampler</th><th>chosen</th><th>training RMSE, defaults</th><th>training RMSE, tuned</th><th>held-out RMSE, defaults</th><th>held-out RMSE, tuned</th></tr>${rows}</table>
<table><tr><th>scene</th><th>held-out camera</th><th>radius scale</th><th>technique</th><th>sampler</th><th>RMSE, defaults</th><th>RMSE, tuned</th></tr>${held}</table>`;
}
