/**
 * The pipeline, checked where only a browser can check it: real WebGL2 (SwiftShader), at
 * 256 x 256. Each test states a property of AO a graphics engineer would check; together they
 * fail if the AO were constant (sigma test, corner test), inverted (open plane) or absent
 * (corner test). Every test also fails on any page error or GL error.
 */
import { mat4, vec3, vec4 } from 'gl-matrix';
import type { Page } from 'puppeteer';
import { describe, expect, it } from 'vitest';
import { foreground, mean, sample, useBrowser } from './demo.js';
import { schema } from '../../src/params.js';

const session = useBrowser();

interface CameraInfo {
  view: number[];
  projection: number[];
}

describe('G-buffer', () => {
  it('holds the analytic view-space depth and normal of a known plane', async () => {
    const demo = await session.open({ scene: 'plane' });
    const depth = await demo.target('depth');
    const normal = await demo.target('normal');
    const camera = await demo.call<CameraInfo>('camera');
    const view = mat4.clone(camera.view as unknown as mat4);
    const p = camera.projection;
    // The plane y = 0 in view space: its normal and one point on it (the world origin).
    const n = vec3.normalize(vec3.create(), vec3.transformMat4(vec3.create(), [0, 1, 0], mat4.fromValues(view[0]!, view[1]!, view[2]!, 0, view[4]!, view[5]!, view[6]!, 0, view[8]!, view[9]!, view[10]!, 0, 0, 0, 0, 1)));
    const o = vec4.transformMat4(vec4.create(), [0, 0, 0, 1], view);
    const toWorld = mat4.invert(mat4.create(), view)!;
    const { width, height } = depth;
    let checked = 0;
    for (let y = 2; y < height; y += 9) {
      for (let x = 3; x < width; x += 9) {
        const ndcX = ((x + 0.5) / width) * 2 - 1;
        const ndcY = ((y + 0.5) / height) * 2 - 1;
        const d = vec3.fromValues(ndcX / p[0]!, ndcY / p[5]!, -1);
        const t = vec3.dot(n, [o[0], o[1], o[2]]) / vec3.dot(n, d);
        const z = depth.data[(y * width + x) * 4]!;
        const hit = vec3.scale(vec3.create(), d, t);
        // Where the ray meets the 40 m plane, the pixel must hold it; elsewhere, background.
        const world = vec4.transformMat4(vec4.create(), [hit[0], hit[1], hit[2], 1], toWorld);
        const onPlane = t > 0 && Math.abs(world[0]) < 19.9 && Math.abs(world[2]) < 19.9;
        const nearEdge = t > 0 && (Math.abs(Math.abs(world[0]) - 20) < 0.2 || Math.abs(Math.abs(world[2]) - 20) < 0.2);
        if (nearEdge) continue;
        if (!onPlane) {
          expect(z, `background at ${x},${y}`).toBe(0);
          continue;
        }
        // float32 interpolation near the horizon: 5e-4 relative is half a millimetre per metre.
        expect(Math.abs(z - hit[2]) / Math.abs(hit[2]), `depth at ${x},${y}`).toBeLessThan(5e-4);
        const i = (y * width + x) * 4;
        for (let c = 0; c < 3; c++) expect(Math.abs(normal.data[i + c]! - n[c]!), `normal at ${x},${y}`).toBeLessThan(2e-3);
        checked++;
      }
    }
    expect(checked).toBeGreaterThan(300);
  });
});

/** Counts the page's gl.uniform* calls (window.__uniformCalls), installed before any page script. */
async function countUniformCalls(page: Page): Promise<void> {
  await page.evaluateOnNewDocument(() => {
    const w = window as unknown as { __uniformCalls: number };
    w.__uniformCalls = 0;
    const proto = WebGL2RenderingContext.prototype as unknown as Record<string, (...args: unknown[]) => unknown>;
    for (const name of Object.getOwnPropertyNames(proto)) {
      if (!/^uniform(Matrix)?[1-4]/.test(name)) continue;
      const original = proto[name]!;
      proto[name] = function (this: unknown, ...args: unknown[]) {
        w.__uniformCalls++;
        return original.apply(this, args);
      };
    }
  });
}

