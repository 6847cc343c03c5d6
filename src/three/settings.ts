/**
 * The three.js pass's configuration: the schema's AO and filter settings (src/params.ts, checked
 * as the schema checks them) and three settings of its own. It is a plain-looking object, as
 * N8AO's is, that refuses a bad value when it is set, so the frame keeps its last good setting.
 */
import { ShaderChunk } from 'three';
import {
  AO_SETTING_NAMES,
  PIPELINE_ONLY_NAMES,
  PRESETS,
  STUDY_ONLY_NAMES,
  schema,
  settingsProblem,
  techniqueReads,
  validateParam,
  type AOSettingName,
  type ParamName,
  type Params,
  type PresetName,
  type StudyOnlyName,
} from 'alchemy-ao';
import { patchAomapChunk } from './indirect.js';
import { DISPLAY_MODES, MODES, PASS_SETTINGS, QUALITY_MODES } from './pass-settings.js';

/**
 * The schema settings the pass's configuration holds: an app's AO settings (AO_SETTING_NAMES) less
 * the study's own knobs (STUDY_ONLY_NAMES: the kernel's sampler, storage and seed, Alchemy's
 * epsilon), which the pipeline and createAOOnly still take.
 */
export type ThreeSettingName = Exclude<AOSettingName, StudyOnlyName>;
export const THREE_SETTING_NAMES = AO_SETTING_NAMES.filter((name) => !(STUDY_ONLY_NAMES as string[]).includes(name)) as ThreeSettingName[];

export { MODES, DISPLAY_MODES, PASS_SETTINGS, QUALITY_MODES } from './pass-settings.js';

export type QualityMode = keyof typeof QUALITY_MODES;

export type Mode = (typeof MODES)[number];
export type DisplayMode = (typeof DISPLAY_MODES)[number];
export type AOConfiguration = Pick<Params, ThreeSettingName> & {
  mode: Mode;
  displayMode: DisplayMode;
  transparent: boolean;
  strength: number;
  /** Linear RGB; it takes a THREE.Color too (anything with r, g, b), as N8AO's does, and reads back as [r, g, b]. */
  get color(): [number, number, number];
  set color(value: [number, number, number] | { r: number; g: number; b: number });
};

/** N8AO's display mode names (its setDisplayMode), as ours. */
const N8AO_DISPLAY_MODES: Record<string, DisplayMode> = { Combined: 'combined', AO: 'ao', 'No AO': 'off', Split: 'split' };

/** A display mode by our name or N8AO's ('Combined', 'AO', 'No AO', 'Split'). */
export function displayModeOf(name: string): DisplayMode {
  if ((DISPLAY_MODES as readonly string[]).includes(name)) return name as DisplayMode;
  const mode = N8AO_DISPLAY_MODES[name];
  if (mode) return mode;
  throw new RangeError(
    `alchemy-ao/three: no display mode ${JSON.stringify(name)} (ours: ${DISPLAY_MODES.map((m) => `'${m}'`).join(', ')}; N8AO's: ${Object.keys(
      N8AO_DISPLAY_MODES,
    )
      .map((m) => `'${m}'`)
      .join(', ')}${name === 'Split AO' ? "; N8AO's 'Split AO' has no counterpart here" : ''})`,
  );
}

/** N8AO's setting names, so a configuration copied from N8AO gets told what ours are called. */
const N8AO_NAMES: Record<string, string> = {
  aoRadius: 'radius (world units, as N8AO)',
  aoSamples: 'samples',
  distanceFalloff: 'range (in radii)',
  halfRes: "resolution: 'half'",
  renderMode: 'displayMode',
  denoiseRadius: 'blurRadius',
  denoiseSamples: 'blurRadius',
  intensity: "strength (a power on the AO under every technique); intensity is Alchemy AO's sigma",
  gammaCorrection: 'nothing (the pass writes linear light; the composer output pass encodes it)',
  screenSpaceRadius: 'nothing (radius is always in world units)',
  transparencyAware: 'transparent (and userData.treatAsOpaque per object)',
  accumulate: 'temporal (a still view converges; the history is reprojected when the camera moves)',
  aoTones: "nothing (the bitmask's thickness and GTAO's thin occluder compensation shape how far occluders reach)",
  denoiseIterations: "filter (one pass of the chosen filter; 'bilateral' is separable)",
  biasOffset: "nothing (the slice estimators need no bias; Alchemy's is bias, the ray tracer's rayOffset)",
  biasMultiplier: "nothing (the slice estimators need no bias; Alchemy's is bias, the ray tracer's rayOffset)",
  depthBufferType: "nothing (the pass reads three's own depth, logarithmic and reversed included)",
  depthAwareUpsampling: "resolution: 'half' (its upsample is always depth-aware)",
  colorMultiply: "mode: 'multiply' (the whole frame) or 'indirect' (ambient and indirect light only)",
  neuralDenoise: "filter (no neural denoiser here; 'bilateral' is depth- and normal-aware)",
  autoRenderBeauty: 'nothing (the pass always draws the scene itself, in place of a RenderPass)',
  stencil: 'nothing (the pass keeps no stencil)',
};

