/**
 * The guard band (src/guard-band.ts): the G-buffer drawn past the viewport, so that an occluder
 * just off screen darkens what it occludes as it does in view; inside, the frame is the frame
 * without a band; the edges read nothing the AO did not write; the settings that cannot have a
 * band refuse one.
 */
import { describe, expect, it } from 'vitest';
import type { FloatImage } from '../../harness/demo-page.js';
import { decodeFloats, foreground, mean, sample, useBrowser, type FloatAnswer } from './demo.js';

const session = useBrowser();
const SIZE = { width: 160, height: 120 };


/** Looking down at the crease's floor; the wall (z = 0) rises just past the top edge. */
const FLOOR_VIEW = { target: [0, 0, 1.25], distance: 4, azimuth: 0, elevation: 75, fovY: 30 };
/** The same floor points, from further back: the wall is in view. */
const WIDE_VIEW = { ...FLOOR_VIEW, target: [0, 0, 1.4], distance: 7 };

/** Floor points near the wall, a row of them across the view. */
const NEAR_WALL = Array.from({ length: 9 }, (_, i) => [-0.4 + 0.1 * i, 0, 0.12] as [number, number, number]);

describe('guard band', () => {
  it('an occluder just off screen darkens the floor beside it as it does when in view', async () => {
    const demo = await session.open({ technique: 'gtao', radius: 0.5, guardBand: 0 }, SIZE);
    await demo.call('loadCrease');
    await demo.call('setOrbit', FLOOR_VIEW);
    // The wall is off screen, the floor beside it on screen near the top edge.
    const [, crease] = await demo.call<[number, number]>('project', [0, 0, 0]);
    expect(crease, 'the crease lies above the top edge').toBeGreaterThan(SIZE.height);
    const points = await Promise.all(NEAR_WALL.map((p) => demo.call<[number, number]>('project', p)));
    for (const [x, y] of points) expect(x >= 2 && x < SIZE.width - 2 && y >= 2 && y < SIZE.height - 2, `(${x}, ${y}) on screen`).toBe(true);
    const at = (image: FloatImage) => mean(points.map(([x, y]) => sample(image, x, y)));
    const without = at(await demo.target('ao'));
    await demo.call('setParams', { guardBand: 0.25 });
    const band = at(await demo.target('ao'));
    await demo.call('setParams', { guardBand: 0 });
    await demo.call('setOrbit', WIDE_VIEW);
    const widePoints = await Promise.all(NEAR_WALL.map((p) => demo.call<[number, number]>('project', p)));
    const wide = await demo.target('ao');
    const inView = mean(widePoints.map(([x, y]) => sample(wide, x, y)));
    expect(inView, 'the wall darkens the floor 12 cm from it').toBeLessThan(0.85);
    expect(without, 'without a band the wall is not seen').toBeGreaterThan(0.95);
    expect(Math.abs(band - inView), `with the band ${band.toFixed(3)}, in view ${inView.toFixed(3)}`).toBeLessThan(0.05);
  });

  it('leaves the viewport\'s middle as it is without a band: the same obscurance and the same pixels', async () => {
    // In the middle half of the room's view every kernel lies on screen (r = 1 m is under 30
    // pixels there), so the band changes nothing but where the targets' pixels sit.
    const demo = await session.open({ guardBand: 0 }, SIZE);
    const without = await demo.target('ao');
    const canvasWithout = await demo.canvas();
    await demo.call('setParams', { guardBand: 0.2 });
    const band = await demo.target('ao');
    const canvasBand = await demo.canvas();
    expect(band.width * band.height * 4, 'read over the viewport').toBe(band.data.length);
    expect([band.width, band.height]).toEqual([SIZE.width, SIZE.height]);
    const aoDiff: number[] = [];
    const colourDiff: number[] = [];
    for (let y = SIZE.height / 4; y < (3 * SIZE.height) / 4; y++) {
      for (let x = SIZE.width / 4; x < (3 * SIZE.width) / 4; x++) {
        const i = y * SIZE.width + x;
        aoDiff.push(Math.abs(band.data[4 * i]! - without.data[4 * i]!));
        for (let c = 0; c < 3; c++) colourDiff.push(Math.abs(canvasBand.data[4 * i + c]! - canvasWithout.data[4 * i + c]!));
      }
    }
    // A pixel shifted by one would move every edge of the room's furniture: far more than this.
    aoDiff.sort((a, b) => a - b);
    expect(aoDiff[Math.floor(aoDiff.length * 0.99)]!, 'obscurance, 99th percentile').toBeLessThan(0.01);
    colourDiff.sort((a, b) => a - b);
    expect(colourDiff[Math.floor(colourDiff.length * 0.99)]!, 'canvas bytes, 99th percentile').toBeLessThanOrEqual(2);
  });

  it('reads nothing the AO did not write: an open plane stays at 1 up to every edge, at full and half resolution and accumulated', async () => {
    // The targets' pixels outside the AO's region hold zeros from their allocation: a filter or
    // an upsample that read them would darken the viewport's edges.
    // GTAO's power at 1: a power spreads the scatter of a pixel's slices about 1, which the filter
    // averages back only where it has all its taps (tests/browser/pipeline.test.ts holds that);
    // what is held here is the band's edges, at the estimate itself.
    const demo = await session.open({ scene: 'plane', technique: 'gtao', guardBand: 0.1 }, SIZE);
    for (const patch of [{}, { resolution: 'half' }, { temporal: true }, { resolution: 'half', temporal: true }, { technique: 'alchemy' }, { filter: 'bilateral2d' }, { filter: 'box' }]) {
      await demo.call('setParams', { resolution: 'full', temporal: false, technique: 'gtao', gtaoPower: 1, filter: 'bilateral', ...patch });
      const pipelineAO = decodeFloats(await demo.call<FloatAnswer>('renderAndReadPipelineObscurance', 3));
      const ao = foreground(pipelineAO, await demo.target('depth'));
      expect(ao.length, JSON.stringify(patch)).toBeGreaterThan(SIZE.width * SIZE.height * 0.5);
      const off = ao.filter((v) => Math.abs(v - 1) > 0.02).length;
      expect(off, `${JSON.stringify(patch)}: ${off} of ${ao.length} pixels more than 0.02 from 1`).toBeLessThanOrEqual(ao.length / 1000);
    }
  });
});
