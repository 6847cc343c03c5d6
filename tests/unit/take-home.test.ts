/** The take-home forms of the settings: what they hold, in what order, and that the code runs. */
import { describe, expect, it } from 'vitest';
import { defaultParams, schema, withParams, type ParamSpec, type Params } from '../../src/params.js';
import { aoPatch, settingsJson, settingsSnippet } from '../../src/take-home.js';

/** Runs a snippet against a stand-in pass or AO-only instance and answers what it was handed. */
function run(snippet: string, target: 'three' | 'aoOnly'): Record<string, unknown> {
  if (target === 'three') {
    const set: [string, unknown][] = [];
    const configuration = new Proxy({}, { set: (_t, name, value) => (set.push([String(name), value]), true) });
    new Function('ao', snippet)({ configuration });
    return Object.fromEntries(set.map(([name, value], i) => [`${i}:${name}`, value]));
  }
  let handed: Record<string, unknown> = {};
  new Function('ao', 'depth', 'projection', snippet)({ render: (_inputs: unknown, settings: Record<string, unknown>) => (handed = settings) }, 1, 2);
  return handed;
}

describe('take it home', () => {
  it('holds what differs from the defaults and the technique reads, technique first, without the full pipeline\'s own settings', () => {
    const params = withParams(defaultParams(), { radius: 0.3, technique: 'alchemy', intensity: 0.4, guardBand: 0.2, ambient: [0.1, 0.2, 0.3], filter: 'box', temporal: true });
    const patch = aoPatch(params);
    expect(Object.keys(patch)[0]).toBe('technique');
    expect(patch).toEqual({ technique: 'alchemy', radius: 0.3, intensity: 0.4, filter: 'box', temporal: true });
    // A setting only another technique reads does nothing here and is left out (AlchemyAOPass would refuse it).
    const gtao = withParams(defaultParams(), { slices: 3, radius: 0.3 });
    expect(aoPatch(withParams(gtao, { technique: 'crytek' }))).toEqual({ technique: 'crytek', radius: 0.3 });
    for (const name of Object.keys(aoPatch(params)) as (keyof Params)[]) expect((schema[name] as ParamSpec).pipelineOnly, name).toBeFalsy();
  });

  it('the code sets exactly the patch, in its order, for the three.js pass and for createAOOnly', () => {
    const params = withParams(defaultParams(), { technique: 'crytek', samples: 32, radius: 0.25, range: 1.5 });
    const three = run(settingsSnippet(params, 'three'), 'three');
    expect(three).toEqual({ '0:technique': 'crytek', '1:samples': 32, '2:radius': 0.25, '3:range': 1.5 });
    expect(run(settingsSnippet(params, 'aoOnly'), 'aoOnly')).toEqual(aoPatch(params));
    // Numbers come back exactly, however many digits they have.
    const odd = withParams(defaultParams(), { radius: 0.1 + 0.2 });
    expect(run(settingsSnippet(odd, 'aoOnly'), 'aoOnly').radius).toBe(0.1 + 0.2);
    expect(settingsSnippet(defaultParams(), 'three')).toMatch(/at its defaults/);
  });

  it("leaves the study's knobs out of the three.js code, saying so, and keeps them for createAOOnly", () => {
    const params = withParams(defaultParams(), { technique: 'alchemy', sampler: 'stratified', seed: 7, radius: 0.5 });
    const code = settingsSnippet(params, 'three');
    expect(code).toMatch(/left out: sampler, seed \(study knobs/);
    expect(run(code, 'three')).toEqual({ '0:technique': 'alchemy', '1:radius': 0.5 });
    expect(run(settingsSnippet(params, 'aoOnly'), 'aoOnly')).toMatchObject({ sampler: 'stratified', seed: 7 });
  });

  it('the JSON holds every changed setting (shading included) and the camera, and reads back to the same settings', () => {
    const params = withParams(defaultParams(), { radius: 0.7, ambient: [0.2, 0.2, 0.2], debugView: 'clay' });
    const camera = { target: [0, 1, 0], distance: 4, azimuth: 30, elevation: 20, fovY: 50 };
    const json = JSON.parse(settingsJson(params, camera)) as { settings: Partial<Params>; camera: unknown };
    expect(json.camera).toEqual(camera);
    expect(withParams(defaultParams(), json.settings)).toEqual(params);
    expect(Object.keys(json.settings).sort()).toEqual(['ambient', 'debugView', 'radius']);
  });
});

describe('take-home code is inert text', () => {
  it('refuses settings not made by withParams (a string holding a quote and code) by name, before any code is written', () => {
    const hostile = { ...defaultParams(), technique: "gtao', globalThis.pwned = 3, '" } as unknown as Params;
    for (const target of ['three', 'aoOnly'] as const) expect(() => settingsSnippet(hostile, target)).toThrow(/option 'technique' = 'gtao', globalThis\.pwned = 3, '' is not one of/);
    expect(() => settingsSnippet(defaultParams(), 'html' as never)).toThrow(/target 'html' is not one of/);
    expect((globalThis as { pwned?: number }).pwned).toBeUndefined();
  });

  it('writes every enum option, quotes and all, as a string that reads back as itself', () => {
    for (const technique of ['alchemy', 'raytraced'] as const) {
      const params = withParams(defaultParams(), { technique, filter: 'box' });
      expect(run(settingsSnippet(params, 'aoOnly'), 'aoOnly')).toEqual(aoPatch(params));
    }
  });
});
