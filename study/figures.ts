/**
 * The README's study figures, from a finished `npm run study` (its study/out/): for a few
 * scenes, a row of the ray-traced truth, the default configuration, Crytek, and the default's
 * difference image (|truth - result| x 4), in the manner of the thesis' figures 4.14-4.21.
 *
 *   npm run study:figures [-- --out study/out]   writes docs/study-<scene>.png
 */
import { existsSync, readFileSync, writeFileSync } from 'node:fs';
import { join, resolve } from 'node:path';
import { decodePng, encodePng, type Image } from '../tools/demo-page.js';
import { repoRoot } from '../tools/paths.js';
import type { StudyCell } from './report.js';

const args = process.argv.slice(2);
const i = args.indexOf('--out');
const outDir = resolve(i >= 0 ? args[i + 1]! : join(repoRoot, 'study/out'));
const study = JSON.parse(readFileSync(join(outDir, 'study.json'), 'utf8')) as { cells: StudyCell[] };

/** Images side by side with a 4-pixel dark gutter. */
function row(images: Image[]): Image {
  const gutter = 4;
  const height = Math.max(...images.map((m) => m.height));
  const width = images.reduce((sum, m) => sum + m.width, 0) + gutter * (images.length - 1);
  const data = new Uint8Array(width * height * 4);
  for (let p = 0; p < width * height; p++) data.set([24, 24, 28, 255], p * 4);
  let x0 = 0;
  for (const image of images) {
    for (let y = 0; y < image.height; y++) data.set(image.data.subarray(y * image.width * 4, (y + 1) * image.width * 4), (y * width + x0) * 4);
    x0 += image.width + gutter;
  }
  return { width, height, data };
}

const load = (file: string) => decodePng(readFileSync(join(outDir, file)));
let written = 0;
for (const scene of ['sponza', 'sibenik', 'dragon', 'room']) {
  const cell = (label: string) => study.cells.find((c) => c.scene === scene && c.camera === 0 && c.study === 'techniques' && c.label === label);
  const alchemy = cell('alchemy');
  const crytek = cell('crytek');
  if (!alchemy || !crytek || !existsSync(join(outDir, alchemy.truth))) continue;
  const file = join(repoRoot, 'docs', `study-${scene}.png`);
  writeFileSync(file, encodePng(row([load(alchemy.truth), load(alchemy.image), load(crytek.image), load(alchemy.diff)])));
  console.log(`wrote ${file}`);
  written++;
}
if (written === 0) throw new Error(`no scene with techniques cells in ${outDir}/study.json: run npm run study first`);
