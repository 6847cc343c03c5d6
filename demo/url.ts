/**
 * The demo's URL: the view state (the library's settings and camera, `stateFromQuery`) plus the
 * demo's own: ?scene=room|plane, ?obj=URL to load a model, and ?test&frames=N&w=256&h=256 for
 * headless tests.
 */
import { type Params } from 'alchemy-ao';
import { stateFromQuery, stateToQuery, type OrbitState } from 'alchemy-ao/scene';
import { DEMO_SCENES, demoSettings, type DemoScene } from './settings.js';

export interface DemoOptions {
  /** Headless test mode: fixed size, no animation loop, window.alchemyTest exposed. */
  test: boolean;
  /** Frames rendered before the page reports ready (test mode). */
  frames: number;
  width: number;
  height: number;
  /** The built-in scene shown first. */
  scene: DemoScene;
  /** An OBJ URL to load instead of the built-in scene. */
  obj?: string;
}

const SWITCHES = new Set(['test', 'frames', 'w', 'h', 'obj', 'scene']);

/** The query that reopens this view (settings, camera and the built-in scene when not the default). */
export function toQuery(params: Params, orbit?: OrbitState, scene: DemoScene = demoSettings.scene.value): string {
  const state = stateToQuery(params, orbit);
  return scene === demoSettings.scene.value ? state : [state, `scene=${scene}`].filter(Boolean).join('&');
}

/** The test page's most frames (each is drawn before the page answers) and its largest side, in pixels. */
export const MAX_TEST_FRAMES = 1000;
export const MAX_TEST_SIZE = 4096;

/** Reads settings, the camera and switches from a query string; problems come back as messages. */
export function parseQuery(search: string): { patch: Partial<Params>; orbit?: OrbitState; options: DemoOptions; problems: string[] } {
  const state = stateFromQuery(search, SWITCHES);
  const query = new URLSearchParams(search);
  /** A positive integer switch, at most `max`: a larger one is refused with a message (the page must not freeze on ?frames=1e9). */
  const int = (key: string, fallback: number, max: number) => {
    if (!query.has(key)) return fallback;
    const value = Number(query.get(key));
    if (!Number.isInteger(value) || value <= 0) return fallback;
    if (value > max) {
      state.problems.push(`URL: ${key}=${query.get(key)} is more than ${max}; using ${max}`);
      return max;
    }
    return value;
  };
  const asked = query.get('scene');
  let scene: DemoScene = demoSettings.scene.value;
  if (asked !== null) {
    if ((DEMO_SCENES as readonly string[]).includes(asked)) scene = asked as DemoScene;
    else state.problems.push(`URL: scene '${asked}' is not one of ${DEMO_SCENES.map((s) => `'${s}'`).join(', ')}`);
  }
  const obj = query.get('obj');
  return {
    ...state,
    options: { test: query.has('test'), frames: int('frames', 1, MAX_TEST_FRAMES), width: int('w', 256, MAX_TEST_SIZE), height: int('h', 256, MAX_TEST_SIZE), scene, ...(obj ? { obj } : {}) },
  };
}
