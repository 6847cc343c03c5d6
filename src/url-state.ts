/**
 * A view's whole state as a URL query: every setting that differs from its default, by its
 * schema name (?radius=0.3&filter=none), and the orbit camera
 * (?camera=tx,ty,tz,distance,azimuth,elevation,fov). stateToQuery and stateFromQuery are
 * inverses, so a view is shared and reopened exactly (seed included). The demo, the headless
 * renderer (`alchemy-ao render`) and apps that want shareable links all use this one format.
 */
import { defaultParams, paramNames, schema, settingsProblem, validateParam, type ParamName, type Params } from './params.js';
import type { OrbitState } from './scene/camera.js';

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

/** Reads `tx,ty,tz,distance,azimuth,elevation,fov`; a string is the reason it is not a camera. */
export function parseCamera(text: string): OrbitState | string {
  const values = text.split(',').map(Number);
  if (values.length !== 7 || values.some((v) => !Number.isFinite(v))) return `camera must be 7 numbers tx,ty,tz,distance,azimuth,elevation,fov, got '${text}'`;
  const [tx, ty, tz, distance, azimuth, elevation, fovY] = values as [number, number, number, number, number, number, number];
  if (!(distance > 0) || !(fovY > 0 && fovY < 180) || Math.abs(elevation) > 90)
    return `camera '${text}' has a distance <= 0, a fov outside (0, 180) or an elevation outside [-90, 90]`;
  return { target: [tx, ty, tz], distance, azimuth, elevation, fovY };
}

/** Writes an orbit as `tx,ty,tz,distance,azimuth,elevation,fov`, the form parseCamera reads. */
export function formatCamera(orbit: OrbitState): string {
  return [...orbit.target, orbit.distance, orbit.azimuth, orbit.elevation, orbit.fovY].map(String).join(',');
}

/** Writes the settings that differ from the defaults, and the camera when given. */
export function stateToQuery(params: Params, orbit?: OrbitState): string {
  const defaults = defaultParams();
  const query = new URLSearchParams();
  for (const name of paramNames) {
    const value = formatValue(params[name]);
    if (value !== formatValue(defaults[name])) query.set(name, value);
  }
  if (orbit) query.set('camera', formatCamera(orbit));
  return query.toString();
}

/**
 * Reads settings and the camera from a query string. Names in `ignore` are left alone; unknown
 * names and invalid values come back as problems and are not applied.
 */
export function stateFromQuery(search: string, ignore: ReadonlySet<string> = new Set()): { patch: Partial<Params>; orbit?: OrbitState; problems: string[] } {
  const query = new URLSearchParams(search);
  const patch: Record<string, unknown> = {};
  const problems: string[] = [];
  for (const [key, text] of query) {
    if (ignore.has(key) || key === 'camera') continue;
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
  // Settings valid one by one that cannot run together (settingsProblem): N is the one not applied.
  const problem = 'samples' in patch ? settingsProblem({ ...defaultParams(), ...patch }) : undefined;
  if (problem) {
    problems.push(`URL: ${problem}; samples=${String(patch.samples)} not applied`);
    delete patch.samples;
  }
  let orbit: OrbitState | undefined;
  const cameraText = query.get('camera');
  if (cameraText !== null) {
    const parsed = parseCamera(cameraText);
    if (typeof parsed === 'string') problems.push(`URL: ${parsed}`);
    else orbit = parsed;
  }
  return { patch: patch as Partial<Params>, ...(orbit ? { orbit } : {}), problems };
}