describe('uniform uploads', () => {
  it('re-uploads only what changes within a frame for a frame like the last one, and only what changed otherwise', async () => {
    // The plane: one material. What still changes between draws of one frame is the separable
    // filter's direction (one program drawn twice, uStep horizontal then vertical): 2 calls.
    const demo = await session.open({ scene: 'plane' }, undefined, countUniformCalls);
    const calls = () => demo.page.evaluate(() => (window as unknown as { __uniformCalls: number }).__uniformCalls);
    await demo.call('render', 2);
    const before = await calls();
    expect(before, 'the first frames upload everything').toBeGreaterThan(20);
    await demo.call('render', 3);
    expect((await calls()) - before, 'three unchanged frames').toBe(3 * 2);
    const ao = await demo.target('aoRaw');
    // One parameter changed: its uniform goes up, not the rest.
    const changedFrom = await calls();
    await demo.call('setParams', { radius: 0.5 });
    await demo.call('render', 1);
    const changed = (await calls()) - changedFrom;
    expect(changed).toBeGreaterThan(2);
    expect(changed).toBeLessThan(8);
    // And back: the image is the first one again, so no needed upload was skipped.
    await demo.call('setParams', { radius: 1 });
    expect((await demo.target('aoRaw')).data).toEqual(ao.data);
  });
});

describe('scene units', () => {
  it('gives the same obscurance for the room scaled by 100 with r scaled by 100', async () => {
    const demo = await session.open({});
    const orbit = await demo.call<{ target: number[]; distance: number }>('orbit');
    const metres = await demo.obscurance();
    await demo.call('loadScaledRoom', 100, orbit);
    await demo.call('setParams', { radius: 100 });
    const centimetres = await demo.obscurance();
    let worst = 0;
    let sum = 0;
    let n = 0;
    for (let i = 0; i < metres.data.length; i += 4) {
      const d = Math.abs(metres.data[i]! - centimetres.data[i]!);
      worst = Math.max(worst, d);
      sum += d;
      n++;
    }
    // Float32 depth is relative: the two differ by rounding, at silhouettes a pixel at most.
    expect(sum / n, `mean |difference| (worst ${worst.toFixed(4)})`).toBeLessThan(1 / 255);
    // And it is not the same image by accident: at r = 1 the scaled room is unoccluded.
    await demo.call('setParams', { radius: 1 });
    const tiny = await demo.obscurance();
    let darker = 0;
    for (let i = 0; i < metres.data.length; i += 4) if (tiny.data[i]! - metres.data[i]! > 0.1) darker++;
    expect(darker).toBeGreaterThan(1000);
  });
});

describe('AO off', () => {
  it('runs no AO and no filter pass, and shades exactly as with obscurance 1', async () => {
    const demo = await session.open({ aoEnabled: 'false' });
    const timings = await demo.call<{ available: boolean; passes: Record<string, number> }>('gpuTimings');
    if (timings.available) expect(Object.keys(timings.passes).sort()).toEqual(['gbuffer', 'shading']);
    const off = await demo.canvas();
    // Obscurance 1 everywhere with AO on: Alchemy with r far below a pixel (the tests below show
    // it is exactly 1; GTAO's raw value there is its slices' quadrature, 1 only on average).
    await demo.call('setParams', { aoEnabled: true, technique: 'alchemy', radius: 1e-6 });
    const one = await demo.canvas();
    expect(Buffer.from(off.data).equals(Buffer.from(one.data))).toBe(true);
    // The AO views show the obscurance the frame uses: 1.
    await demo.call('setParams', { aoEnabled: false, technique: 'gtao', radius: 1, debugView: 'aoBlurred' });
    const view = await demo.canvas();
    const depth = await demo.target('depth');
    const shown: number[] = [];
    // Canvas rows run top-down, the depth target's bottom-up; background is drawn black.
    for (let y = 0; y < view.height; y++) for (let x = 0; x < view.width; x++) if (depth.data[((view.height - 1 - y) * view.width + x) * 4]! < 0) shown.push(view.data[(y * view.width + x) * 4]!);
    expect(shown.length).toBeGreaterThan(30000);
    expect(Math.min(...shown)).toBe(255);
  });
});

