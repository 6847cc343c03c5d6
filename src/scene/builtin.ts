/**
 * The built-in scenes. The room is generated here and written to public/models/room/ by
 * scripts/generate-room.ts (so the demo loads it through the OBJ path like any other model);
 * the plane is built in memory. Each comes with its default orbit and, for tests, named world-
 * space probe points whose expected obscurance is known.
 */
import type { MaterialData, MeshData } from './mesh.js';
import type { OrbitState } from './camera.js';
import { MeshBuilder } from './procedural.js';

export interface BuiltinScene {
  orbit: OrbitState;
  /** World-space points the tests read: each scene says what they should show. */
  probes: Record<string, [number, number, number]>;
}

/** Half the room's floor edge, in metres. */
export const ROOM_HALF = 6;
/** Wall height, in metres. */
export const ROOM_WALL = 4;

export const ROOM: BuiltinScene = {
  orbit: { target: [0, 1.2, -1.5], distance: 14, azimuth: 28, elevation: 30, fovY: 50 },
  probes: {
    // Where the floor meets the back wall, clear of every object: an inside corner.
    corner: [0.6, 0.03, -ROOM_HALF + 0.03],
    // Open floor 1.6 m in front of it: farther than the 0.5 m radius from any wall or object.
    openFloor: [0.6, 0, -ROOM_HALF + 1.6],
  },
};

export const ROOM_FILES = { obj: 'room.obj', mtl: 'room.mtl', floorTexture: 'floor.png' } as const;

const material = (name: string, diffuse: [number, number, number], specular = 0.05, shininess = 16, diffuseMap?: string): MaterialData => ({
  name,
  diffuse,
  specular,
  shininess,
  ...(diffuseMap ? { diffuseMap } : {}),
});

/** The default room: floor, three walls, boxes, columns, a sphere and a torus knot. */
export function buildRoom(): MeshData {
  const b = new MeshBuilder('room');
  const floor = b.material(material('floor', [0.85, 0.85, 0.85], 0.1, 32, ROOM_FILES.floorTexture));
  const wall = b.material(material('wall', [0.78, 0.76, 0.72]));
  const red = b.material(material('box_red', [0.7, 0.22, 0.18], 0.2, 48));
  const blue = b.material(material('box_blue', [0.2, 0.35, 0.7], 0.2, 48));
  const stone = b.material(material('column', [0.75, 0.72, 0.66], 0.05, 12));
  const gold = b.material(material('sphere', [0.85, 0.65, 0.25], 0.5, 96));
  const green = b.material(material('knot', [0.25, 0.6, 0.35], 0.3, 64));

  const h = ROOM_HALF;
  // Floor, facing up; UVs one tile per 2 m, so they run to +-3 and need REPEAT.
  b.quad(floor, [-h, 0, h], [2 * h, 0, 0], [0, 0, -2 * h], 0.5);
  // Back, left and right walls facing into the room; the front and the top stay open for the camera.
  b.quad(wall, [-h, 0, -h], [2 * h, 0, 0], [0, ROOM_WALL, 0]);
  b.quad(wall, [-h, 0, h], [0, 0, -2 * h], [0, ROOM_WALL, 0]);
  b.quad(wall, [h, 0, -h], [0, 0, 2 * h], [0, ROOM_WALL, 0]);

  // A stack of two boxes near the back-left corner: contact creases and a step.
  b.box(red, [-3.4, 0.8, -3.6], [0.8, 0.8, 0.8], 12);
  b.box(blue, [-3.3, 2.1, -3.5], [0.5, 0.5, 0.5], 40);
  // A low, wide box against the right wall: a long crease along the wall and the floor.
  b.box(blue, [h - 0.6, 0.3, 0.5], [0.6, 0.3, 1.4], 0);
  // A small box turned on the open floor.
  b.box(red, [2.2, 0.35, 2.2], [0.35, 0.35, 0.35], 30);
  // Columns: round, standing on the floor, one close to the left wall for a narrow gap.
  b.cylinder(stone, [-4.9, 0, 0.5], 0.4, ROOM_WALL);
  b.cylinder(stone, [3.6, 0, -4.2], 0.4, ROOM_WALL);
  // A sphere resting on the floor: a point of contact with a soft ring of obscurance.
  b.sphere(gold, [2.8, 1, -1.6], 1);
  // A torus knot hovering just above the floor: self-occlusion and a contact shadow.
  b.torusKnot(green, [-0.8, 1.15, -0.2], 1.5, 0.28);
  return b.build();
}

