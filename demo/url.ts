/**
 * The demo's URL: settings from the schema by name (?radius=0.3&filter=none), plus the test
 * switches (?test&frames=N&w=256&h=256). Unknown or invalid settings are reported, not applied.
 */
import { paramNames, schema, validateParam, type ParamName, type Params } from '../src/params.js';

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

function parseValue(name: ParamName, text: string): unknown {
  const spec = schema[name];
  switch (spec.kind) {
    case 'number':
      return text.trim() === '' ? NaN : Number(text);
    case 'boolean':
      return text === 'true' || text === '1' ? true : text === 'false' || text === '0' ? false : text;
    case 'color':
      return text.split(',').map(Number);
    case 'enum':
      return text;
  }
}

/** Reads settings and switches from a query string; problems come back as messages. */
export function parseQuery(search: string): { patch: Partial<Params>; options: DemoOptions; problems: string[] } {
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
  const int = (key: string, fallback: number) => {
    const value = Number(query.get(key));
    return query.has(key) && Number.isInteger(value) && value > 0 ? value : fallback;
  };
  const obj = query.get('obj');
  return {
    patch: patch as Partial<Params>,
    options: { test: query.has('test'), frames: int('frames', 1), width: int('w', 256), height: int('h', 256), ...(obj ? { obj } : {}) },
    problems,
  };
}