/** The settings already warned about (kept for another technique): each is said once a page. */
const warnedKept = new Set<string>();

/**
 * Checks one setting against what the pass holds now (`current`): its type and range. A setting
 * only other techniques read is kept, and applies when one of them runs, so that the order in
 * which an app sets technique and settings does not matter; the console says so once.
 */
function validateSetting(name: string, value: unknown, current: AOConfiguration): void {
  if (name === 'mode' || name === 'displayMode') {
    const options: readonly string[] = PASS_SETTINGS[name].options;
    if (typeof value !== 'string' || !options.includes(value))
      throw new RangeError(`alchemy-ao/three: configuration.${name} = ${JSON.stringify(value)} is not one of ${options.map((o) => `'${o}'`).join(', ')}`);
    // A three whose shader chunk cannot take the patch refuses the mode here, and the frame stays in multiply.
    if (name === 'mode' && value === 'indirect') {
      patchAomapChunk(ShaderChunk.aomap_fragment);
      if (current.color.some((c) => c !== 0))
        throw new RangeError(
          `alchemy-ao/three: configuration.mode = 'indirect' with color [${current.color.join(', ')}]: indirect mode darkens three's own ambient-occlusion term, which has no colour; set color to [0, 0, 0] first`,
        );
    }
    return;
  }
  if (name === 'transparent') {
    if (typeof value !== 'boolean') throw new TypeError(`alchemy-ao/three: configuration.transparent must be true or false, got ${JSON.stringify(value)}`);
    return;
  }
  if (name === 'strength') {
    const { min, max } = PASS_SETTINGS.strength;
    if (typeof value !== 'number' || !(value >= min && value <= max))
      throw new RangeError(`alchemy-ao/three: configuration.strength = ${JSON.stringify(value)} must be a number in [${min}, ${max}]`);
    return;
  }
  if (name === 'color') {
    const ok = Array.isArray(value) && value.length === 3 && [0, 1, 2].every((i) => typeof value[i] === 'number' && value[i] >= 0 && value[i] <= 1);
    if (!ok) throw new RangeError(`alchemy-ao/three: configuration.color = ${JSON.stringify(value)} must be [r, g, b], each a number in [0, 1] (linear)`);
    if (current.mode === 'indirect' && (value as number[]).some((c) => c !== 0))
      throw new RangeError(
        "alchemy-ao/three: configuration.color: indirect mode darkens three's own ambient-occlusion term, which has no colour; use mode 'multiply' for a coloured AO",
      );
    return;
  }
  if ((PIPELINE_ONLY_NAMES as string[]).includes(name)) {
    throw new TypeError(`alchemy-ao/three: configuration.${name} is the full pipeline's setting: the pass reads the depth three draws at the viewport's size`);
  }
  if ((STUDY_ONLY_NAMES as string[]).includes(name))
    throw new TypeError(
      `alchemy-ao/three: configuration.${name} is one of the study's knobs (STUDY_ONLY_NAMES), which the pass leaves at the schema's default; createAOOnly and the pipeline take it`,
    );
  if (!(THREE_SETTING_NAMES as string[]).includes(name)) {
    const hint = N8AO_NAMES[name] ? ` (N8AO's name; here: ${N8AO_NAMES[name]})` : '';
    throw new TypeError(
      `alchemy-ao/three: configuration has no setting '${name}'${hint}; known: ${[...THREE_SETTING_NAMES, ...Object.keys(PASS_SETTINGS)].join(', ')}`,
    );
  }
  validateParam(name, value);
  const problem = settingsProblem({ ...current, [name]: value });
  if (problem) throw new RangeError(`alchemy-ao/three: configuration.${name} = ${JSON.stringify(value)}: ${problem}`);
  const techniques = (schema[name as ParamName] as { techniques?: readonly string[] }).techniques;
  // A value the pass already holds changes nothing either way (a whole configuration copied in).
  if (techniques && !techniques.includes(current.technique) && value !== (current as unknown as Record<string, unknown>)[name] && !warnedKept.has(name)) {
    warnedKept.add(name);
    const hint = name === 'intensity' ? " (for a stronger or weaker AO under any technique, N8AO's intensity, set strength)" : '';
    console.warn(
      `alchemy-ao/three: configuration.${name} is read by technique ${techniques.map((t) => `'${t}'`).join(' or ')} only; the technique is '${current.technique}', so it is kept until one of those runs${hint}`,
    );
  }
}

export interface Configuration {
  /** The settings; assigning one checks it first and throws TypeError or RangeError without changing anything. */
  readonly values: AOConfiguration;
  /** The AO and filter settings alone, as a patch over the schema's defaults: what createAOOnly's render takes. */
  readonly patch: Partial<Params>;
  /** Applies a named preset (its AO and filter settings; the rest stay). */
  setPreset(name: PresetName): void;
  /** Applies an N8AO quality level (QUALITY_MODES): samples, GTAO's slices where GTAO runs, resolution. */
  setQualityMode(level: QualityMode): void;
  /** Sets displayMode by our name or N8AO's (displayModeOf). */
  setDisplayMode(mode: DisplayMode | 'Combined' | 'AO' | 'No AO' | 'Split'): void;
}

