/**
 * Temporal accumulation (src/temporal/, shaders/temporal.frag.glsl): the G-buffer's motion
 * vectors carry every pixel back to where its surface was one frame ago, for the camera's motion
 * and a moving object's alike; a disocclusion takes no history; a still camera converges; the
 * history restarts where it must; and without the setting nothing of it leaks into a frame.
 */
import { mat4, vec4 } from 'gl-matrix';
import { describe, expect, it } from 'vitest';
import { moverModel } from '../../src/scene/builtin.js';
import { onMover, worldAt } from '../../harness/mover.js';
import { rmse } from '../../harness/metrics.js';
import { decodeFloats, useBrowser, type FloatAnswer } from './demo.js';
import { installGlCounter } from '../../harness/in-page/gl-counter.js';

const session = useBrowser();
const SIZE = { width: 128, height: 96 };

type Matrices = { view: number[]; projection: number[] };

/** Texture coordinate of world point `w` through `camera`, and its view z. */
function project(w: vec4, camera: Matrices): { u: number; v: number; z: number } {
  const view = vec4.transformMat4(vec4.create(), w, camera.view as unknown as mat4);
  const clip = vec4.transformMat4(vec4.create(), view, camera.projection as unknown as mat4);
  return { u: (clip[0] / clip[3]) * 0.5 + 0.5, v: (clip[1] / clip[3]) * 0.5 + 0.5, z: view[2] };
}

// A view of the back wall, where the mover slides.
const WALL_VIEW = { target: [0, 1, -5], distance: 7, azimuth: 10, elevation: 20 };

describe('motion vectors', () => {
  it('carry each pixel to where its surface was last frame, within a tenth of a texel, for the camera and the mover', async () => {
    // Without a guard band, the G-buffer's texture coordinates (the motion target's units) are the viewport's.
    const demo = await session.open({ guardBand: 0 }, SIZE);
    await demo.call('setParams', { temporal: true });
    await demo.call('setOrbit', WALL_VIEW);
    await demo.call('setMover', true, 1.0);
    await demo.call('render', 2);
    const before = await demo.call<Matrices>('camera');
    await demo.call('setOrbit', { azimuth: 13, distance: 6.8 });
    await demo.call('setMover', true, 1.25);
    await demo.call('render', 1);
    const after = await demo.call<Matrices>('camera');
    const depth = decodeFloats(await demo.call<FloatAnswer>('readTarget', 'depth'));
    const motion = decodeFloats(await demo.call<FloatAnswer>('readTarget', 'motion'));
    const errors: number[] = [];
    const depthErrors: number[] = [];
    let moverPixels = 0;
    for (let i = 0; i < SIZE.width * SIZE.height; i++) {
      const world = worldAt(depth, after, i);
      if (!world) continue;
      // Where the surface point was: the mover's points moved with it, the rest stayed.
      let previous = world;
      if (onMover(world, 1.25)) {
        moverPixels++;
        const object = vec4.transformMat4(vec4.create(), world, mat4.invert(mat4.create(), moverModel(1.25, mat4.create()))!);
        previous = vec4.transformMat4(vec4.create(), object, moverModel(1.0, mat4.create()));
      }
      const now = project(world, after);
      const then = project(previous, before);
      const du = (motion.data[4 * i]! - (now.u - then.u)) * SIZE.width;
      const dv = (motion.data[4 * i + 1]! - (now.v - then.v)) * SIZE.height;
      errors.push(Math.hypot(du, dv));
      // Half-float storage: 11 significant bits.
      depthErrors.push(Math.abs(motion.data[4 * i + 2]! - then.z) / Math.abs(then.z));
    }
    expect(moverPixels, 'the mover is in view').toBeGreaterThan(100);
    expect(errors.length).toBeGreaterThan(SIZE.width * SIZE.height * 0.5);
    // Silhouette pixels where the 2 cm test and the raster disagree are few; all others are exact.
    errors.sort((a, b) => a - b);
    expect(errors[Math.floor(errors.length * 0.995)]!, 'texels, 99.5th percentile').toBeLessThan(0.1);
    depthErrors.sort((a, b) => a - b);
    expect(depthErrors[Math.floor(depthErrors.length * 0.995)]!, 'last frame\'s view z, relative').toBeLessThan(1e-3);
  });
});