// Every property holds for both places the Alchemy samples can lie (schema: sampleSpace).
describe.each(schema.sampleSpace.options)('Alchemy AO, %s samples', (sampleSpace) => {
  it('leaves an open plane unoccluded: every pixel within 0.02 of 1, before and after the blur', async () => {
    const demo = await session.open({ scene: 'plane', technique: 'alchemy', sampleSpace });
    const depth = await demo.target('depth');
    for (const target of ['aoRaw', 'ao']) {
      const ao = foreground(await demo.target(target), depth);
      expect(ao.length).toBeGreaterThan(20000);
      expect(Math.min(...ao), target).toBeGreaterThan(0.98);
    }
  });

  it('darkens the room\'s inside corner by at least 0.15 against the open floor beside it', async () => {
    const demo = await session.open({ technique: 'alchemy', sampleSpace });
    const probes = await demo.call<Record<string, [number, number, number]>>('probes');
    const corner = await demo.call<[number, number]>('project', probes.corner);
    const floor = await demo.call<[number, number]>('project', probes.openFloor);
    for (const target of ['aoRaw', 'ao']) {
      const ao = await demo.target(target);
      const atCorner = sample(ao, corner[0], corner[1]);
      const atFloor = sample(ao, floor[0], floor[1]);
      expect(atFloor, `${target}: open floor`).toBeGreaterThan(0.95);
      expect(atFloor - atCorner, `${target}: corner ${atCorner.toFixed(3)} vs floor ${atFloor.toFixed(3)}`).toBeGreaterThanOrEqual(0.15);
    }
  });

  it('darkens the image as sigma rises', async () => {
    const demo = await session.open({ technique: 'alchemy', sampleSpace });
    const depth = await demo.target('depth');
    const means: number[] = [];
    for (const intensity of [0.1, 0.3, 0.6, 1.2]) {
      await demo.call('setParams', { intensity });
      means.push(mean(foreground(await demo.target('aoRaw'), depth)));
    }
    for (let i = 1; i < means.length; i++) expect(means[i]!, `means ${means.map((m) => m.toFixed(4)).join(' > ')}`).toBeLessThan(means[i - 1]! - 0.005);
  });

  it('returns exactly 1 everywhere when r is far below a pixel (every sample reads its own pixel), and refuses r = 0', async () => {
    const demo = await session.open({ radius: 1e-6, technique: 'alchemy', sampleSpace });
    const depth = await demo.target('depth');
    const ao = foreground(await demo.target('aoRaw'), depth);
    expect(ao.length).toBeGreaterThan(30000);
    expect(Math.min(...ao)).toBe(1);
    await expect(demo.call('setParams', { radius: 0 })).rejects.toThrow(/'radius' = 0 is outside \(0, inf\)/);
    expect((await demo.call<{ radius: number }>('params')).radius).toBe(1e-6);
  });

  it('renders the same image for the same seed and a different one for another', async () => {
    const demo = await session.open({ seed: 3, technique: 'alchemy', sampleSpace });
    const a = await demo.target('aoRaw');
    const b = await demo.target('aoRaw');
    await demo.call('setParams', { seed: 4 });
    const c = await demo.target('aoRaw');
    expect(Buffer.from(a.data.buffer).equals(Buffer.from(b.data.buffer))).toBe(true);
    expect(Buffer.from(a.data.buffer).equals(Buffer.from(c.data.buffer))).toBe(false);
  });
});

