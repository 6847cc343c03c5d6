/**
 * The study's scenes and views (and the tests' that run on the same scenes): the built-in room always, and with ../shared/models beside the
 * checkout the real scenes (Cornell box, Sibenik, Dabrovic Sponza, bunny, teapot, dragon), each
 * with three orbit cameras, outside the objects or inside the buildings.
 */
import { existsSync, readFileSync } from 'node:fs';
import { join } from 'node:path';
import { buildRoom } from '../src/scene/builtin.js';
import type { MeshData } from '../src/scene/mesh.js';
import { parseObj } from '../src/scene/obj.js';
import { parsePly } from '../src/scene/ply.js';
import { sharedModelsDir } from './paths.js';

export interface SceneSpec {
  name: string;
  /** Demo query that shows it. */
  query: Record<string, string>;
  mesh: () => MeshData;
  /**
   * Sampling radius in scene units; omitted, a tenth of the bounding sphere's radius (rounded to
   * two significant digits), so every scene is sampled at the same relative scale.
   */
  radius?: number;
  /** The views the study takes: orbit angles, and the distance as a multiple of the bounding radius (2.2 = the demo's framing; below 1 = inside). */
  cameras: { azimuth: number; elevation: number; distance?: number }[];
}

const OUTSIDE = [{ azimuth: 30, elevation: 25 }, { azimuth: -60, elevation: 12 }, { azimuth: 150, elevation: 35 }];
/** The interiors' cameras: orbit angles, and the distance as a fraction of the bounding radius. */
export const INSIDE_CAMERAS = [{ azimuth: 90, elevation: 8, distance: 0.35 }, { azimuth: -30, elevation: 15, distance: 0.25 }, { azimuth: 200, elevation: 5, distance: 0.3 }];

export const ROOM_SCENE: SceneSpec = { name: 'room', query: {}, mesh: buildRoom, radius: 1, cameras: [{ azimuth: 28, elevation: 30 }, { azimuth: -35, elevation: 22 }, { azimuth: 140, elevation: 40 }] };

/** A scene from ../shared/models, or undefined (with a warning) when its file is not there. */
function sharedScene(name: string, folder: string, file: string, mtl: string | undefined, cameras: SceneSpec['cameras'], radius?: number): SceneSpec | undefined {
  const shared = sharedModelsDir();
  const path = shared && existsSync(join(shared, folder, file)) ? join(shared, folder, file) : undefined;
  if (!path) {
    console.warn(`[skip] ${name}: ${folder}/${file} not found in ../shared/models`);
    return undefined;
  }
  const mtlPath = mtl && existsSync(join(shared!, folder, mtl)) ? join(shared!, folder, mtl) : undefined;
  const mesh = file.endsWith('.ply')
    ? () => parsePly(readFileSync(path, 'utf8'), file)
    : () => parseObj({ obj: readFileSync(path, 'utf8'), objFile: file, mtl: mtlPath ? [{ text: readFileSync(mtlPath, 'utf8'), file: mtl! }] : [] });
  return { name, query: { obj: `/@fs${path}` }, mesh, ...(radius !== undefined ? { radius } : {}), cameras };
}

/** Every scene the study can take: the room only with `quick`. */
export function studyScenes(quick: boolean): SceneSpec[] {
  if (quick) return [ROOM_SCENE];
  const shared = [
    sharedScene('cornell_box', 'cornell_box', 'CornellBox-Original.obj', 'CornellBox-Original.mtl', [{ azimuth: 0, elevation: 10 }, { azimuth: 25, elevation: 25 }, { azimuth: -20, elevation: 5 }], 0.25),
    sharedScene('sibenik', 'sibenik', 'sibenik.obj', 'sibenik.mtl', INSIDE_CAMERAS),
    sharedScene('sponza', 'dabrovic_sponza', 'sponza.obj', undefined, INSIDE_CAMERAS),
    sharedScene('bunny', 'bunny', 'stanford-bunny.obj', undefined, OUTSIDE),
    sharedScene('teapot', 'teapot', 'teapot.obj', undefined, OUTSIDE),
    sharedScene('dragon', 'dragon', 'dragon_vrip_res2.ply', undefined, OUTSIDE),
  ];
  return [ROOM_SCENE, ...shared.filter((scene): scene is SceneSpec => scene !== undefined)];
}

/** Views the auto-tune trains on (the studies use them too); the last camera of each scene is held out. */
export const isTraining = (scene: SceneSpec, camera: number) => camera < scene.cameras.length - 1;
