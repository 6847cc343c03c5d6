/**
 * The demo's whole state in its URL: every setting that differs from its default, by its schema
 * name (?radius=0.3&filter=none), and the camera (?camera=tx,ty,tz,distance,azimuth,elevation,fov).
 * toQuery and parseQuery are inverses, so a view is shared and reopened exactly (seed included).
 * Test switches (?test&frames=N&w=256&h=256) and ?obj=URL ride along. Unknown or invalid values
 * are reported, not applied.
 */
import { defaultParams, paramNames, schema, validateParam, type ParamName, type Params } from '../src/params.js';
import type { OrbitState } from '../src/scene/camera.js';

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

const SWITCHES = new Set(['test', 'frames', 'w', 'h', 'obj', 'camera']);

function parseValue(name: ParamName, text: string): unknown {
  const spec = schema[name];
  switch (spec.kind) {
    case 'number':
      return text.trim() === '' ? NaN : Number(text);
    case 'boolean':
      return text === 'true' ? true : text === 'false' ? false : text;
    case 'color':
      return text.split(',').map(Number);
    case 'enum':
      return text;
  }
}

function formatValue(value: unknown): string {
  // String(number) is the shortest text that reads back as the same double: exact round trips.
  return Array.isArray(value) ? value.map(String).join(',') : String(value);
}

function parseCamera(text: string): OrbitState | string {
  const values = text.split(',').map(Number);
  if (values.length !== 7 || values.some((v) => !Number.isFinite(v))) return `URL: camera must be 7 numbers tx,ty,tz,distance,azimuth,elevation,fov, got '${text}'`;
  const [tx, ty, tz, distance, azimuth, elevation, fovY] = values as [number, number, number, number, number, number, number];
  if (!(distance > 0) || !(fovY > 0 && fovY < 180) || Math.abs(elevation) > 90) return `URL: camera '${text}' has a distance <= 0, a fov outside (0, 180) or an elevation outside [-90, 90]`;
  return { target: [tx, ty, tz], distance, azimuth, elevation, fovY };
}

/** Writes the settings that differ from the defaults, and the camera when given. */
export function toQuery(params: Params, orbit?: OrbitState): string {
  const defaults = defaultParams();
  const query = new URLSearchParams();
  for (const name of paramNames) {
    const value = formatValue(params[name]);
    if (value !== formatValue(defaults[name])) query.set(name, value);
  }
  if (orbit) query.set('camera', [...orbit.target, orbit.distance, orbit.azimuth, orbit.elevation, orbit.fovY].map(String).join(','));
  return query.toString();
}

/** Reads settings, the camera and switches from a query string; problems come back as messages. */
export function parseQuery(search: string): { patch: Partial<Params>; orbit?: OrbitState; options: DemoOptions; problems: string[] } {
  const query = new URLSearchParams(search);
  const patch: Record<string, unknown> = {};
  const problems: string[] = [];
  for (const [key, text] of query) {
    if (SWITCHES.has(key)) continue;
    if (!(paramNames as string[]).includes(key)) {
      problems.push(`URL: unknown setting '${key}'`);
      continue;
    }
    const value = parseValue(key as ParamName, text);
    try {
      validateParam(key, value);
      patch[key] = value;
    } catch (error) {
      problems.push(`URL: ${(error as Error).message}`);
    }
  }
  let orbit: OrbitState | undefined;
  const cameraText = query.get('camera');
  if (cameraText !== null) {
    const parsed = parseCamera(cameraText);
    if (typeof parsed === 'string') problems.push(parsed);
    else orbit = parsed;
  }
  const int = (key: string, fallback: number) => {
    const value = Number(query.get(key));
    return query.has(key) && Number.isInteger(value) && value > 0 ? value : fallback;
  };
  const obj = query.get('obj');
  return {
    patch: patch as Partial<Params>,
    ...(orbit ? { orbit } : {}),
    options: { test: query.has('test'), frames: int('frames', 1), width: int('w', 256), height: int('h', 256), ...(obj ? { obj } : {}) },
    problems,
  };
}
