/**
 * The README's figures, rendered headless from the demo (npm run figures): each figure is a row
 * of demo views at the same camera, written to docs/. Rerun after a change to the image.
 */
import { mkdirSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { encodePng, openDemo, type Image } from '../tools/demo-page.js';
import { launchBrowser, startDemoServer } from '../tools/harness.js';
import { repoRoot } from '../tools/paths.js';

interface Figure {
  file: string;
  size: { width: number; height: number };
  panels: Record<string, string | number>[];
}

const AO = { debugView: 'aoBlurred' };
const RAW = { debugView: 'aoRaw', filter: 'none' };

const FIGURES: Figure[] = [
  { file: 'room.png', size: { width: 480, height: 360 }, panels: [{}, AO] },
  // The study's axes, one row each, at the room's default camera.
  { file: 'techniques.png', size: { width: 320, height: 240 }, panels: [AO, { ...AO, technique: 'crytek' }, { ...AO, technique: 'crytek', radius: 0.1, crytekPower: 3 }] },
  { file: 'samplers.png', size: { width: 240, height: 180 }, panels: ['random', 'uniform', 'stratified', 'cosine', 'hammersley'].map((sampler) => ({ ...RAW, sampler })) },
  { file: 'filters.png', size: { width: 240, height: 180 }, panels: ['none', 'bilateral2d', 'bilateral', 'gaussian', 'box'].map((filter) => ({ ...AO, filter })) },
];

/** Places images side by side with a 4-pixel dark gutter. */
function row(images: Image[]): Image {
  const gutter = 4;
  const height = Math.max(...images.map((i) => i.height));
  const width = images.reduce((w, i) => w + i.width, 0) + gutter * (images.length - 1);
  const data = new Uint8Array(width * height * 4).fill(0);
  for (let p = 3; p < data.length; p += 4) data[p] = 255;
  let x0 = 0;
  for (const image of images) {
    for (let y = 0; y < image.height; y++) data.set(image.data.subarray(y * image.width * 4, (y + 1) * image.width * 4), (y * width + x0) * 4);
    x0 += image.width + gutter;
  }
  return { width, height, data };
}

const server = await startDemoServer();
const browser = await launchBrowser();
try {
  mkdirSync(join(repoRoot, 'docs'), { recursive: true });
  const only = process.argv[2];
  for (const figure of FIGURES.filter((f) => !only || f.file === only)) {
    const images: Image[] = [];
    for (const panel of figure.panels) {
      const demo = await openDemo(browser.browser, server.url, panel, figure.size);
      images.push(await demo.canvas());
      if (demo.problems.errors.length) throw new Error(demo.problems.errors.join('\n'));
      await demo.close();
    }
    writeFileSync(join(repoRoot, 'docs', figure.file), encodePng(row(images)));
    console.log(`wrote docs/${figure.file}`);
  }
} finally {
  await browser.close();
  await server.close();
}