describe('history', () => {
  it('is not taken where the mover uncovered the wall and floor, and is kept where the surface stayed', async () => {
    const demo = await session.open({}, SIZE);
    await demo.call('setParams', { temporal: true });
    await demo.call('setOrbit', WALL_VIEW);
    await demo.call('setMover', true, 0);
    await demo.call('render', 3);
    const depthBefore = decodeFloats(await demo.call<FloatAnswer>('readTarget', 'depth'));
    const camera = await demo.call<Matrices>('camera');
    // The mover jumps 0.57 m along the wall between two frames.
    await demo.call('setMover', true, 0.5);
    const history = decodeFloats(await demo.call<FloatAnswer>('renderAndReadPipelineObscurance', 1));
    const depthAfter = decodeFloats(await demo.call<FloatAnswer>('readTarget', 'depth'));
    const uncovered: number[] = [];
    const stayed: number[] = [];
    for (let i = 0; i < SIZE.width * SIZE.height; i++) {
      const was = worldAt(depthBefore, camera, i);
      const is = worldAt(depthAfter, camera, i);
      if (!was || !is) continue;
      const frames = history.data[4 * i + 1]!;
      if (onMover(was, 0) && !onMover(is, 0.5)) uncovered.push(frames);
      else if (!onMover(was, 0) && !onMover(is, 0.5)) stayed.push(frames);
    }
    expect(uncovered.length, 'pixels the mover uncovered').toBeGreaterThan(30);
    // Inside the uncovered region no tap matches; at its rim some of the four bilinear taps do.
    // Frame counts are weighted by the kept bilinear weight, so a tap a few hundredths of a texel
    // off (the motion vectors' precision) on a rejected neighbour takes a few hundredths off.
    const fresh = uncovered.filter((n) => n < 1.5).length / uncovered.length;
    expect(fresh, 'uncovered pixels that start a new history').toBeGreaterThan(0.85);
    expect(uncovered.reduce((a, b) => a + b, 0) / uncovered.length, 'frames an uncovered pixel holds, on average').toBeLessThan(1.3);
    const kept = stayed.filter((n) => n > 3.5).length / stayed.length;
    expect(kept, 'static pixels whose history of 3 frames continues').toBeGreaterThan(0.97);
  });

  it('keeps accumulating beside creases while the camera moves, as on open surfaces', async () => {
    // A pixel beside a crease reads some history taps from the other face: the same surface, not
    // a disocclusion, so its frame count must grow as an open surface's does. (Weighing the count
    // by the same-face taps alone held such pixels at about half an open pixel's count.)
    const demo = await session.open({ guardBand: 0 }, SIZE);
    await demo.call('setParams', { temporal: true });
    const start = await demo.call<{ azimuth: number }>('orbit');
    for (let k = 0; k < 24; k++) {
      await demo.call('setOrbit', { azimuth: start.azimuth + 0.5 * k });
      await demo.call('render', 1);
    }
    const history = decodeFloats(await demo.call<FloatAnswer>('renderAndReadPipelineObscurance', 1));
    const depth = await demo.target('depth');
    const normal = await demo.target('normal');
    const { width, height } = depth;
    const crease: number[] = [];
    const open: number[] = [];
    for (let y = 1; y < height - 1; y++) {
      for (let x = 1; x < width - 1; x++) {
        const i = y * width + x;
        const z = depth.data[4 * i]!;
        if (z >= 0) continue;
        let bent = false;
        let jump = false;
        for (const j of [i - 1, i + 1, i - width, i + width]) {
          const zj = depth.data[4 * j]!;
          jump ||= zj >= 0 || Math.abs(zj - z) > 0.03 * Math.abs(z);
          bent ||= normal.data[4 * i]! * normal.data[4 * j]! + normal.data[4 * i + 1]! * normal.data[4 * j + 1]! + normal.data[4 * i + 2]! * normal.data[4 * j + 2]! < 0.7;
        }
        if (jump) continue;
        (bent ? crease : open).push(history.data[4 * i + 1]!);
      }
    }
    const mean = (v: number[]) => v.reduce((a, b) => a + b, 0) / v.length;
    expect(crease.length, 'crease pixels in view').toBeGreaterThan(50);
    expect(mean(open), 'frames an open pixel holds').toBeGreaterThan(15);
    expect(mean(crease), 'frames a crease pixel holds, against an open one').toBeGreaterThan(0.85 * mean(open));
  });

  it('restarts after resetHistory, a resize and a change of an AO setting, and not for a change of the blend', async () => {
    const demo = await session.open({}, SIZE);
    await demo.call('setParams', { temporal: true });
    const frames = async (render = 1) => {
      const image = decodeFloats(await demo.call<FloatAnswer>('renderAndReadPipelineObscurance', render));
      return Math.round(Math.max(...Array.from({ length: image.width * image.height }, (_, i) => image.data[4 * i + 1]!)) * 100) / 100;
    };
    expect(await frames(3)).toBe(3);
    await demo.call('resetHistory');
    expect(await frames()).toBe(1);
    await demo.call('setParams', { temporalBlend: 0.2 });
    expect(await frames()).toBe(2);
    await demo.call('setParams', { radius: 0.8 });
    expect(await frames()).toBe(1);
    await demo.call('setCanvasSize', 96, 64);
    expect(await frames()).toBe(1);
    await demo.call('setParams', { temporal: false });
    await demo.call('render', 1);
    await demo.call('setParams', { temporal: true });
    expect(await frames(), 'a frame without accumulation ends the history').toBe(1);
  });
});

