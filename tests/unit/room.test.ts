import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { buildPlane, buildRoom, ROOM, ROOM_FILES, ROOM_HALF } from '../../src/scene/builtin.js';
import { parseObj } from '../../src/scene/obj.js';
import { toMtl, toObj } from '../../src/scene/procedural.js';
import { triangleCount } from '../../src/scene/mesh.js';
import { roomHeader, roomTexturePng } from '../../scripts/room-assets.js';
import { repoRoot } from '../../harness/paths.js';

const dir = join(repoRoot, 'public/models/room');

describe('the built-in room', () => {
  const mesh = buildRoom();

  it('is what scripts/generate-room.ts writes (run `npm run generate` after changing it)', () => {
    expect(readFileSync(join(dir, ROOM_FILES.obj), 'utf8')).toBe(toObj(mesh, ROOM_FILES.mtl, roomHeader));
    expect(readFileSync(join(dir, ROOM_FILES.mtl), 'utf8')).toBe(toMtl(mesh.materials, roomHeader));
    expect(readFileSync(join(dir, ROOM_FILES.floorTexture)).equals(roomTexturePng())).toBe(true);
  });

  it('reads back through the OBJ path with the same triangles and materials', () => {
    const loaded = parseObj({
      obj: readFileSync(join(dir, ROOM_FILES.obj), 'utf8'),
      objFile: ROOM_FILES.obj,
      mtl: [{ text: readFileSync(join(dir, ROOM_FILES.mtl), 'utf8'), file: ROOM_FILES.mtl }],
    });
    expect(triangleCount(loaded)).toBe(triangleCount(mesh));
    expect(loaded.materials.map((m) => m.name).sort()).toEqual(mesh.materials.map((m) => m.name).sort());
    expect(loaded.warnings).toEqual([]);
  });

  it('has unit normals facing out of every primitive', () => {
    for (let i = 0; i < mesh.normals.length; i += 3) expect(Math.hypot(mesh.normals[i]!, mesh.normals[i + 1]!, mesh.normals[i + 2]!)).toBeCloseTo(1, 5);
    // Each triangle's winding agrees with its vertex normals (counter-clockwise front faces).
    let disagree = 0;
    let total = 0;
    for (const group of mesh.groups) {
      for (let t = 0; t < group.indices.length; t += 3) {
        const [a, b, c] = [group.indices[t]!, group.indices[t + 1]!, group.indices[t + 2]!];
        const p = (k: number, c2: number) => mesh.positions[k * 3 + c2]!;
        const e1 = [p(b, 0) - p(a, 0), p(b, 1) - p(a, 1), p(b, 2) - p(a, 2)];
        const e2 = [p(c, 0) - p(a, 0), p(c, 1) - p(a, 1), p(c, 2) - p(a, 2)];
        const n = [e1[1]! * e2[2]! - e1[2]! * e2[1]!, e1[2]! * e2[0]! - e1[0]! * e2[2]!, e1[0]! * e2[1]! - e1[1]! * e2[0]!];
        const vn = [0, 1, 2].map((c2) => mesh.normals[a * 3 + c2]! + mesh.normals[b * 3 + c2]! + mesh.normals[c * 3 + c2]!);
        const d = n[0]! * vn[0]! + n[1]! * vn[1]! + n[2]! * vn[2]!;
        if (Math.hypot(...n) > 1e-9) {
          total++;
          if (d <= 0) disagree++;
        }
      }
    }
    expect(total).toBeGreaterThan(5000);
    expect(disagree).toBe(0);
  });

  it('puts its corner probe in the floor-wall crease and its open-floor probe clear of it', () => {
    expect(ROOM.probes.corner![2]).toBeCloseTo(-ROOM_HALF, 1);
    expect(ROOM.probes.openFloor![1]).toBe(0);
    expect(ROOM.probes.openFloor![2] - -ROOM_HALF).toBeGreaterThan(1.5);
  });

  it('the plane is one flat quad facing up', () => {
    const plane = buildPlane();
    expect(triangleCount(plane)).toBe(2);
    for (let i = 0; i < plane.normals.length; i += 3) expect(plane.normals[i + 1]).toBeCloseTo(1, 6);
  });
});