// GTAO's closed forms (shaders/gtao.frag.glsl, Jimenez et al. 2016 eq. 10): the visible arc's
// cosine-weighted integral is exact where the horizons are, so an open plane gives 1 and a point
// in a 90-degree crease 1/2, up to what the march and the depth buffer's precision miss.
describe('the slice estimators: GTAO, and the visibility bitmask where it shares a property', () => {
  // Both slice estimators (GTAO and the visibility bitmask, its wall held solid by a thickness of 4 r),
  // and each with its far steps on the depth MIP chain, whose points are real G-buffer points.
  for (const [label, technique, patch] of [
    ['gtao', 'gtao', {}],
    ['bitmask', 'bitmask', { thickness: 4 }],
    ['gtao, depth MIP chain', 'gtao', { depthMips: 'true' }],
    ['bitmask, depth MIP chain', 'bitmask', { thickness: 4, depthMips: 'true' }],
  ] as const) {
    it(`${label}: leaves an open plane at 1: the filtered visibility within 0.02 on 99.9% of pixels, its mean within 0.005`, async () => {
      // A pixel's two slices are a coarse quadrature of the integral over the slice angle (at
      // grazing angles one slice reads well above 1, the other below), so the raw value is not 1
      // pixel by pixel; over the 4 x 4 tile the slices are stratified, and the filter's average is.
      const demo = await session.open({ scene: 'plane', technique, ...patch });
      const depth = await demo.target('depth');
      const ao = foreground(await demo.target('ao'), depth);
      const raw = foreground(await demo.target('aoRaw'), depth);
      expect(ao.length).toBeGreaterThan(20000);
      const off = ao.filter((v) => Math.abs(v - 1) > 0.02).length;
      expect(off, `${off} of ${ao.length} pixels more than 0.02 from 1`).toBeLessThanOrEqual(ao.length / 1000);
      expect(Math.abs(mean(raw) - 1), `raw mean ${mean(raw).toFixed(4)}`).toBeLessThan(0.005);
    });

    it(`${label}: leaves an open plane at 1 at half resolution too: the half-size depth lies on the plane`, async () => {
      // The downsample keeps one texel of each 2 x 2 block; read back at the half-size texel's centre
      // with that texel's depth, a plane seen at a grazing angle became a zig-zag whose teeth the
      // horizon search counted as occluders (a few hundredths over the far floor).
      // The 4 pixels at the image's edge are left out: there the filter repeats the edge texel, so
      // its taps no longer balance the 4 x 4 tile's strata (a guard band removes that edge too).
      const demo = await session.open({ scene: 'plane', technique, ...patch, resolution: 'half' });
      const depth = await demo.target('depth');
      const image = await demo.target('ao');
      const ao: number[] = [];
      for (let y = 4; y < image.height - 4; y++) for (let x = 4; x < image.width - 4; x++) if (depth.data[4 * (y * image.width + x)]! < 0) ao.push(image.data[4 * (y * image.width + x)]!);
      expect(ao.length).toBeGreaterThan(20000);
      const off = ao.filter((v) => Math.abs(v - 1) > 0.02).length;
      expect(off, `${off} of ${ao.length} pixels more than 0.02 from 1`).toBeLessThanOrEqual(ao.length / 1000);
    });

    it(`${label}: gives 1/2 in a 90-degree crease (the analytic value of a wedge) and 1 a radius away, with the range and without`, async () => {
      // N = 64, 4 slices: the march's steps find the wall's horizon closely enough that what is
      // left is the horizon it misses between steps (the estimate converges to 1/2 from above).
      const demo = await session.open({ technique, samples: 64, slices: 4, ...patch });
      const probes = await demo.call<Record<string, [number, number, number]>>('loadCrease');
      // R = 1.4: full weight out to 1.05 r, so the wall counts as the truth's rays bounded at r see it.
      for (const range of [0, 1.4]) {
        await demo.call('setParams', { radius: 0.5, range });
        const raw = await demo.target('aoRaw');
        const ao = await demo.target('ao');
        // Along the crease, 5 mm out, over 40 pixels: every stratum of the tile.
        const along: number[] = [];
        for (let i = 0; i < 40; i++) {
          const [x, y] = await demo.call<[number, number]>('project', [-1 + i / 20, 0, 0.005]);
          along.push(sample(raw, x, y));
        }
        expect(Math.abs(mean(along) - 0.5), `R = ${range}: at the crease ${mean(along).toFixed(3)}`).toBeLessThan(0.04);
        const away = await demo.call<[number, number]>('project', probes.away);
        expect(sample(ao, away[0], away[1]), `R = ${range}: 3 m out`).toBeGreaterThan(0.98);
      }
    });

  }

  it('raises its estimate to gtaoPower pixel by pixel, so an open plane stays at 1', async () => {
    const demo = await session.open({ technique: 'gtao', radius: 0.5, filter: 'none', gtaoPower: 1 }, { width: 128, height: 96 });
    await demo.call('loadCrease');
    const plain = await demo.target('aoRaw');
    await demo.call('setParams', { gtaoPower: 2 });
    const squared = await demo.target('aoRaw');
    let worst = 0;
    let occluded = 0;
    for (let i = 0; i < plain.data.length; i += 4) {
      worst = Math.max(worst, Math.abs(squared.data[i]! - plain.data[i]! ** 2));
      if (plain.data[i]! < 0.9) occluded++;
    }
    expect(occluded, 'the crease is in view').toBeGreaterThan(100);
    expect(worst).toBeLessThan(1e-4);
    // The plane's raw values scatter about 1 (the slices' quadrature), and a power spreads that
    // scatter: at 1.5 the filter still brings it back to 1 (at 2, about 0.1% of pixels stray).
    const flat = await session.open({ scene: 'plane', technique: 'gtao', gtaoPower: 1.5 });
    const ao = foreground(await flat.target('ao'), await flat.target('depth'));
    const off = ao.filter((v) => Math.abs(v - 1) > 0.02).length;
    expect(off, `${off} of ${ao.length} pixels more than 0.02 from 1`).toBeLessThanOrEqual(ao.length / 1000);
  });

  it('rises monotonically from the crease: nearer the wall is never lighter', async () => {
    const demo = await session.open({ technique: 'gtao', radius: 0.5 });
    await demo.call('loadCrease');
    const ao = await demo.target('ao');
    const along: number[] = [];
    for (let i = 0; i <= 12; i++) {
      const [x, y] = await demo.call<[number, number]>('project', [0, 0, 0.02 + (0.6 * i) / 12]);
      along.push(sample(ao, x, y));
    }
    for (let i = 1; i < along.length; i++) expect(along[i]!, along.map((v) => v.toFixed(3)).join(' ')).toBeGreaterThanOrEqual(along[i - 1]! - 0.02);
    expect(along[along.length - 1]! - along[0]!).toBeGreaterThan(0.3);
  });

  // Both slice estimators: the bitmask's sectors come from the same steps (its wall 4 r thick).
  for (const [label, patch] of [
    ['gtao', { technique: 'gtao', gtaoPower: 1 }],
    ['bitmask', { technique: 'bitmask', thickness: 4 }],
  ] as const) {
    it(`${label}: at N = 16 finds the floor beside a crease lighter than its truth, and reaching past r brings it closer`, async () => {
      // The truth another way: a floor point a r from an unbounded wall, its rays bounded at r, is
      // hidden along the directions w with a / (sin theta cos phi) <= 1 (phi from the wall's normal
      // in the floor's plane), whose cosine-weighted share integrates to (acos a - a sqrt(1 - a^2)) / pi.
      const truth = (a: number) => 1 - (Math.acos(a) - a * Math.sqrt(1 - a * a)) / Math.PI;
      const demo = await session.open({ ...patch, radius: 0.5 });
      await demo.call('loadCrease');
      /** The mean signed error (ours - truth) over 40 pixels along the crease at each distance a r. */
      const errors = async (reach: number) => {
        await demo.call('setParams', { reach });
        const ao = await demo.target('ao');
        const out: number[] = [];
        for (const a of [0.3, 0.45, 0.6]) {
          const along: number[] = [];
          for (let i = 0; i < 40; i++) {
            const [x, y] = await demo.call<[number, number]>('project', [-1 + i / 20, 0, 0.5 * a]);
            along.push(sample(ao, x, y));
          }
          out.push(mean(along) - truth(a));
        }
        return out;
      };
      const paper = await errors(1);
      const reaching = await errors(1.25);
      const text = `reach 1: ${paper.map((e) => e.toFixed(3)).join(' ')}; reach 1.25: ${reaching.map((e) => e.toFixed(3)).join(' ')}`;
      // The farthest of 4 squared steps lies on average well inside r, so the wall's horizon comes
      // out low wherever the truth's longest rays reach it.
      for (const e of paper) expect(e, text).toBeGreaterThan(0.025);
      for (const [i, e] of reaching.entries()) expect(Math.abs(e), text).toBeLessThan(Math.min(0.02, paper[i]! / 2));
    });
  }
});

