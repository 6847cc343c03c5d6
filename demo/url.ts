/**
 * The demo's URL: the view state (src/url-state.ts: settings and camera) plus the demo's own
 * switches: ?test&frames=N&w=256&h=256 for headless tests, and ?obj=URL to load a model.
 */
import type { Params } from '../src/params.js';
import type { OrbitState } from '../src/scene/camera.js';
import { stateFromQuery, stateToQuery } from '../src/url-state.js';

export interface DemoOptions {
  /** Headless test mode: fixed size, no animation loop, window.alchemyTest exposed. */
  test: boolean;
  /** Frames rendered before the page reports ready (test mode). */
  frames: number;
  width: number;
  height: number;
  /** An OBJ URL to load instead of the built-in scene. */
  obj?: string;
}

const SWITCHES = new Set(['test', 'frames', 'w', 'h', 'obj']);

/** The query that reopens this view (settings and camera). */
export const toQuery = stateToQuery;

/** Reads settings, the camera and switches from a query string; problems come back as messages. */
export function parseQuery(search: string): { patch: Partial<Params>; orbit?: OrbitState; options: DemoOptions; problems: string[] } {
  const state = stateFromQuery(search, SWITCHES);
  const query = new URLSearchParams(search);
  const int = (key: string, fallback: number) => {
    const value = Number(query.get(key));
    return query.has(key) && Number.isInteger(value) && value > 0 ? value : fallback;
  };
  const obj = query.get('obj');
  return {
    ...state,
    options: { test: query.has('test'), frames: int('frames', 1), width: int('w', 256), height: int('h', 256), ...(obj ? { obj } : {}) },
  };
}
