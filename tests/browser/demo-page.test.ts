/**
 * The demo as a user meets it: every debug view renders, the final image matches its reference,
 * bad files leave the last good scene on screen, shared real scenes load, and a lost context
 * comes back with the same image.
 */
import { existsSync, mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import pixelmatch from 'pixelmatch';
import { describe, expect, inject, it } from 'vitest';
import { DEBUG_VIEWS } from '../../src/params.js';
import { decodePng, encodePng, type Image } from '../../harness/png.js';
import { repoRoot } from '../../harness/paths.js';
import { withoutKnownSceneNoise } from '../../harness/browser.js';
import { aoImageProblems } from '../../harness/metrics.js';
import { foreground, hideExtension, mean, useBrowser } from './demo.js';

const session = useBrowser();

/**
 * Colour views: pixelmatch at a tight per-pixel threshold (0..1 in YIQ), on at most this share
 * of the pixels. AO views are held to the AO-unit rule instead (harness/metrics.ts,
 * aoImageProblems: 2/255 on 99.9% of pixels, none past 8/255, the mean within 0.5/255).
 */
const PIXEL_THRESHOLD = 0.03;
const MAX_DIFFERING = 0.001;
const referenceDir = join(repoRoot, 'tests/reference');
const outputDir = join(repoRoot, 'tests/browser/__output__');

/**
 * Compares `actual` with tests/reference/<name>.png. A missing reference fails in CI; elsewhere,
 * and with UPDATE_REFERENCES=1 (npm run test:update-references), it is written.
 */
function compareToReference(name: string, actual: Image, kind: 'ao' | 'colour') {
  const file = join(referenceDir, `${name}.png`);
  if (process.env.UPDATE_REFERENCES === '1' || !existsSync(file)) {
    if (process.env.CI && !existsSync(file)) throw new Error(`reference ${name}.png is missing; run npm run test:update-references and commit it`);
    mkdirSync(referenceDir, { recursive: true });
    writeFileSync(file, encodePng(actual));
    return;
  }
  const reference = decodePng(readFileSync(file));
  expect([actual.width, actual.height]).toEqual([reference.width, reference.height]);
  const diff = new Uint8Array(actual.data.length);
  const differing = pixelmatch(reference.data, actual.data, diff, actual.width, actual.height, { threshold: PIXEL_THRESHOLD });
  const problems = kind === 'ao' ? aoImageProblems(reference.data, actual.data) : differing / (actual.width * actual.height) > MAX_DIFFERING ? [`${differing} pixels differ past ${PIXEL_THRESHOLD} (allowed ${MAX_DIFFERING * 100}%)`] : [];
  if (problems.length) {
    mkdirSync(outputDir, { recursive: true });
    writeFileSync(join(outputDir, `${name}.actual.png`), encodePng(actual));
    writeFileSync(join(outputDir, `${name}.diff.png`), encodePng({ ...actual, data: diff }));
  }
  expect(problems, `${name} (see tests/browser/__output__/)`).toEqual([]);
}

const digest = (image: Image) => Buffer.from(image.data).toString('base64');

describe('the demo page', () => {
  it('renders every debug view, each different from the others, with and without the blur', async () => {
    const demo = await session.open();
    const images: Record<string, Record<string, string>> = {};
    for (const filter of ['bilateral', 'none'] as const) {
      const views: Record<string, string> = (images[filter] = {});
      for (const debugView of DEBUG_VIEWS) {
        await demo.call('setParams', { debugView, filter });
        views[debugView] = digest(await demo.canvas());
      }
      const distinct = new Set(Object.values(views));
      // With the filter off, the blurred view is the raw one by definition.
      expect(distinct.size, filter).toBe(filter === 'none' ? DEBUG_VIEWS.length - 1 : DEBUG_VIEWS.length);
      if (filter === 'none') expect(views.aoBlurred).toBe(views.aoRaw);
    }
    // The blur changes what the frame shows, and never the raw buffer.
    expect(images.none!.final).not.toBe(images.bilateral!.final);
    expect(images.none!.aoRaw).toBe(images.bilateral!.aoRaw);
  });

  it('splits the frame: the final image with AO left of the centre, without it right of it, one dark line between', async () => {
    const demo = await session.open();
    await demo.call('setParams', { debugView: 'final' });
    const withAO = await demo.canvas();
    await demo.call('setParams', { aoEnabled: false });
    const without = await demo.canvas();
    await demo.call('setParams', { aoEnabled: true, debugView: 'split' });
    const split = await demo.canvas();
    const { width, height } = split;
    const centre = width / 2;
    let line = 0;
    for (let y = 0; y < height; y++) {
      for (let x = 0; x < width; x++) {
        const i = (y * width + x) * 4;
        // The pixel centre x + 0.5 within a pixel of the centre is the line.
        if (Math.abs(x + 0.5 - centre) < 1) {
          line += Number(split.data[i] === split.data[i + 1] && split.data[i]! < 40);
          continue;
        }
        const expected = x + 0.5 < centre ? withAO : without;
        for (let c = 0; c < 3; c++) if (split.data[i + c] !== expected.data[i + c]) throw new Error(`split differs at (${x}, ${y}) from the ${x < centre ? 'AO' : 'no-AO'} frame`);
      }
    }
    // Where the line crosses the background it is the background's colour or darker: count most of it.
    expect(line).toBeGreaterThan(height);
    // The two halves differ: the AO is on one side only.
    expect(digest(withAO)).not.toBe(digest(without));
  });

  it('matches the reference images of its named views', async () => {
    const demo = await session.open();
    compareToReference('room-final', await demo.canvas(), 'colour');
    await demo.call('setParams', { debugView: 'aoBlurred' });
    compareToReference('room-ao', await demo.canvas(), 'ao');
    await demo.call('setParams', { debugView: 'aoRaw', filter: 'none' });
    compareToReference('room-ao-raw', await demo.canvas(), 'ao');
    // The kernel's sampler is Alchemy's (GTAO, the default, reads no kernel).
    await demo.call('setParams', { technique: 'alchemy', sampler: 'cosine' });
    compareToReference('room-ao-raw-cosine', await demo.canvas(), 'ao');
    await demo.call('setParams', { technique: 'crytek', sampler: 'random', filter: 'bilateral', debugView: 'aoBlurred' });
    compareToReference('room-crytek-ao', await demo.canvas(), 'ao');
    await demo.call('setParams', { technique: 'alchemy', filter: 'box', debugView: 'final' });
    compareToReference('room-final-box', await demo.canvas(), 'colour');
  });

  it('keeps the last good scene when a model is broken or missing, and says what and where', async () => {
    const demo = await session.open();
    const before = await demo.canvas();
    expect(await demo.call('loadUrl', '/tests/fixtures/broken.obj')).toBe(false);
    expect(await demo.call('loadUrl', '/tests/fixtures/missing.obj')).toBe(false);
    const messages = await demo.call<string[]>('messages');
    expect(messages.join('\n')).toMatch(/error: broken\.obj:5: face vertex index 9 is out of range.*\(still showing room\)/);
    expect(messages.join('\n')).toMatch(/error: missing\.obj: could not be fetched \(HTTP 404\)/);
    expect(await demo.call('sceneLabel')).toBe('room');
    expect(digest(await demo.canvas())).toBe(digest(before));
    // The 404 is logged by the browser itself; it is the one error this test expects.
    demo.problems.errors = demo.problems.errors.filter((e) => !/404|missing\.obj/.test(e));
  });

  it('clears the loading line when a model fails to load, and keeps the URL\'s camera for a model named in the URL', async () => {
    const failed = await session.open();
    expect(await failed.call('loadUrl', '/tests/fixtures/missing.obj')).toBe(false);
    expect(await failed.page.$eval('#progress', (e) => e.textContent)).toBe('');
    failed.problems.errors = failed.problems.errors.filter((e) => !/404|missing\.obj/.test(e));
    const camera = { azimuth: 77, elevation: 11, distance: 3.5, target: [0.1, 0.2, 0.3], fovY: 40 };
    const loaded = await session.open({ obj: '/tests/fixtures/missing-texture.obj', camera: '0.1,0.2,0.3,3.5,77,11,40' });
    const orbit = await loaded.call<typeof camera>('orbit');
    expect([orbit.azimuth, orbit.elevation, orbit.distance, ...orbit.target, orbit.fovY]).toEqual([camera.azimuth, camera.elevation, camera.distance, ...camera.target, camera.fovY]);
    loaded.problems.errors = loaded.problems.errors.filter((e) => !/404|missing-texture|\.png/.test(e));
  });

  it('rejects an out-of-range setting without changing the frame', async () => {
    const demo = await session.open();
    const before = await demo.canvas();
    await expect(demo.call('setParams', { radius: -1 })).rejects.toThrow(/'radius' = -1 is outside \(0, inf\)/);
    expect(digest(await demo.canvas())).toBe(digest(before));
  });

  it('falls back to the last settings that rendered when a shader fails to build, and says why', async () => {
    // A driver that cannot build the AO program with N = 64 (as a loop or uniform limit would):
    // for GTAO, the default, 64 reads over 2 slices compile as 16 steps a side.
    const refuse = async (page: import('puppeteer').Page) => {
      await page.evaluateOnNewDocument(() => {
        const proto = WebGL2RenderingContext.prototype as unknown as { getShaderParameter: (s: WebGLShader, p: number) => unknown; shaderSource: (s: WebGLShader, src: string) => void };
        const sources = new WeakMap<WebGLShader, string>();
        const shaderSource = proto.shaderSource;
        proto.shaderSource = function (this: WebGL2RenderingContext, shader, source) {
          sources.set(shader, source);
          return shaderSource.call(this, shader, source);
        };
        const getShaderParameter = proto.getShaderParameter;
        proto.getShaderParameter = function (this: WebGL2RenderingContext, shader, pname) {
          if (pname === this.COMPILE_STATUS && /#define STEP_COUNT 16\b/.test(sources.get(shader) ?? '')) return false;
          return getShaderParameter.call(this, shader, pname);
        };
      });
    };
    const demo = await session.open({}, undefined, refuse);
    const before = await demo.canvas();
    await demo.call('setParams', { samples: 64 });
    expect(digest(await demo.canvas())).toBe(digest(before));
    expect((await demo.call<{ samples: number }>('params')).samples).toBe(16);
    expect((await demo.call<string[]>('messages')).join('\n')).toMatch(/error: gtao (vertex|fragment) shader failed to compile.*\(settings reverted\)/);
  });

  it('says which extension is missing when the context lacks EXT_color_buffer_float', async () => {
    const hide = hideExtension('EXT_color_buffer_float');
    await expect(session.open({}, undefined, hide)).rejects.toThrow(/lacks EXT_color_buffer_float, needed to render to the float targets \(depth, motion, aoRaw/);
  });

  it('renders the same image after the context is lost and restored', async () => {
    const demo = await session.open();
    const before = await demo.canvas();
    await demo.call('loseAndRestoreContext');
    expect(digest(await demo.canvas())).toBe(digest(before));
  });
});

const shared = inject('sharedModels');
const hasShared = (folder: string) => shared !== '' && existsSync(join(shared, folder));
if (!shared) console.warn('[skip] ../shared/models not found: the shared-scene browser cases are skipped');

describe('real scenes from ../shared/models', () => {
  for (const [folder, file] of [
    ['cornell_box', 'CornellBox-Original.obj'],
    ['sibenik', 'sibenik.obj'],
  ] as const) {
    it.skipIf(!hasShared(folder))(`${folder}: loads, renders without error, and has occluded corners`, async () => {
      const demo = await session.open();
      const { ok, workerReplies } = await demo.call<{ ok: boolean; workerReplies: number }>('loadUrlCountingWorkers', `/@fs${join(shared, folder, file)}`);
      expect(ok).toBe(true);
      // The model was parsed in a worker that answered (not on the page's thread, which would
      // freeze it: about 1150 ms for Sibenik on SwiftShader, against 330 ms for the upload alone).
      expect(workerReplies).toBe(1);
      demo.problems.errors = withoutKnownSceneNoise(demo.problems.errors);
      const messages = await demo.call<string[]>('messages');
      expect(messages.filter((m) => m.startsWith('error'))).toEqual([]);
      expect(messages.join('\n')).not.toMatch(/texture could not be loaded/);
      // Sibenik's MTL warns about the same directive again and again: the page shows it once, counted,
      // and never more than a few lines over the frame.
      const lines = await demo.page.$$eval('#messages > div', (nodes) => nodes.map((n) => n.textContent ?? ''));
      expect(lines.length).toBeLessThanOrEqual(4);
      if (folder === 'sibenik') expect(lines.some((line) => /\(x\d+\)$/.test(line)), lines.join('\n')).toBe(true);
      const depth = await demo.target('depth');
      const ao = foreground(await demo.target('aoRaw'), depth);
      expect(ao.length).toBeGreaterThan(5000);
      expect(mean(ao)).toBeLessThan(0.99);
      expect(Math.min(...ao)).toBeLessThan(0.6);
      if (folder === 'sibenik') {
        // A radius in the cathedral's own units (a tenth of its bounding-box diagonal): taken
        // as it is, and it sees more occlusion than r = 1.
        await demo.call('setParams', { radius: 5.3 });
        const wide = foreground(await demo.target('aoRaw'), depth);
        expect(mean(wide)).toBeLessThan(mean(ao));
        expect((await demo.call<string[]>('messages')).filter((m) => m.startsWith('error'))).toEqual([]);
      }
    });
  }
});
