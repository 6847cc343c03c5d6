/**
 * alchemy-ao/three without a browser: the rewrite of three's aomap_fragment chunk on every three
 * of the supported range (each installed: three, and three-r180 for the oldest), and the
 * configuration's checks.
 */
import { REVISION, ShaderChunk } from 'three';
import { describe, expect, it, vi } from 'vitest';
import { patchAomapChunk } from '../../src/three/indirect.js';
import { THREE_SETTING_NAMES as AO_SETTING_NAMES, createConfiguration, displayModeOf, PASS_SETTINGS, type AOConfiguration } from '../../src/three/settings.js';
import { PRESETS, PRESET_NAMES } from '../../src/presets.js';
import { schema, STUDY_ONLY_NAMES } from '../../src/params.js';
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { repoRoot } from '../../harness/paths.js';

/** The chunk as each three of the range runs it (its build strips the source's comments). */
async function chunkOf(pkg: 'three' | 'three-r180'): Promise<string> {
  const module = (pkg === 'three' ? await import('three') : await import('three-r180' as string)) as { ShaderChunk: { aomap_fragment: string }; REVISION: string };
  return module.ShaderChunk.aomap_fragment;
}

describe("the indirect-only rewrite of three's aomap_fragment", () => {
  for (const pkg of ['three', 'three-r180'] as const) {
    it(`${pkg}: applies alchemy-ao's A to every patched material, keeps the material's own aoMap, and leaves the rest of three's code as it is`, async () => {
      const chunk = await chunkOf(pkg);
      const patched = patchAomapChunk(chunk, pkg);
      expect(patched.startsWith(chunk.slice(0, chunk.indexOf('#ifdef USE_AOMAP')) + '#if 1')).toBe(true);
      expect(patched).toMatch(/#ifdef USE_AOMAP\n\s*float ambientOcclusion = \( texture2D\( aoMap, vAoMapUv \)\.r - 1\.0 \) \* aoMapIntensity \+ 1\.0;\n\s*#else\n\s*float ambientOcclusion = 1\.0;\n\s*#endif/);
      expect(patched).toMatch(/if \(gl_FragCoord\.x < alchemyAOSplit\) ambientOcclusion \*= pow\(max\(texelFetch\(alchemyAOMap, ivec2\(gl_FragCoord\.xy\), 0\)\.r, 1e-8\), alchemyAOStrength\);/);
      // Every line of three's after the AO term is still there, in order: the light it reaches is three's.
      const tail = chunk.slice(chunk.indexOf('reflectedLight.indirectDiffuse'));
      expect(tail).toMatch(/indirectSpecular \*= computeSpecularOcclusion/);
      expect(patched.endsWith(tail)).toBe(true);
      // #if / #endif still balance.
      expect((patched.match(/#endif/g) ?? []).length).toBe((patched.match(/#if/g) ?? []).length);
    });
  }
  it('is given the running three\'s chunk: the revision it names is the installed one', () => {
    expect(() => patchAomapChunk(ShaderChunk.aomap_fragment)).not.toThrow();
    expect(() => patchAomapChunk('', REVISION)).toThrow(new RegExp(`three r${REVISION}'s`));
  });
  it('refuses a chunk without the AO line or the guard, naming the three revision', () => {
    expect(() => patchAomapChunk('#ifdef USE_AOMAP\nreflectedLight.indirectDiffuse *= 0.5;\n#endif', '999')).toThrow(/three r999's aomap_fragment chunk has no/);
    expect(() => patchAomapChunk('float ambientOcclusion = 1.0;', '999')).toThrow(/use mode 'multiply'/);
  });
});

describe('the pass configuration', () => {
  it("holds exactly the schema's AO and filter settings, at the schema's defaults, and the pass's own", () => {
    const { values } = createConfiguration();
    expect(AO_SETTING_NAMES.length).toBeGreaterThan(10);
    for (const name of AO_SETTING_NAMES) expect(values[name], name).toEqual(schema[name].value);
    expect(AO_SETTING_NAMES).not.toContain('ambient');
    expect(AO_SETTING_NAMES).not.toContain('debugView');
    expect(values.mode).toBe(PASS_SETTINGS.mode.value);
    expect(values.displayMode).toBe('combined');
    expect(values.transparent).toBe(false);
  });
  it("leaves the study's knobs out (the kernel's sampler, storage and seed, Alchemy's epsilon), refusing each by name, and every preset keeps them at their defaults", () => {
    const { values } = createConfiguration();
    expect(STUDY_ONLY_NAMES).toEqual(expect.arrayContaining(['sampler', 'kernelStorage', 'seed', 'epsilon']));
    for (const name of STUDY_ONLY_NAMES) {
      expect(AO_SETTING_NAMES, name).not.toContain(name);
      expect(name in values, name).toBe(false);
      expect(() => ((values as unknown as Record<string, unknown>)[name] = schema[name].value), name).toThrow(new RegExp(`configuration.${name} is one of the study's knobs`));
    }
    // So that every preset applies through the pass as it does through the pipeline.
    for (const name of PRESET_NAMES)
      for (const knob of STUDY_ONLY_NAMES) if (knob in PRESETS[name]) expect((PRESETS[name] as Record<string, unknown>)[knob], `${name}: ${knob}`).toBe(schema[knob].value);
  });
  it('refuses a bad value before it lands, and records good ones in the patch the AO reads', () => {
    const { values, patch } = createConfiguration();
    expect(() => (values.radius = 0)).toThrow(RangeError);
    expect(() => ((values as unknown as Record<string, unknown>).samples = 'many')).toThrow(TypeError);
    expect(() => ((values as unknown as Record<string, unknown>).halfRes = true)).toThrow(/N8AO's name; here: resolution: 'half'/);
    expect(() => ((values as unknown as Record<string, unknown>).displayMode = 'debug')).toThrow(/'combined', 'ao', 'off', 'split'/);
    expect(() => ((values as unknown as Record<string, unknown>).transparent = 1)).toThrow(/true or false/);
    // The guard band needs a G-buffer drawn past the viewport; three draws the pre-pass at its size.
    expect(AO_SETTING_NAMES).not.toContain('guardBand');
    expect(() => ((values as unknown as Record<string, unknown>).guardBand = 0.1)).toThrow(/guardBand is the full pipeline's setting/);
    expect(() => delete (values as unknown as Record<string, unknown>).radius).toThrow(/cannot be deleted/);
    expect(values.radius).toBe(schema.radius.value);
    expect(patch).toEqual({});
    values.radius = 0.25;
    values.mode = 'indirect';
    expect(patch).toEqual({ radius: 0.25 });
  });
  it('applies every listed preset, each with the settings its technique reads (never the full pipeline\'s)', () => {
    for (const name of PRESET_NAMES) {
      const { values, setPreset } = createConfiguration();
      expect(() => setPreset(name), name).not.toThrow();
      if ('technique' in PRESETS[name]) expect(values.technique, name).toBe((PRESETS[name] as { technique: string }).technique);
    }
  });
  it("keeps a setting its technique does not read, saying so once, and applies it when the technique does; strength and color act under every technique", () => {
    const { values, patch } = createConfiguration();
    expect(values.technique).toBe('gtao');
    const warn = vi.spyOn(console, 'warn').mockImplementation(() => undefined);
    try {
      values.intensity = 3;
      values.intensity = 4;
      expect(warn.mock.calls.map((c) => String(c[0]))).toEqual([expect.stringMatching(/intensity is read by technique 'alchemy' only; the technique is 'gtao', so it is kept .*set strength/)]);
    } finally {
      warn.mockRestore();
    }
    expect(patch).toMatchObject({ intensity: 4 });
    values.technique = 'alchemy';
    expect(patch).toMatchObject({ technique: 'alchemy', intensity: 4 });
    values.strength = 2;
    expect(() => (values.strength = -1)).toThrow(/strength = -1 must be a number in \[0, 8\]/);
    values.color = { r: 1, g: 0, b: 0 } as never;
    expect(values.color).toEqual([1, 0, 0]);
    expect(() => (values.color = [2, 0, 0])).toThrow(/each a number in \[0, 1\]/);
    expect(() => (values.mode = 'indirect')).toThrow(/three's own ambient-occlusion term, which has no colour/);
    values.color = [0, 0, 0];
    values.mode = 'indirect';
    expect(() => (values.color = [0.5, 0, 0])).toThrow(/no colour/);
    expect(displayModeOf('No AO')).toBe('off');
    expect(displayModeOf('Combined')).toBe('combined');
    expect(() => displayModeOf('Split AO')).toThrow(/'Split AO' has no counterpart/);
  });
  it("takes N8AO's quality levels: Medium is the schema's defaults, the others change samples and slices, and only Performance the resolution", () => {
    const { values, setQualityMode } = createConfiguration();
    setQualityMode('Ultra');
    expect([values.samples, values.slices, values.resolution]).toEqual([64, 4, 'full']);
    setQualityMode('Performance');
    expect([values.samples, values.slices, values.resolution]).toEqual([8, 1, 'half']);
    setQualityMode('Medium');
    expect([values.samples, values.slices, values.resolution]).toEqual([schema.samples.value, schema.slices.value, 'half']);
    values.resolution = 'half';
    setQualityMode('High');
    expect(values.resolution, 'a level that does not name the resolution leaves it').toBe('half');
    expect(() => setQualityMode('Insane' as never)).toThrow(/no quality mode "Insane" \(known: 'Performance'/);
  });
  it("maps or names every setting of the installed N8AO's configuration: each is ours or refused with ours in the message", () => {
    const source = readFileSync(join(repoRoot, 'node_modules/n8ao/src/N8AOPass.js'), 'utf8');
    const block = /this\.configuration = new Proxy\(\{([\s\S]*?)\}, \{/.exec(source)![1]!;
    const names = [...block.matchAll(/^\s*(\w+):/gm)].map((m) => m[1]!);
    expect(names.length).toBeGreaterThan(20);
    const { values } = createConfiguration();
    const ours = Object.keys(values);
    for (const name of names) {
      if (ours.includes(name)) continue;
      expect(() => ((values as unknown as Record<string, unknown>)[name] = 1), name).toThrow(new RegExp(`no setting '${name}' \\(N8AO's name; here: `));
    }
  });
  it('refuses Object.defineProperty on the configuration (it would bypass the check), naming the setting', () => {
    const { values } = createConfiguration();
    expect(() => Object.defineProperty(values, 'radius', { value: -7 })).toThrow(/configuration\.radius cannot be defined; assign it/);
    expect(values.radius).toBe(schema.radius.value);
  });
  it('gives the same configuration whatever the order of technique, thinOccluder, setQualityMode and resolution (every one of the 24)', () => {
    const steps: Record<string, (v: AOConfiguration, q: (level: 'High') => void) => void> = {
      technique: (v) => (v.technique = 'gtao'),
      thinOccluder: (v) => (v.thinOccluder = 0.5),
      quality: (_v, q) => q('High'),
      resolution: (v) => (v.resolution = 'half'),
    };
    const permutations = (items: string[]): string[][] => (items.length <= 1 ? [items] : items.flatMap((item, i) => permutations([...items.slice(0, i), ...items.slice(i + 1)]).map((rest) => [item, ...rest])));
    const orders = permutations(Object.keys(steps));
    expect(orders.length).toBe(24);
    const warn = vi.spyOn(console, 'warn').mockImplementation(() => undefined);
    const results = orders.map((order) => {
      const { values, setQualityMode } = createConfiguration();
      values.technique = 'alchemy';
      for (const step of order) steps[step]!(values, setQualityMode);
      return JSON.stringify(values);
    });
    warn.mockRestore();
    for (const r of results) expect(r).toBe(results[0]);
    expect(JSON.parse(results[0]!)).toMatchObject({ technique: 'gtao', thinOccluder: 0.5, resolution: 'half' });
    const { values, setQualityMode } = createConfiguration();
    values.technique = 'raytraced';
    expect(() => setQualityMode('Ultra'), 'kept for the screen-space estimators while the ray tracer runs').not.toThrow();
    expect(values.samples).toBe(64);
  });
  it('applies a preset whole or not at all', () => {
    const { values, setPreset, patch } = createConfiguration();
    setPreset('thesis: Crytek');
    expect(values.technique).toBe('crytek');
    expect(patch).toMatchObject({ technique: 'crytek', radius: 0.1, crytekPower: 3 });
    expect(() => setPreset('nope' as never)).toThrow(/no preset 'nope' \(known: default,/);
  });
  it("refuses an N the slices cannot march in either order, and takes a preset that changes both at once", () => {
    const { values, setPreset, patch } = createConfiguration();
    expect(() => (values.samples = 128), 'GTAO with 2 slices marches at most 64 reads').toThrow(/configuration.samples = 128: .*lower samples or raise slices/);
    expect(values.samples).toBe(16);
    values.technique = 'alchemy';
    values.samples = 128;
    expect(() => (values.technique = 'gtao')).toThrow(RangeError);
    expect(values.technique).toBe('alchemy');
    values.slices = 4;
    values.technique = 'gtao';
    values.technique = 'alchemy';
    // The default preset puts GTAO and N = 16 back together: never checked one value at a time.
    setPreset('default');
    expect(values).toMatchObject({ technique: 'gtao', samples: 16, slices: 2 });
    expect(patch).toMatchObject({ technique: 'gtao', samples: 16, slices: 2 });
  });
});

describe("the composers' passes", () => {
  // Their controls are ComposerAO's, put on each class once (src/three/controls.ts): each must
  // reach the pass's own configuration, before any renderer exists.
  it('both answer every control of AOControls, each acting on that pass alone, and refuse what ComposerAO refuses', async () => {
    const { Object3D, PerspectiveCamera } = await import('three');
    const { AlchemyAOPass } = await import('../../src/three/index.js');
    const { AlchemyAOPostPass } = await import('../../src/three/postprocessing.js');
    for (const Pass of [AlchemyAOPass, AlchemyAOPostPass]) {
      const pass = new Pass(new Object3D(), new PerspectiveCamera(), 64, 64);
      const other = new Pass(new Object3D(), new PerspectiveCamera(), 64, 64);
      pass.setDisplayMode('AO');
      expect(pass.configuration.displayMode, Pass.name).toBe('ao');
      pass.setQualityMode('Ultra');
      expect(pass.configuration.samples, Pass.name).toBe(64);
      pass.setPreset(PRESET_NAMES[0]!);
      expect(() => pass.setRayScene(42 as never), Pass.name).toThrow(/setRayScene needs rayTracing/);
      pass.setRayScene(undefined);
      pass.resetHistory();
      expect(other.configuration.displayMode, Pass.name).toBe(PASS_SETTINGS.displayMode.value);
      expect(other.configuration.samples, Pass.name).toBe(schema.samples.value);
      pass.dispose();
      other.dispose();
    }
  });
});