describe('slabs of a thickness (the visibility bitmask, GTAO)', () => {
  it('let light pass behind a thin pole: the wall beside it stays within 0.02 of its ray-traced value (1), where a height field darkens a halo', async () => {
    // r = 0.5; the pole, 4 cm wide, stands 0.6 (1.2 r) in front of the wall: no ray of length r
    // from the wall reaches it, so the truth is 1 on the whole wall. The range (R = 2) gives it
    // full weight in both estimators; the slabs' thickness is the pole's own (0.08 r).
    const demo = await session.open({ radius: 0.5 });
    await demo.call('loadPole', 0.6, 0.04);
    /** The mean obscurance of the wall pixels within 24 pixels of the pole in their row, over the middle half of the rows. */
    const besideThePole = async (patch: Record<string, unknown>) => {
      await demo.call('setParams', patch);
      const depth = await demo.target('depth');
      const ao = await demo.target('ao');
      const { width, height } = depth;
      const values: number[] = [];
      for (let y = Math.floor(height / 4); y < Math.floor((3 * height) / 4); y++) {
        const z = (x: number) => depth.data[(y * width + x) * 4]!;
        const pole: number[] = [];
        for (let x = 0; x < width; x++) if (z(x) > -3.8 && z(x) < 0) pole.push(x);
        if (!pole.length) continue;
        for (let x = 0; x < width; x++) {
          const near = Math.min(...pole.map((p) => Math.abs(p - x)));
          if (z(x) < -3.9 && near <= 24) values.push(ao.data[(y * width + x) * 4]!);
        }
      }
      return values;
    };
    const bitmask = await besideThePole({ technique: 'bitmask', thickness: 0.08 });
    const gtaoSlabs = await besideThePole({ technique: 'gtao', gtaoThickness: 0.08, gtaoThinCompensation: 0 });
    // GTAO's plain height field (no slabs, no thin occluder compensation): the slabs, on by
    // default, let light pass behind a pole as the bitmask's do, which is what they are for.
    const gtao = await besideThePole({ technique: 'gtao', gtaoThickness: 0, gtaoThinCompensation: 0 });
    expect(bitmask.length, 'wall pixels beside the pole').toBeGreaterThan(1000);
    expect(1 - mean(bitmask), `bitmask: mean ${mean(bitmask).toFixed(3)}`).toBeLessThanOrEqual(0.02);
    expect(1 - mean(gtaoSlabs), `gtao with slabs: mean ${mean(gtaoSlabs).toFixed(3)}`).toBeLessThanOrEqual(0.02);
    // The same scene is a fair test: GTAO's height field makes the pole a wall.
    expect(1 - mean(gtao), `gtao: mean ${mean(gtao).toFixed(3)}`).toBeGreaterThan(0.05);

  });
});
