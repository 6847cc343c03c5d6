import { existsSync, readdirSync, readFileSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { copySettings, createParamsCheck, defaultParams, paramNames, sameSetting, sameSettings, schema, validateParam, withParams, type ParamSpec } from '../../src/params.js';
import { PARAM_DOCS } from '../../src/param-docs.js';
import { repoRoot } from '../../harness/paths.js';

describe('the parameter schema', () => {
  it('has every default inside its own range', () => {
    const params = defaultParams();
    for (const name of paramNames) {
      expect(() => validateParam(name, params[name]), name).not.toThrow();
      const spec: ParamSpec = schema[name];
      if (spec.kind === 'number') {
        expect(spec.min, name).toBeLessThan(spec.max);
        expect(spec.step, name).toBeGreaterThan(0);
        // The panel needs a finite slider for every unbounded setting.
        if (!Number.isFinite(spec.max)) expect(spec.sliderMax, `${name} sliderMax`).toBeGreaterThan(spec.min);
      }
      expect(spec.label.length, name).toBeGreaterThan(0);
      expect(PARAM_DOCS[name].length, name).toBeGreaterThan(10);
    }
  });

  it('writes each default once, in src/params.ts or its estimator\'s settings.ts, with a reason beside it', () => {
    const files = ['src/params.ts', ...readdirSync(join(repoRoot, 'src/techniques')).map((folder) => `src/techniques/${folder}/settings.ts`).filter((file) => existsSync(join(repoRoot, file)))];
    const sources = files.map((file) => readFileSync(join(repoRoot, file), 'utf8'));
    for (const name of paramNames) {
      const declaring = sources.filter((text) => text.includes(`\n  ${name}: {`));
      expect(declaring.length, `${name} is declared once`).toBe(1);
      const source = declaring[0]!;
      const block = source.slice(source.indexOf(`\n  ${name}: {`) + 1);
      const body = block.slice(0, block.indexOf('\n  },'));
      expect(body, `${name} has a // reason comment`).toMatch(/\n\s*\/\/ \S/);
    }
  });

  it('rejects wrong types with TypeError and out-of-range values with RangeError, naming both', () => {
    expect(() => validateParam('radius', 'big')).toThrow(TypeError);
    expect(() => validateParam('radius', -1)).toThrow(RangeError);
    expect(() => validateParam('radius', -1)).toThrow(/'radius' = -1 is outside \(0, inf\)/);
    expect(() => validateParam('contrast', 11)).toThrow(/'contrast' = 11 is outside \[0.1, 10\]/);
    expect(() => validateParam('samples', 12.5)).toThrow(/integer/);
    expect(() => validateParam('radius', NaN)).toThrow(TypeError);
    expect(() => validateParam('filter', 'median')).toThrow(/'filter' = 'median' is not one of 'none', 'bilateral2d', 'bilateral', 'gaussian', 'box'/);
    expect(() => validateParam('aoEnabled', 1)).toThrow(TypeError);
    expect(() => validateParam('ambient', [0, 0, 2])).toThrow(RangeError);
    expect(() => validateParam('ambient', [0, 0])).toThrow(TypeError);
    expect(() => validateParam('radiuss', 1)).toThrow(/unknown option 'radiuss'/);
  });

  it('takes any positive finite length in scene units, and refuses zero, infinities and NaN by name', () => {
    // Sibenik at a tenth of its bounding radius, a model in millimetres, one in kilometres.
    for (const radius of [5.3, 1000, 1e-4, 1e6]) expect(() => validateParam('radius', radius), String(radius)).not.toThrow();
    expect(() => validateParam('radius', 0)).toThrow(RangeError);
    expect(() => validateParam('radius', 0)).toThrow(/'radius' = 0/);
    expect(() => validateParam('radius', Infinity)).toThrow(RangeError);
    expect(() => validateParam('radius', -Infinity)).toThrow(RangeError);
    expect(() => validateParam('radius', NaN)).toThrow(/'radius' must be a number/);
    // Absolute-unit settings of a scene in centimetres: sigma and the Crytek bias are lengths there.
    expect(() => validateParam('intensity', 50)).not.toThrow();
    expect(() => validateParam('crytekBias', 2)).not.toThrow();
    expect(() => validateParam('intensity', Infinity)).toThrow(RangeError);
  });

  it('applies a patch without touching the original, and not at all when a value is bad', () => {
    const base = defaultParams();
    const next = withParams(base, { radius: 2, ambient: [0.1, 0.2, 0.3] });
    expect(next.radius).toBe(2);
    expect(base.radius).toBe(schema.radius.value);
    next.ambient[0] = 0.9;
    expect(base.ambient).toEqual([...schema.ambient.value]);
    expect(() => withParams(base, { radius: 2, samples: 1 })).toThrow(RangeError);
    expect(base.radius).toBe(schema.radius.value);
  });
});

describe('the one "did a setting change" comparison', () => {
  it('compares colours by channel, and the renderer check validates again whatever changed, in place or in a new object, and only then', () => {
    expect(sameSetting([0.1, 0.2, 0.3], [0.1, 0.2, 0.3])).toBe(true);
    expect(sameSetting([0.1, 0.2, 0.3], [0.1, 0.2, 0.4])).toBe(false);
    expect(sameSetting(16, 16)).toBe(true);
    expect(sameSetting('gtao', 'bitmask')).toBe(false);
    const params = defaultParams();
    const copy = copySettings(params);
    (params.ambient as number[])[0] = 0.5;
    expect(copy.ambient).not.toEqual(params.ambient);
    const check = createParamsCheck();
    check(params);
    // A colour changed in place to a bad value is seen and refused; the same settings pass unchecked.
    (params.ambient as number[])[1] = Number.NaN;
    expect(() => check(params)).toThrow(/ambient/);
    (params.ambient as number[])[1] = 0.2;
    expect(() => check(params)).not.toThrow();
    expect(() => check({ ...params, samples: 100000 })).toThrow(/samples/);
  });

  it('compares whole settings over named settings, and two patches by what they name', () => {
    const a = defaultParams();
    const b = { ...a, ambient: [...a.ambient] as typeof a.ambient, radius: a.radius * 2 };
    expect(sameSettings(a, b, ['samples', 'ambient'])).toBe(true);
    expect(sameSettings(a, b, ['samples', 'radius'])).toBe(false);
    expect(sameSettings({ radius: 1, ambient: [0.1, 0.2, 0.3] }, { ambient: [0.1, 0.2, 0.3], radius: 1 })).toBe(true);
    expect(sameSettings({ radius: 1 }, { radius: 1, samples: 16 })).toBe(false);
    expect(sameSettings({ radius: 1, samples: 16 }, { radius: 1 })).toBe(false);
    // A patch that names a setting as undefined is not one that leaves it out.
    expect(sameSettings({ radius: undefined } as never, { samples: undefined } as never)).toBe(false);
    expect(sameSettings({}, {})).toBe(true);
  });
});
