/**
 * alchemy-ao/three/react in a react-three-fiber app (tests/browser/pages/r3f.ts): <AlchemyAO />
 * inside @react-three/postprocessing's EffectComposer, mounted, given other props, unmounted and
 * mounted again, as a GUI toggle or a hot reload does. Each state is read from the canvas.
 */
import type { Page } from 'puppeteer';
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import { openPage } from '../../harness/browser.js';
import { installGlCounter, type GlLive } from '../../harness/in-page/gl-counter.js';
import { useBrowser } from './demo.js';
import type { AlchemyAOProps } from '../../src/three/react.js';

const session = useBrowser();
let page: Page;
let problems: { errors: string[] };

interface Api {
  traced(props: AlchemyAOProps): Promise<AlchemyAOProps>;
  start(): Promise<void>;
  show(props: Record<string, unknown> | null, frames?: number): Promise<void>;
  pixels(): number[];
  read(probe: string): number;
  glError(): number;
  live(): GlLive;
  releaseMaterials(): void;
}

beforeAll(async () => {
  ({ page, problems } = await openPage(session.browser, `${inject('baseUrl')}/tests/browser/pages/r3f.html`, { width: 256, height: 256 }, (p) => p.evaluateOnNewDocument(installGlCounter).then(() => undefined)));
  await page.waitForFunction(() => 'r3fReady' in window, { timeout: 0 });
  await page.evaluate(() => (window as unknown as { r3f: Api }).r3f.start());
});
afterAll(async () => {
  await page?.close();
  expect(problems?.errors ?? [], 'page errors').toEqual([]);
});

const maxDiff = (a: number[], b: number[]) => a.reduce((m, v, i) => Math.max(m, Math.abs(v - b[i]!)), 0);

describe('<AlchemyAO /> in @react-three/postprocessing', () => {
  it('mounts, takes new props, unmounts and mounts again: AO while mounted, the plain frame without it, the same frame on remount, no GL error, GL objects back', async () => {
    const r = await page.evaluate(async () => {
      const api = (window as unknown as { r3f: Api }).r3f;
      await api.show(null);
      const plain = api.pixels();
      const plainCorner = api.read('corner');
      const baseline = api.live();
      await api.show({ displayMode: 'ao' });
      const ao = { corner: api.read('corner'), floor: api.read('openFloor') };
      await api.show({});
      const first = api.pixels();
      const firstCorner = api.read('corner');
      await api.show({ strength: 2 });
      const strongerCorner = api.read('corner');
      // The prop goes away: its setting goes back to the default.
      await api.show({});
      const backToDefault = api.pixels();
      // So does a preset.
      await api.show({ preset: 'thesis: Crytek' });
      const withPreset = api.pixels();
      await api.show({});
      const presetRemoved = api.pixels();
      await api.show({ mode: 'indirect' });
      const indirectCorner = api.read('corner');
      // The ray tracer, given the room's BVH as a prop.
      await api.show(await api.traced({ technique: 'raytraced' }));
      const tracedCorner = api.read('corner');
      await api.show(null);
      const unmounted = api.pixels();
      await api.show({});
      const remounted = api.pixels();
      await api.show(null);
      const glError = api.glError();
      // three keeps the programs it compiled for a material until the material goes: release the
      // room's, draw it again, and count.
      api.releaseMaterials();
      await api.show(null);
      return { plain, plainCorner, baseline, ao, first, firstCorner, strongerCorner, backToDefault, withPreset, presetRemoved, indirectCorner, tracedCorner, unmounted, remounted, glError, after: api.live() };
    });
    const report = JSON.stringify({ plainCorner: r.plainCorner, ao: r.ao, firstCorner: r.firstCorner, strongerCorner: r.strongerCorner, indirectCorner: r.indirectCorner, tracedCorner: r.tracedCorner });
    expect(r.tracedCorner, report).toBeLessThan(r.plainCorner - 0.05);
    expect(r.ao.floor, report).toBeGreaterThan(0.9);
    expect(r.ao.corner, report).toBeLessThan(r.ao.floor - 0.15);
    expect(r.firstCorner, report).toBeLessThan(r.plainCorner - 0.05);
    expect(r.strongerCorner, report).toBeLessThan(r.firstCorner - 0.02);
    expect(r.indirectCorner, report).toBeLessThan(r.plainCorner - 0.05);
    expect(maxDiff(r.backToDefault, r.first), 'a prop removed').toBeLessThanOrEqual(1);
    expect(maxDiff(r.withPreset, r.first), 'the preset changes the frame').toBeGreaterThan(8);
    expect(maxDiff(r.presetRemoved, r.first), 'the preset removed').toBeLessThanOrEqual(1);
    expect(maxDiff(r.unmounted, r.plain), 'unmounted').toBeLessThanOrEqual(1);
    expect(maxDiff(r.remounted, r.first), 'remounted').toBeLessThanOrEqual(1);
    expect(r.glError).toBe(0);
    expect(r.after).toEqual(r.baseline);
  });
});
