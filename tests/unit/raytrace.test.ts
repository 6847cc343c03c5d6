/**
 * The ray-traced reference against geometry whose ambient occlusion is known in closed form:
 * an open plane is unoccluded (AO = 1 exactly); a point in a 90-degree crease sees half its
 * cosine-weighted hemisphere (AO = 1/2); under an infinite ceiling at height h with rays bounded
 * at r > h, a ray escapes when cos(theta) < h / r, and cos^2 is uniform for cosine-weighted
 * directions, so AO = (h / r)^2. With the Alchemy falloff rho(t) = u t / max(u, t)^2 and h > u, a
 * ray at cos(theta) = c hits at t = h / c and occludes u c / h, so with s = c^2 uniform,
 * AO = 1 - (u / h) * integral over s from (h/r)^2 to 1 of sqrt(s) = 1 - (2u / 3h) (1 - (h / r)^3).
 */
import { describe, expect, it } from 'vitest';
import { buildBvh, traceAO, traceBoth } from '../../harness/truth/raytrace.js';

/** A square of half-size `half` centred at `c`, spanned by axes u and v. */
function quad(c: number[], u: number[], v: number[], half: number, base: number) {
  const corner = (su: number, sv: number) => [0, 1, 2].map((k) => c[k]! + (u[k]! * su + v[k]! * sv) * half);
  return { positions: [...corner(-1, -1), ...corner(1, -1), ...corner(1, 1), ...corner(-1, 1)], indices: [base, base + 1, base + 2, base, base + 2, base + 3] };
}

function geometry(...quads: ReturnType<typeof quad>[]) {
  return { positions: Float32Array.from(quads.flatMap((q) => q.positions)), indices: Uint32Array.from(quads.flatMap((q) => q.indices)) };
}

const floor = (base = 0) => quad([0, 0, 0], [1, 0, 0], [0, 0, 1], 50, base);
const up = [0, 1, 0];

describe('ray-traced ambient occlusion', () => {
  it('is exactly 1 on an open plane, and NaN on background', () => {
    const bvh = buildBvh(geometry(floor()));
    const points = Float32Array.from([0, 0, 0, 3, 0, -2, NaN, 0, 0, -7, 0, 5]);
    const normals = Float32Array.from([...up, ...up, ...up, ...up]);
    const { ao, standardError } = traceAO(bvh, points, normals, { radius: 2, rays: 256, seed: 1 });
    expect(Array.from(ao)).toEqual([1, 1, NaN, 1]);
    expect(standardError).toBe(0);
  });

  it('is 1/2 in a 90-degree crease, within its reported standard error', () => {
    const wall = quad([0, 0, 0], [1, 0, 0], [0, 1, 0], 50, 4); // the plane z = 0, facing +z
    const bvh = buildBvh(geometry(floor(), wall));
    const points = Float32Array.from([0, 0, 1e-3, 5, 0, 1e-3]);
    const normals = Float32Array.from([...up, ...up]);
    const { ao, standardError } = traceAO(bvh, points, normals, { radius: 10, rays: 4096, seed: 2 });
    for (const value of ao) expect(Math.abs(value - 0.5)).toBeLessThan(4 * standardError + 2e-3);
  });

  it('is (h / r)^2 under a ceiling at height h with rays bounded at r', () => {
    const ceiling = quad([0, 0.5, 0], [1, 0, 0], [0, 0, 1], 50, 4);
    const bvh = buildBvh(geometry(floor(), ceiling));
    const points = Float32Array.from([0, 0, 0, 2, 0, 3]);
    const normals = Float32Array.from([...up, ...up]);
    for (const radius of [1, 2]) {
      const { ao, standardError } = traceAO(bvh, points, normals, { radius, rays: 4096, seed: 3 });
      for (const value of ao) expect(Math.abs(value - (0.5 / radius) ** 2), `r = ${radius}`).toBeLessThan(4 * standardError + 2e-3);
    }
  });

  it("is 1 - (2u / 3h)(1 - (h / r)^3) under that ceiling with the Alchemy falloff", () => {
    const ceiling = quad([0, 0.5, 0], [1, 0, 0], [0, 0, 1], 50, 4);
    const bvh = buildBvh(geometry(floor(), ceiling));
    const points = Float32Array.from([0, 0, 0, 2, 0, 3]);
    const normals = Float32Array.from([...up, ...up]);
    const radius = 2;
    const u = radius / 10;
    const expected = 1 - ((2 * u) / (3 * 0.5)) * (1 - (0.5 / radius) ** 3);
    const { ao, standardError } = traceAO(bvh, points, normals, { radius, rays: 4096, seed: 5, falloff: 'alchemy' });
    expect(standardError).toBeGreaterThan(0);
    for (const value of ao) expect(Math.abs(value - expected)).toBeLessThan(4 * standardError + 2e-3);
    // An open plane stays exactly 1: the falloff only weighs hits.
    const open = traceAO(buildBvh(geometry(floor())), points, normals, { radius, rays: 64, seed: 5, falloff: 'alchemy' });
    expect(Array.from(open.ao)).toEqual([1, 1]);
  });

  it('is the same for the same seed, whatever range of points is traced', () => {
    const bvh = buildBvh(geometry(floor(), quad([0, 0.5, 0], [1, 0, 0], [0, 0, 1], 50, 4)));
    const points = Float32Array.from({ length: 30 }, (_, i) => (i % 3 === 1 ? 0 : i * 0.1));
    const normals = Float32Array.from({ length: 30 }, (_, i) => (i % 3 === 1 ? 1 : 0));
    const whole = traceAO(bvh, points, normals, { radius: 1, rays: 64, seed: 4 }).ao;
    const second = traceAO(bvh, points, normals, { radius: 1, rays: 64, seed: 4 }, 5, 10).ao;
    expect(Array.from(second)).toEqual(Array.from(whole.subarray(5, 10)));
  });

  it('traces both truths from the same rays: the falloff only lightens, and only where a ray hit', () => {
    const bvh = buildBvh(geometry(floor(), quad([0, 0.5, 0], [1, 0, 0], [0, 0, 1], 50, 4)));
    const points = Float32Array.from({ length: 30 }, (_, i) => (i % 3 === 1 ? 0 : i * 0.1));
    const normals = Float32Array.from({ length: 30 }, (_, i) => (i % 3 === 1 ? 1 : 0));
    const options = { radius: 1, rays: 64, seed: 4 };
    const both = traceBoth(bvh, points, normals, options);
    // rho(t) <= 1 for every hit, so the weighed obscurance is never below the plain one.
    for (let i = 0; i < both.none.ao.length; i++) {
      expect(both.alchemy.ao[i]!).toBeGreaterThanOrEqual(both.none.ao[i]!);
      if (both.none.ao[i] === 1) expect(both.alchemy.ao[i]).toBe(1);
      else expect(both.alchemy.ao[i]!).toBeLessThan(1);
    }
    expect(Math.min(...both.none.ao)).toBeLessThan(1);
  });
});
