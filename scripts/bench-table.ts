/**
 * The README's performance tables from one bench run (npm run bench:table [-- bench/out/bench.json]):
 * the room at 1280x720 in full, the other scene and size for the default configurations, and
 * the targets. Printed as Markdown, so the README quotes a run rather than hand-copied numbers.
 */
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { repoRoot } from '../tools/paths.js';
// Types only: the import is erased, so bench.ts does not run.
import type { Row, Stat } from './bench.js';

const file = process.argv[2] ?? join(repoRoot, 'bench/out/bench.json');
const report = JSON.parse(readFileSync(file, 'utf8')) as { date: string; renderer: string; browser: string; frames: number; warmup: number; rows: Row[]; targets: { name: string; value: number; limit: number | null; met: boolean }[]; references: Record<string, { points: number; rays: number; standardError: number }> };

const ms = (s?: Stat) => (s ? `${s.median.toFixed(1)} (${s.min.toFixed(1)}-${s.max.toFixed(1)})` : '');
const one = (s?: Stat) => (s ? s.median.toFixed(1) : '');
const resampling = (r: Row) => (r.passes.downsample && r.passes.upsample ? (r.passes.downsample.median + r.passes.upsample.median).toFixed(1) : '');
const line = (r: Row, withScene: boolean) => {
  const floor = Object.entries(r.passes).find(([k]) => k.startsWith('floor'))?.[1];
  const ao = r.passes.alchemy ?? floor;
  const filter = r.filter && r.filter !== 'none' ? one(r.passes[r.filter]) : '';
  return `| ${withScene ? `${r.scene} ${r.size} | ` : ''}${r.config} | ${one(r.passes.gbuffer)} | ${ms(ao)} | ${filter} | ${resampling(r)} | ${one(r.passes.shading)} | ${ms(r.gpuFrame)} | ${r.rmse !== undefined ? r.rmse.toFixed(4) : ''} |`;
};
console.log(`Run of ${report.date}, ${report.frames} timed frames after ${report.warmup} of warm-up; renderer: ${report.renderer}; ${report.browser}\n`);
console.log('| configuration | G-buffer | AO | filter | resampling | shading | GPU frame | RMSE |\n|---|---|---|---|---|---|---|---|');
const main = report.rows.filter((r) => r.scene === 'room' && r.size === '1280x720');
for (const r of main) if (!r.config.includes('kernel in uniforms') && !/N=(8|32) (bilateral2d|gaussian|box)$/.test(r.config)) console.log(line(r, false));
console.log('\n| scene and size | configuration | G-buffer | AO | filter | resampling | shading | GPU frame | RMSE |\n|---|---|---|---|---|---|---|---|---|');
const keep = ['floor: 16 depth fetches', 'alchemy N=16 bilateral', 'alchemy N=16 bilateral, half resolution', 'N8AO default', 'three GTAOPass'];
for (const r of report.rows.filter((x) => !(x.scene === 'room' && x.size === '1280x720') && keep.includes(x.config))) console.log(line(r, true));
console.log('\n| target (room, 1280x720) | value | limit | met |\n|---|---|---|---|');
for (const t of report.targets) console.log(`| ${t.name} | ${t.value.toFixed(3)} | ${t.limit === null ? '-' : `<= ${t.limit}`} | ${t.limit === null ? '-' : t.met ? 'yes' : 'no'} |`);
console.log('\nReferences:', Object.entries(report.references).map(([k, v]) => `${k}: ${v.points} points x ${v.rays} rays, standard error ${v.standardError.toFixed(4)}`).join('; '));
