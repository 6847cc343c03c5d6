/**
 * The ray tracer's CPU side: the BVH packing keeps every triangle exactly once and its walk finds
 * what three-mesh-bvh's own raycast finds; the rays the shader draws are cosine-distributed
 * (mean cos theta 2/3, mean cos^2 theta 1/2) and spread over the hemisphere; bad geometry is
 * refused by name.
 */
import { DoubleSide, Ray, Vector3 } from 'three';
import { describe, expect, it } from 'vitest';
import { buildBvh } from '../../harness/truth/raytrace.js';
import { createRandom } from '../../src/sampling/prng.js';
import { buildRoom } from '../../src/scene/builtin.js';
import { meshGeometry, packBvh, type PackedBvh } from '../../src/techniques/raytraced/bvh.js';
import { cosineDirection, occluded, pixelShift, rayPoint } from '../../src/techniques/raytraced/reference.js';

/** Each leaf's triangles, as sorted vertex triples rounded to 1e-5, and how many leaves hold each. */
function leafTriangles(bvh: PackedBvh): string[] {
  const out: string[] = [];
  const stack = [0];
  while (stack.length) {
    const node = stack.pop()!;
    const a = bvh.nodes[node * 8 + 3]!;
    if (a >= 0) {
      stack.push(a, node + 1);
      continue;
    }
    const first = bvh.nodes[node * 8 + 7]!;
    for (let t = first; t < first - a; t++) {
      const k = t * 12;
      const v0 = [bvh.triangles[k]!, bvh.triangles[k + 1]!, bvh.triangles[k + 2]!];
      const v1 = v0.map((v, c) => v + bvh.triangles[k + 4 + c]!);
      const v2 = v0.map((v, c) => v + bvh.triangles[k + 8 + c]!);
      out.push(triangleKey([v0, v1, v2]));
    }
  }
  return out.sort();
}

const triangleKey = (vertices: number[][]) => vertices.map((v) => v.map((c) => c.toFixed(4)).join(',')).sort().join('|');

describe('packBvh', () => {
  const room = buildRoom();
  const geometry = meshGeometry(room);
  const bvh = packBvh(geometry);

  it('keeps every triangle of the mesh exactly once among its leaves', () => {
    const expected: string[] = [];
    for (let t = 0; t < geometry.indices.length; t += 3) {
      expected.push(triangleKey([0, 1, 2].map((k) => Array.from(room.positions.subarray(geometry.indices[t + k]! * 3, geometry.indices[t + k]! * 3 + 3)))));
    }
    expect(bvh.triangleCount).toBe(expected.length);
    expect(leafTriangles(bvh)).toEqual(expected.sort());
    expect(bvh.depth).toBeGreaterThan(1);
  });

  it("walks to the same answer as three-mesh-bvh's own raycast, for rays from inside the room and beyond it", () => {
    const theirs = buildBvh({ positions: room.positions, indices: geometry.indices as Uint32Array });
    const random = createRandom(5);
    const ray = new Ray();
    let hits = 0;
    let disagreements = 0;
    for (let i = 0; i < 4000; i++) {
      const o: [number, number, number] = [(random() - 0.5) * 16, random() * 5, (random() - 0.5) * 16];
      const d = new Vector3(random() - 0.5, random() - 0.5, random() - 0.5).normalize();
      const tMax = 0.1 + random() * 4;
      ray.origin.set(...o);
      ray.direction.copy(d);
      const hit = theirs.raycastFirst(ray, DoubleSide, 0, tMax);
      const ours = occluded(bvh, o, [d.x, d.y, d.z], tMax);
      if (hit) hits++;
      // A hit within a hair of tMax or of a triangle's edge may round either way.
      if (ours !== (hit !== null) && !(hit && Math.abs(hit.distance - tMax) < 1e-4)) disagreements++;
    }
    expect(hits).toBeGreaterThan(400);
    expect(disagreements).toBeLessThanOrEqual(2);
  });

  it('moves each part to world space by its matrix', () => {
    const triangle = { positions: [0, 0, 0, 1, 0, 0, 0, 1, 0], indices: [0, 1, 2] };
    const moved = packBvh([triangle, { ...triangle, matrix: [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 5, 1] }]);
    expect(moved.triangleCount).toBe(2);
    expect(moved.bounds.min[2]).toBeCloseTo(0, 5);
    expect(moved.bounds.max[2]).toBeCloseTo(5, 5);
    expect(occluded(moved, [0.2, 0.2, 4], [0, 0, 1], 2)).toBe(true);
    expect(occluded(moved, [0.2, 0.2, 5.5], [0, 0, 1], 2)).toBe(false);
  });

  it('refuses an index past the vertices, a position that is not finite, and no triangles, by name', () => {
    expect(() => packBvh({ positions: [0, 0, 0, 1, 0, 0, 0, 1, 0], indices: [0, 1, 7] })).toThrow(/part 0, index 2 is 7, outside its 3 vertices/);
    expect(() => packBvh({ positions: [0, 0, 0, 1, 0, 0, 0, 1, 0], indices: [0, 1, 1.5] })).toThrow(/index 2 is 1.5/);
    expect(() => packBvh({ positions: [0, 0, NaN, 1, 0, 0, 0, 1, 0], indices: [0, 1, 2] })).toThrow(/vertex 0 is not finite/);
    expect(() => packBvh({ positions: [], indices: [] })).toThrow(/holds no triangles/);
    expect(() => packBvh({ positions: [0, 0, 0, 1], indices: [0, 0, 0] })).toThrow(/not a multiple of 3/);
  });
});

describe("the shader's rays", () => {
  it('are cosine-distributed about the normal: mean cos theta 2/3, mean cos^2 theta 1/2, and the tangent plane evenly covered', () => {
    for (const n of [[0, 0, 1], [0, 0, -1], [0.6, 0, 0.8], [0, 1, 0], [-0.48, 0.6, -0.64]] as [number, number, number][]) {
      const shift = pixelShift(17, 23);
      let c1 = 0;
      let c2 = 0;
      const count = 4096;
      // The tangential part's mean: zero for a distribution symmetric about n.
      const tangential = [0, 0, 0];
      for (let i = 0; i < count; i++) {
        const w = cosineDirection(n, rayPoint(shift, i));
        const c = w[0] * n[0] + w[1] * n[1] + w[2] * n[2];
        expect(Math.hypot(...w)).toBeCloseTo(1, 6);
        expect(c).toBeGreaterThanOrEqual(0);
        c1 += c;
        c2 += c * c;
        for (let k = 0; k < 3; k++) tangential[k]! += w[k]! - c * n[k]!;
      }
      expect(c1 / count, String(n)).toBeCloseTo(2 / 3, 2);
      expect(c2 / count, String(n)).toBeCloseTo(1 / 2, 2);
      for (const t of tangential) expect(Math.abs(t / count), String(n)).toBeLessThan(0.01);
    }
  });

  it("take each pixel's own points: neighbouring pixels' first rays are not the same", () => {
    const first = new Set<string>();
    for (let x = 0; x < 8; x++) for (let y = 0; y < 8; y++) first.add(rayPoint(pixelShift(x, y), 0).map((v) => v.toFixed(3)).join());
    expect(first.size).toBe(64);
  });
});