export const PLANE: BuiltinScene = {
  orbit: { target: [0, 0, 0], distance: 8, azimuth: 20, elevation: 35, fovY: 50 },
  probes: { centre: [0, 0, 0] },
};

/** An open 40 m x 40 m plane at y = 0: nothing occludes it, so AO must be 1 everywhere. */
export function buildPlane(): MeshData {
  const b = new MeshBuilder('plane');
  const grey = b.material(material('plane', [0.8, 0.8, 0.8], 0.05, 16));
  b.quad(grey, [-20, 0, 20], [40, 0, 0], [0, 0, -40], 0.5);
  return b.build();
}

/**
 * A 90-degree crease: the floor y = 0 meeting the wall z = 0 (facing +z), each 40 m wide. The
 * cosine-weighted visibility of a floor point at the crease is exactly 1/2 (the wall hides half
 * of its cosine-weighted hemisphere), and it rises to 1 a radius away.
 */
export function buildCrease(): MeshData {
  const b = new MeshBuilder('crease');
  const grey = b.material(material('crease', [0.8, 0.8, 0.8], 0.05, 16));
  b.quad(grey, [-20, 0, 20], [40, 0, 0], [0, 0, -20], 0.5);
  b.quad(grey, [-20, 0, 0], [40, 0, 0], [0, 20, 0], 0.5);
  return b.build();
}

/** The crease's framing, and probes on the floor 2 cm and 3 m from the wall. */
export const CREASE: BuiltinScene = {
  orbit: { target: [0, 0.5, 1], distance: 7, azimuth: 15, elevation: 30, fovY: 50 },
  probes: { crease: [0, 0, 0.02], away: [0, 0, 3] },
};

/**
 * A wall with a thin pole standing in front of it: the wall is the plane z = 0 facing +z, the
 * pole a square column `width` wide whose back face lies `gap` in front of the wall. Farther from
 * the wall than r, the pole occludes none of it for the ray-traced truth (whose rays stop at r),
 * yet on screen it stands beside wall pixels: what a screen-space estimator darkens there is halo.
 */
export function buildPole(gap: number, width: number): MeshData {
  const b = new MeshBuilder('pole');
  const grey = b.material(material('pole', [0.8, 0.8, 0.8], 0.05, 16));
  b.quad(grey, [-10, -10, 0], [20, 0, 0], [0, 20, 0], 0.5);
  b.box(grey, [0, 0, gap + width / 2], [width / 2, 3, width / 2]);
  return b.build();
}

/** The pole's framing: head-on, from 4 m in front of the wall. */
export const POLE: BuiltinScene = {
  orbit: { target: [0, 0, 0], distance: 4, azimuth: 0, elevation: 0, fovY: 40 },
  probes: {},
};

/**
 * The room's moving object: a 1 m cube that slides along the back wall, 0.3 m from it, for
 * temporal accumulation to follow (its motion vectors) and for the study to score against a
 * ray-traced truth per frame (a trail left behind shows up there as error). Built at the origin;
 * `moverModel` places it at a time.
 */
export function buildMover(): MeshData {
  const b = new MeshBuilder('mover');
  const orange = b.material(material('mover', [0.85, 0.45, 0.15], 0.2, 48));
  b.box(orange, [0, 0.5, 0], [0.5, 0.5, 0.5]);
  return b.build();
}

/** Seconds the mover takes to cross the room and come back. */
export const MOVER_PERIOD = 8;

