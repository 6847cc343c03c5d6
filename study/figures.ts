/**
 * The study's figures (docs/study-<scene>.png), from a finished `npm run study` (its study/out/): for a few
 * scenes, a row of the ray-traced truth, the default (GTAO), Alchemy, Crytek, and the default's
 * difference image (|truth - result| x 4), in the manner of the thesis' figures 4.14-4.21.
 *
 *   npm run study:figures [-- --out study/out]   writes docs/study-<scene>.png
 */
import { existsSync, readFileSync, writeFileSync } from 'node:fs';
import { join, resolve } from 'node:path';
import { decodePng, encodePng, sideBySide } from '../harness/png.js';
import { parseArgs } from '../harness/args.js';
import { repoRoot } from '../harness/paths.js';
import type { StudyCell } from './report.js';

const outDir = resolve(parseArgs().option('out') ?? join(repoRoot, 'study/out'));
const study = JSON.parse(readFileSync(join(outDir, 'study.json'), 'utf8')) as { cells: StudyCell[] };

const load = (file: string) => decodePng(readFileSync(join(outDir, file)));
let written = 0;
for (const scene of ['sponza', 'sibenik', 'dragon', 'room']) {
  const cell = (label: string) => study.cells.find((c) => c.scene === scene && c.camera === 0 && c.study === 'techniques' && c.label === label);
  const gtao = cell('gtao');
  const alchemy = cell('alchemy');
  const crytek = cell('crytek');
  if (!gtao || !alchemy || !crytek || !existsSync(join(outDir, gtao.truth))) continue;
  const file = join(repoRoot, 'docs', `study-${scene}.png`);
  writeFileSync(file, encodePng(sideBySide([load(gtao.truth), load(gtao.image), load(alchemy.image), load(crytek.image), load(gtao.diff)])));
  console.log(`wrote ${file}`);
  written++;
}
if (written === 0) throw new Error(`no scene with techniques cells in ${outDir}/study.json: run npm run study first`);