export function createConfiguration(): Configuration {
  const values = {
    ...(Object.fromEntries(THREE_SETTING_NAMES.map((name) => [name, schema[name].value])) as Pick<Params, ThreeSettingName>),
    mode: PASS_SETTINGS.mode.value,
    displayMode: PASS_SETTINGS.displayMode.value,
    transparent: PASS_SETTINGS.transparent.value as boolean,
    strength: PASS_SETTINGS.strength.value as number,
    color: [...PASS_SETTINGS.color.value] as [number, number, number],
  } as AOConfiguration;
  const patch: Partial<Params> = {};
  /** Writes a checked value: into the patch the AO reads where it is a schema setting, and a colour as a copy (the caller's array changed later must not change the frame unchecked). */
  const write = (key: string, value: unknown) => {
    const stored = Array.isArray(value) ? [...(value as unknown[])] : value;
    if ((THREE_SETTING_NAMES as string[]).includes(key)) (patch as Record<string, unknown>)[key] = stored;
    (values as Record<string, unknown>)[key] = stored;
  };
  const proxy = new Proxy(values, {
    set(target, key, given) {
      if (typeof key !== 'string') return false;
      // A three Color (or any { r, g, b }) is taken for a colour, as N8AO takes one.
      const value = key === 'color' && given && typeof given === 'object' && !Array.isArray(given) && 'r' in given ? [given.r, given.g, given.b] : given;
      validateSetting(key, value, target);
      write(key, value);
      return true;
    },
    deleteProperty(_target, key) {
      throw new TypeError(`alchemy-ao/three: configuration.${String(key)} cannot be deleted; set it to a value instead`);
    },
    // Object.defineProperty would put a value in without the check (and the frames would not see it).
    defineProperty(_target, key) {
      throw new TypeError(
        `alchemy-ao/three: configuration.${String(key)} cannot be defined; assign it (configuration.${String(key)} = value), which checks it`,
      );
    },
  });
  return {
    values: proxy,
    patch,
    setPreset(name) {
      if (!Object.prototype.hasOwnProperty.call(PRESETS, name))
        throw new RangeError(`alchemy-ao/three: no preset '${String(name)}' (known: ${Object.keys(PRESETS).join(', ')})`);
      // What of the preset the pass reads: its AO and filter settings (not the full pipeline's
      // guard band, nor the shading), and of those what the preset's technique reads.
      const technique = (PRESETS[name] as Partial<Params>).technique ?? values.technique;
      // A study knob the preset sets away from its default would be lost here: refused, by name.
      for (const [key, value] of Object.entries(PRESETS[name] as Partial<Params>))
        if ((STUDY_ONLY_NAMES as string[]).includes(key) && value !== schema[key as ParamName].value)
          throw new RangeError(
            `alchemy-ao/three: preset '${name}' sets ${key}, one of the study's knobs the pass leaves at its default (createAOOnly takes it)`,
          );
      const applies = ([key]: [string, unknown]) => (THREE_SETTING_NAMES as string[]).includes(key) && techniqueReads(key as ParamName, technique);
      const preset = Object.entries(PRESETS[name] as Partial<Params>).filter(applies);
      // Every value checked against the configuration the whole preset makes, then written, so a
      // preset is applied entirely or not at all (and a step between two of its values, such as
      // its technique beside the old sample count, is never checked on its own).
      const after = { ...values, ...Object.fromEntries(preset) } as AOConfiguration;
      for (const [key, value] of preset) validateSetting(key, value, after);
      for (const [key, value] of preset) write(key, value);
    },
    setDisplayMode(mode) {
      proxy.displayMode = displayModeOf(mode);
    },
    setQualityMode(level) {
      if (!Object.prototype.hasOwnProperty.call(QUALITY_MODES, level))
        throw new RangeError(
          `alchemy-ao/three: no quality mode ${JSON.stringify(level)} (known: ${Object.keys(QUALITY_MODES)
            .map((m) => `'${m}'`)
            .join(', ')})`,
        );
      const named: { samples?: number; slices?: number; resolution?: 'full' | 'half' } = QUALITY_MODES[level];
      // Every level sets the reads (samples, and the slices they are spent on; Medium the
      // schema's), kept whatever the technique is now, so that the order of setQualityMode and
      // technique does not matter; the resolution only where the level names it (as N8AO's
      // setQualityMode leaves halfRes alone).
      const reads = { samples: named.samples ?? schema.samples.value, slices: named.slices ?? schema.slices.value };
      for (const [name, value] of Object.entries(reads)) {
        validateParam(name, value);
        write(name, value);
      }
      if (named.resolution !== undefined) proxy.resolution = named.resolution;
    },
  };
}