/**
 * The mover's model matrix at `seconds` (column-major, written into `out`): across x in [-1.5, 1.5]
 * and back along the back wall (clear of the boxes and the column there), turning slowly about y, so both its faces and its contact with
 * floor and wall move.
 */
export function moverModel<T extends { [index: number]: number }>(seconds: number, out: T = new Float32Array(16) as unknown as T): T {
  const phase = (2 * Math.PI * seconds) / MOVER_PERIOD;
  const x = 1.5 * Math.sin(phase);
  const z = -ROOM_HALF + 0.3 + 0.5 * Math.SQRT2;
  const yaw = 0.25 * phase;
  const c = Math.cos(yaw);
  const s = Math.sin(yaw);
  const m = [c, 0, -s, 0, 0, 1, 0, 0, s, 0, c, 0, x, 0, z, 1];
  for (let i = 0; i < 16; i++) out[i] = m[i]!;
  return out;
}

/**
 * Scenes where an occluder stands between the view vector and the surface normal (the overhang a
 * slice estimator must not mirror about the normal), for the horizon tests: each is a floor at
 * y = 0 with something over or beside it, seen from in front and above, framed on the contact.
 * `buildAnalytic` builds one by name; each one's orbit and probes are in ANALYTIC.
 */
export type AnalyticScene = 'overhang' | 'arch' | 'sphere' | 'step';

/** The analytic scenes' framings, and a probe on the floor where each one's occluder overhangs it. */
export const ANALYTIC: Record<AnalyticScene, BuiltinScene> = {
  // A 2 m x 2 m slab 0.1 m thick, its underside 0.5 m over the floor: seen from the front and above,
  // its front edge lies between the eye's ray and the normal of the floor under it.
  overhang: { orbit: { target: [0, 0.3, 0.6], distance: 4.5, azimuth: 10, elevation: 28, fovY: 50 }, probes: { under: [0, 0, 0.5] } },
  // Two 0.4 m pillars 1.6 m apart under a 0.3 m lintel 1.2 m up.
  arch: { orbit: { target: [0, 0.6, 0], distance: 4.5, azimuth: 20, elevation: 22, fovY: 50 }, probes: { under: [0, 0, 0] } },
  // A sphere of radius 0.5 resting on the floor: its lower half overhangs the floor around the contact.
  sphere: { orbit: { target: [0, 0.35, 0], distance: 3.5, azimuth: 15, elevation: 30, fovY: 50 }, probes: { contact: [0, 0, 0.55] } },
  // A 0.4 m step: the floor z > 0 at y = 0, the tread z < 0 at y = 0.4, the riser at z = 0 facing +z.
  step: { orbit: { target: [0, 0.2, 0.3], distance: 4, azimuth: 25, elevation: 30, fovY: 50 }, probes: { foot: [0, 0, 0.05] } },
};

/** The analytic scene `name` (ANALYTIC says what each holds). */
export function buildAnalytic(name: AnalyticScene): MeshData {
  const b = new MeshBuilder(name);
  const grey = b.material(material(name, [0.8, 0.8, 0.8], 0.05, 16));
  if (name === 'step') {
    b.quad(grey, [-20, 0, 20], [40, 0, 0], [0, 0, -20], 0.5);
    b.quad(grey, [-20, 0, 0], [40, 0, 0], [0, 0.4, 0], 0.5);
    b.quad(grey, [-20, 0.4, 0], [40, 0, 0], [0, 0, -20], 0.5);
    return b.build();
  }
  b.quad(grey, [-20, 0, 20], [40, 0, 0], [0, 0, -40], 0.5);
  if (name === 'overhang') b.box(grey, [0, 0.55, 0], [1, 0.05, 1]);
  if (name === 'arch') {
    b.box(grey, [-1, 0.6, 0], [0.2, 0.6, 0.2]);
    b.box(grey, [1, 0.6, 0], [0.2, 0.6, 0.2]);
    b.box(grey, [0, 1.35, 0], [1.2, 0.15, 0.2]);
  }
  if (name === 'sphere') b.sphere(grey, [0, 0.5, 0], 0.5, 48, 96);
  return b.build();
}
