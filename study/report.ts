/**
 * The study's report: one HTML page a person opens in a browser (no network needed). Per study,
 * a table of every cell (RMSE against the ray-traced truth and against the 576-sample reference,
 * SSIM, GPU ms), image grids in the manner of the thesis' figures 4.14-4.21 (truth, result,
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
  rmseSampled: number;
  ssimTruth: number;
  ms: number;
  image: string;
  diff: string;
  truth: string;
  truthError: number;
}

const escape = (text: unknown) => String(text).replace(/[&<>"']/g, (c) => `&#${c.charCodeAt(0)};`);

export function writeReport(file: string, meta: Record<string, unknown>, cells: StudyCell[]): void {
  // chart.js exports no path to its UMD build: find the package, then the file beside its entry.
  const entry = createRequire(import.meta.url).resolve('chart.js');
  copyFileSync(join(dirname(entry), 'chart.umd.js'), join(dirname(file), 'chart.umd.js'));
  const studies = [...new Set(cells.map((c) => c.study))];
  const scenes = [...new Set(cells.map((c) => c.scene))];
  const table = (rows: StudyCell[]) => `<table><tr><th>scene</th><th>camera</th><th>configuration</th><th>RMSE vs ray-traced</th><th>RMSE vs 576 samples</th><th>SSIM vs ray-traced</th><th>AO + filter ms</th></tr>${rows
    .map((c) => `<tr><td>${escape(c.scene)}</td><td>${c.camera}</td><td>${escape(c.label)}</td><td>${c.rmseTruth.toFixed(4)}</td><td>${c.rmseSampled.toFixed(4)}</td><td>${c.ssimTruth.toFixed(4)}</td><td>${c.ms.toFixed(2)}</td></tr>`)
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
<p>RMSE = sqrt(sum (ref - res)^2 / n) over the foreground (SPEC section 6). Two references: obscurance ray-traced against the scene's triangles (cosine-weighted, rays bounded at r; its mean standard error is in each cell of study.json), and the same technique at 576 samples without a filter, as the thesis did.</p>
${studies.map((study) => `<h2>${escape(study)}</h2>${table(cells.filter((c) => c.study === study))}${grid(cells.filter((c) => c.study === study))}`).join('\n')}
<h2>Error against speed</h2>${charts.join('\n')}
</body></html>`;
  writeFileSync(file, html);
}
