/**
 * The README's figures, rendered headless from the demo (npm run figures): each figure is a row
 * of demo views at the same camera, written to docs/; docs/three-modes.png is a row of the
 * three.js example's views instead. Rerun after a change to the image.
 */
import { existsSync, mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { openDemo } from '../harness/demo-page.js';
import { decodePng, encodePng, sideBySide, type Image } from '../harness/png.js';
import { launchBrowser, openPage, startDemoServer, withoutKnownSceneNoise } from '../harness/browser.js';
import { repoRoot, sharedModelsDir } from '../harness/paths.js';
import { base64ToBytes } from '../harness/in-page/encode.js';
import { writeTruthColour } from '../demo/truth-colour.js';
import { INSIDE_CAMERAS } from '../harness/scenes.js';
import { aoRadiusFor, boundingSphere } from '../src/scene/mesh.js';
import { parseObj } from '../src/scene/obj.js';
import { formatCamera } from '../src/url-state.js';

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
  { file: 'techniques.png', size: { width: 320, height: 240 }, panels: [AO, { ...AO, technique: 'alchemy' }, { ...AO, technique: 'crytek' }, { ...AO, technique: 'crytek', range: 0, radius: 0.1, crytekPower: 3 }] },
  // The kernel's samplers, on Alchemy (GTAO reads no kernel).
  { file: 'samplers.png', size: { width: 240, height: 180 }, panels: ['random', 'uniform', 'stratified', 'cosine', 'hammersley'].map((sampler) => ({ ...RAW, technique: 'alchemy', sampler })) },
  { file: 'filters.png', size: { width: 240, height: 180 }, panels: ['none', 'bilateral2d', 'bilateral', 'gaussian', 'box'].map((filter) => ({ ...AO, filter })) },
];

// examples/three, a lit and shadowed room: AO over the whole frame, AO on indirect light only
// (the sunlit floor keeps its sunlight), and the obscurance itself.
const THREE_FIGURES = [{ file: 'three-modes.png', size: { width: 480, height: 270 }, queries: ['mode=multiply', 'mode=indirect', 'display=ao'] }];

// The page as a person first sees it (not the test mode): a desktop window and an upright phone.
const FIRST_VIEWS = [{ file: 'first-view-desktop.png', size: { width: 1280, height: 800 } }, { file: 'first-view-phone.png', size: { width: 390, height: 844 } }];

const shared = sharedModelsDir();
// Inside Sibenik (../shared/models beside the checkout), at the study's first interior camera:
// GTAO, one frame of the ray tracer at 4 rays, and 64 still frames of it (which converge to the truth).
const sibenik = shared && join(shared, 'sibenik', 'sibenik.obj');
if (sibenik && existsSync(sibenik)) {
  const mesh = parseObj({ obj: readFileSync(sibenik, 'utf8'), objFile: 'sibenik.obj', mtl: [] });
  const { center, radius } = boundingSphere(mesh.bounds);
  const spec = INSIDE_CAMERAS[0]!;
  const query = { obj: `/@fs${sibenik}`, camera: formatCamera({ target: center, distance: spec.distance! * radius, azimuth: spec.azimuth, elevation: spec.elevation, fovY: 50 }), radius: aoRadiusFor(mesh.bounds) };
  FIGURES.push({ file: 'raytraced.png', size: { width: 320, height: 240 }, panels: [{ ...query, ...AO }, { ...query, ...AO, technique: 'raytraced' }, { ...query, ...AO, technique: 'raytraced', temporal: 'true', frames: 64 }] });
}
const server = await startDemoServer(shared ? [shared] : []);
const browser = await launchBrowser();
try {
  mkdirSync(join(repoRoot, 'docs'), { recursive: true });
  const only = process.argv[2];
  for (const figure of FIGURES.filter((f) => !only || f.file === only)) {
    const images: Image[] = [];
    for (const panel of figure.panels) {
      const demo = await openDemo(browser.browser, server.url, panel, figure.size);
      images.push(await demo.canvas());
      const errors = withoutKnownSceneNoise(demo.problems.errors);
      if (errors.length) throw new Error(errors.join('\n'));
      await demo.close();
    }
    writeFileSync(join(repoRoot, 'docs', figure.file), encodePng(sideBySide(images)));
    console.log(`wrote docs/${figure.file}`);
  }
  // The demo's "trace the truth" on the room's default view and, with ../shared/models beside the
  // checkout, the Cornell box's: the truth, ours, and the difference.
  const cornell = shared && join(shared, 'cornell_box', 'CornellBox-Original.obj');
  const truthFigures: [string, Record<string, string | number>][] = [['truth.png', {}], ...(cornell && existsSync(cornell) ? [['truth-cornell.png', { obj: `/@fs${cornell}` }] as [string, Record<string, string>]] : [])];
  for (const [file, query] of truthFigures.filter(([file]) => !only || only === file)) {
    const demo = await openDemo(browser.browser, server.url, query, { width: 320, height: 240 });
    const traced = await demo.call<{ width: number; height: number; truth: string; ours: string }>('traceTruth');
    const floats = (base64: string) => new Float32Array(base64ToBytes(base64).slice().buffer);
    const image = { truth: floats(traced.truth), ours: floats(traced.ours) };
    const panel = (show: 'truth' | 'ours' | 'difference'): Image => {
      const data = new Uint8Array(traced.width * traced.height * 4);
      for (let y = 0; y < traced.height; y++) {
        for (let x = 0; x < traced.width; x++) {
          const at = ((traced.height - 1 - y) * traced.width + x) * 4;
          writeTruthColour(data, at, image, y * traced.width + x, show);
          // The background as the demo's page shows it behind the overlay.
          if (data[at + 3] === 0) data.set([13, 14, 17, 255], at);
        }
      }
      return { width: traced.width, height: traced.height, data };
    };
    writeFileSync(join(repoRoot, 'docs', file), encodePng(sideBySide([panel('truth'), panel('ours'), panel('difference')])));
    if (demo.problems.errors.length) throw new Error(demo.problems.errors.join('\n'));
    await demo.close();
    console.log(`wrote docs/${file}`);
  }
  for (const figure of THREE_FIGURES.filter((f) => !only || f.file === only)) {
    const images: Image[] = [];
    for (const query of figure.queries) {
      const { page, problems } = await openPage(browser.browser, `${server.url}/examples/three/index.html?${query}&size=${figure.size.width}x${figure.size.height}`, figure.size);
      await page.waitForFunction(() => 'example' in window, { timeout: 120_000 });
      await page.evaluate(() => document.getElementById('controls')?.remove());
      images.push(decodePng(Buffer.from(await (await page.$('canvas'))!.screenshot())));
      if (problems.errors.length) throw new Error(problems.errors.join('\n'));
      await page.close();
    }
    writeFileSync(join(repoRoot, 'docs', figure.file), encodePng(sideBySide(images)));
    console.log(`wrote docs/${figure.file}`);
  }
  for (const view of FIRST_VIEWS.filter((f) => !only || f.file === only)) {
    const { page, problems } = await openPage(browser.browser, `${server.url}/`, view.size);
    await page.waitForFunction(() => (document.getElementById('hud')?.textContent ?? '').includes(' fps'), { timeout: 120_000 });
    writeFileSync(join(repoRoot, 'docs', view.file), Buffer.from(await page.screenshot({ type: 'png' })));
    if (problems.errors.length) throw new Error(problems.errors.join('\n'));
    await page.close();
    console.log(`wrote docs/${view.file}`);
  }
} finally {
  await browser.close();
  await server.close();
}
