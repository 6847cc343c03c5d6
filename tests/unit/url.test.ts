import { describe, expect, it } from 'vitest';
import { defaultParams, paramNames, schema, withParams, type ParamSpec, type Params } from '../../src/params.js';
import { PRESETS, PRESET_NAMES } from '../../src/presets.js';
import { createRandom } from '../../src/sampling/prng.js';
import { parseQuery, toQuery } from '../../demo/url.js';
import { SLICE_MAX_STEPS } from '../../src/techniques/slice/layout.js';

/** A random valid settings object: every parameter drawn from its own range. */
function randomParams(seed: number): Params {
  const random = createRandom(seed);
  const patch: Record<string, unknown> = {};
  for (const name of paramNames) {
    const spec: ParamSpec = schema[name];
    switch (spec.kind) {
      case 'number': {
        const max = Number.isFinite(spec.max) ? spec.max : spec.sliderMax!;
        const value = spec.min + random() * (max - spec.min) + (spec.minExclusive ? 1e-6 : 0);
        patch[name] = spec.integer ? Math.round(value) : value;
        break;
      }
      case 'enum': patch[name] = spec.options[Math.floor(random() * spec.options.length)]; break;
      case 'boolean': patch[name] = random() < 0.5; break;
      case 'color': patch[name] = [random(), random(), random()]; break;
    }
  }
  // N within what the slices march (settingsProblem), as any state the demo can hold.
  patch.samples = Math.min(patch.samples as number, 2 * (patch.slices as number) * SLICE_MAX_STEPS);
  return withParams(defaultParams(), patch as Partial<Params>);
}

describe('the URL state', () => {
  it('is the identity through state -> URL -> state, for random settings and cameras', () => {
    for (let seed = 1; seed <= 50; seed++) {
      const params = randomParams(seed);
      const random = createRandom(seed * 7);
      const orbit = { target: [random() * 10 - 5, random(), random() * -3] as [number, number, number], distance: 1 + random() * 20, azimuth: random() * 360 - 180, elevation: random() * 170 - 85, fovY: 20 + random() * 70 };
      const { patch, orbit: back, problems } = parseQuery(`?${toQuery(params, orbit)}`);
      expect(problems).toEqual([]);
      expect(withParams(defaultParams(), patch)).toEqual(params);
      expect(back).toEqual(orbit);
    }
  });

  it('writes nothing for the defaults', () => {
    expect(toQuery(defaultParams())).toBe('');
  });

  it('reports unknown names and invalid values without applying them', () => {
    const { patch, problems } = parseQuery('?radius=-2&nope=1&filter=median&samples=12&camera=1,2,3');
    expect(patch).toEqual({ samples: 12 });
    expect(problems.join('\n')).toMatch(/'radius' = -2 is outside/);
    expect(problems.join('\n')).toMatch(/unknown setting 'nope'/);
    expect(problems.join('\n')).toMatch(/'filter' = 'median'/);
    expect(problems.join('\n')).toMatch(/camera must be 7 numbers/);
  });

  it('leaves out an N the slices cannot march, and says so', () => {
    const { patch, problems } = parseQuery('?technique=gtao&samples=200&slices=2&radius=0.5');
    expect(patch).toEqual({ technique: 'gtao', slices: 2, radius: 0.5 });
    expect(problems.join('\n')).toMatch(/samples=200 not applied/);
    expect(parseQuery('?technique=alchemy&samples=200').patch).toEqual({ technique: 'alchemy', samples: 200 });
  });

  it('reads the test switches', () => {
    expect(parseQuery('?test&frames=3&w=64&h=32&obj=/a.obj').options).toEqual({ test: true, frames: 3, width: 64, height: 32, scene: 'room', obj: '/a.obj' });
    expect(parseQuery('?scene=plane').options.scene).toBe('plane');
    expect(parseQuery('?scene=castle').problems.join('\n')).toMatch(/scene 'castle' is not one of 'room', 'plane'/);
  });
});

describe('presets', () => {
  it('are valid patches of the schema', () => {
    for (const name of PRESET_NAMES) expect(() => withParams(defaultParams(), PRESETS[name]), name).not.toThrow();
  });
  it('default restores every AO and filter setting and touches nothing else', () => {
    const changed = withParams(defaultParams(), { radius: 3, filter: 'box', debugView: 'normals' });
    const restored = withParams(changed, PRESETS.default);
    expect(restored.radius).toBe(schema.radius.value);
    expect(restored.filter).toBe(schema.filter.value);
    expect(restored.debugView).toBe('normals');
  });
});

describe("the test page's switches", () => {
  it('cap the frame count and the size, saying so, so that ?frames=1e9 cannot freeze the tab', () => {
    const { options, problems } = parseQuery('?test&frames=1e9&w=100000&h=64');
    expect(options.frames).toBe(1000);
    expect(options.width).toBe(4096);
    expect(options.height).toBe(64);
    expect(problems).toEqual(['URL: frames=1e9 is more than 1000; using 1000', 'URL: w=100000 is more than 4096; using 4096']);
    expect(parseQuery('?test&frames=12').options.frames).toBe(12);
  });
});