describe('the history', () => {
  it('is the temporal stage\'s own: two textures made on the first frame that accumulates, kept through a resize, gone with the pipeline', async () => {
    const demo = await session.open({}, SIZE, (p) => p.evaluateOnNewDocument(installGlCounter).then(() => undefined));
    const counts = await demo.call<{ withoutTemporal: number; accumulating: number; afterResize: number; afterDispose: number }>('historyTextures');
    // When the pipeline made them among its own targets, it held them from creation (0 here, not 2).
    expect(counts).toEqual({ withoutTemporal: 0, accumulating: 2, afterResize: 2, afterDispose: 0 });
  });
});

describe('a setting changed in place', () => {
  it("restarts the history when the app changes its own settings object rather than passing a new one", async () => {
    const demo = await session.open({}, SIZE);
    const { before, afterInPlace, afterReset } = await demo.call<{ before: number; afterInPlace: number; afterReset: number }>('historyInPlace');
    expect(before, 'six frames counted').toBeGreaterThan(afterReset);
    // The radius changed in the object the last frame was given: the history is another estimate's.
    expect(afterInPlace).toBe(afterReset);
  });
});

describe('a still camera', () => {
  it('averages the sampling noise away: unfiltered, 8 frames at N = 16 are closer to the 576-sample reference than one frame at N = 64', async () => {
    // Alchemy's estimator is a mean over its kernel, so frames whose kernels turn by the R2
    // sequence are independent estimates of the same sum: 8 of N = 16 hold twice N = 64's points.
    const demo = await session.open({ technique: 'alchemy', filter: 'none' }, SIZE);
    await demo.call('setParams', { samples: 576 });
    const reference = decodeFloats(await demo.call<FloatAnswer>('renderAndReadPipelineObscurance', 1));
    const depth = decodeFloats(await demo.call<FloatAnswer>('readTarget', 'depth'));
    const masked = Float32Array.from({ length: SIZE.width * SIZE.height }, (_, i) => (depth.data[4 * i]! < 0 ? Math.min(1, reference.data[4 * i]!) : NaN));
    const score = async (patch: Record<string, unknown>, frames: number) => {
      await demo.call('setParams', patch);
      await demo.call('resetHistory');
      const ao = decodeFloats(await demo.call<FloatAnswer>('renderAndReadPipelineObscurance', frames));
      return rmse(masked, ao.data.map((v) => Math.min(1, v)), 4);
    };
    const single16 = await score({ samples: 16, temporal: false }, 1);
    const single64 = await score({ samples: 64, temporal: false }, 1);
    const accumulated = await score({ samples: 16, temporal: true }, 8);
    expect(single64, 'N = 64 against N = 16').toBeLessThan(single16);
    expect(accumulated, '8 frames of N = 16 against one of N = 64').toBeLessThan(single64);
  });

  it('without temporal accumulation, renders the same frame twice, bit for bit', async () => {
    const demo = await session.open({ technique: 'alchemy' }, SIZE);
    const a = decodeFloats(await demo.call<FloatAnswer>('renderAndReadPipelineObscurance', 1));
    const b = decodeFloats(await demo.call<FloatAnswer>('renderAndReadPipelineObscurance', 1));
    expect(Buffer.from(a.data.buffer).equals(Buffer.from(b.data.buffer))).toBe(true);
  });

  it('with it, turns the pattern every frame (both kernel estimators and both slice estimators) and stays at 1 on the open plane', async () => {
    for (const technique of ['gtao', 'bitmask', 'alchemy', 'crytek']) {
      const demo = await session.open({ technique, temporal: 'true', filter: 'none' }, SIZE);
      const a = decodeFloats(await demo.call<FloatAnswer>('renderAndReadTarget', 'aoRaw'));
      const b = decodeFloats(await demo.call<FloatAnswer>('renderAndReadTarget', 'aoRaw'));
      expect(Buffer.from(a.data.buffer).equals(Buffer.from(b.data.buffer)), `${technique}: the raw AO changes between frames`).toBe(false);
    }
    const plane = await session.open({ scene: 'plane', temporal: 'true' }, SIZE);
    await plane.call('render', 8);
    await plane.call('setOrbit', { azimuth: 24 });
    const ao = decodeFloats(await plane.call<FloatAnswer>('renderAndReadPipelineObscurance', 4));
    const depth = decodeFloats(await plane.call<FloatAnswer>('readTarget', 'depth'));
    const values = Array.from({ length: SIZE.width * SIZE.height }, (_, i) => i).filter((i) => depth.data[4 * i]! < 0).map((i) => ao.data[4 * i]!);
    expect(values.filter((v) => Math.abs(Math.min(1, v) - 1) < 0.02).length / values.length).toBeGreaterThan(0.99);
  });

  it('sharpens a still view with the visibility bitmask: the raw obscurance only darkens frame to frame, and 32 frames of N = 16 come close to one frame marching 4x the steps', async () => {
    // A union of sector masks is not a mean: frames whose steps move along fixed slices, each
    // ORed into the last, mark what a dense march of those slices marks.
    const demo = await session.open({ technique: 'bitmask', filter: 'none' }, SIZE);
    const raw = async () => decodeFloats(await demo.call<FloatAnswer>('renderAndReadTarget', 'aoRaw')).data;
    const depth = decodeFloats(await demo.call<FloatAnswer>('readTarget', 'depth')).data;
    const foreground = Array.from({ length: SIZE.width * SIZE.height }, (_, i) => i).filter((i) => depth[4 * i]! < 0);
    const distance = (a: Float32Array, b: Float32Array) => Math.sqrt(foreground.reduce((sum, i) => sum + (a[4 * i]! - b[4 * i]!) ** 2, 0) / foreground.length);
    const one = await raw();
    await demo.call('setParams', { samples: 64 });
    const dense = await raw();
    await demo.call('setParams', { samples: 16, temporal: true });
    await demo.call('resetHistory');
    // The first frame after a restart has no last frame to compare with; the second starts the union.
    await raw();
    let last = await raw();
    let brighter = 0;
    for (let frame = 2; frame < 32; frame++) {
      const next = await raw();
      brighter = Math.max(brighter, ...foreground.map((i) => next[4 * i]! - last[4 * i]!));
      last = next;
    }
    const report = JSON.stringify({ brighter, one: distance(one, dense), refined: distance(last, dense) });
    expect(brighter, report).toBeLessThan(1e-6);
    expect(distance(last, dense), report).toBeLessThan(0.5 * distance(one, dense));
  });

  it('builds no program when the view stops or starts moving: stillness is a uniform of the bitmask, not a #define', async () => {
    const demo = await session.open({ technique: 'bitmask', temporal: 'true' }, SIZE, (p) => p.evaluateOnNewDocument(installGlCounter).then(() => undefined));
    const programs = async () => (await demo.page.evaluate(() => (window as unknown as { __glCreated: () => Record<string, number> }).__glCreated())).Program ?? 0;
    await demo.call('render', 3);
    const before = await programs();
    for (const azimuth of [20, 21, 22]) {
      await demo.call('setOrbit', { azimuth });
      await demo.call('render', 1);
    }
    await demo.call('render', 3);
    expect(await programs()).toBe(before);
  });

  it('stops refining the moment anything moves: the bitmask keeps no occluder that has gone', async () => {
    // Masks grown while the mover stood still would darken the wall behind it for as long as the
    // view stays; the frame the mover leaves must be as open there as a frame with no history.
    const demo = await session.open({ technique: 'bitmask', filter: 'none' }, SIZE);
    await demo.call('setParams', { temporal: true });
    await demo.call('setOrbit', WALL_VIEW);
    await demo.call('setMover', false);
    await demo.call('resetHistory');
    const without = decodeFloats(await demo.call<FloatAnswer>('renderAndReadTarget', 'aoRaw')).data;
    await demo.call('setMover', true, 0);
    await demo.call('resetHistory');
    await demo.call('render', 12);
    const refined = decodeFloats(await demo.call<FloatAnswer>('renderAndReadTarget', 'aoRaw')).data;
    const depth = decodeFloats(await demo.call<FloatAnswer>('readTarget', 'depth'));
    const camera = await demo.call<Matrices>('camera');
    await demo.call('setMover', false);
    const after = decodeFloats(await demo.call<FloatAnswer>('renderAndReadTarget', 'aoRaw')).data;
    // Where the mover darkened the wall and floor beside it (not the mover itself).
    const shadowed: number[] = [];
    for (let i = 0; i < SIZE.width * SIZE.height; i++) {
      const at = worldAt(depth, camera, i);
      if (at && !onMover(at, 0) && refined[4 * i]! < without[4 * i]! - 0.2) shadowed.push(i);
    }
    const mean = (image: Float32Array) => shadowed.reduce((sum, i) => sum + image[4 * i]!, 0) / shadowed.length;
    const report = JSON.stringify({ pixels: shadowed.length, without: mean(without), refined: mean(refined), after: mean(after) });
    expect(shadowed.length, report).toBeGreaterThan(30);
    // Within a frame's own jitter of the frame without history (the strata turn every frame); a
    // rule that kept the masks would leave the mover's shadow, about 0.3 darker.
    expect(Math.abs(mean(after) - mean(without)), report).toBeLessThan(0.05);
  });

  it('accumulates at half resolution too', async () => {
    const demo = await session.open({ temporal: 'true', resolution: 'half' }, SIZE);
    await demo.call('resetHistory');
    const image = decodeFloats(await demo.call<FloatAnswer>('renderAndReadPipelineObscurance', 3));
    const frames = Array.from({ length: image.width * image.height }, (_, i) => image.data[4 * i + 1]!);
    expect(Math.max(...frames)).toBeCloseTo(3, 2);
  });
});
