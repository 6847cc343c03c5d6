/**
 * The three.js pass's configuration: the schema's AO and filter settings (src/params.ts, checked
 * as the schema checks them) and three settings of its own. It is a plain-looking object, as
 * N8AO's is, that refuses a bad value when it is set, so the frame keeps its last good setting.
 */
import { ShaderChunk } from 'three';
import { PIPELINE_ONLY_NAMES, PRESETS, paramNames, schema, validateParam, type ParamName, type Params, type PipelineOnlyName, type PresetName } from 'alchemy-ao';
import { patchAomapChunk } from './indirect.js';
import { DISPLAY_MODES, MODES, PASS_SETTINGS } from './pass-settings.js';

type Schema = typeof schema;
/** The schema settings the pass reads: those of its AO and filter groups. */
export type AOSettingName = Exclude<{ [K in ParamName]: Schema[K]['group'] extends 'ao' | 'blur' ? K : never }[ParamName], PipelineOnlyName>;
export const AO_SETTING_NAMES = paramNames.filter((name) => (schema[name].group === 'ao' || schema[name].group === 'blur') && !(PIPELINE_ONLY_NAMES as string[]).includes(name)) as AOSettingName[];

export { MODES, DISPLAY_MODES, PASS_SETTINGS } from './pass-settings.js';

export type Mode = (typeof MODES)[number];
export type DisplayMode = (typeof DISPLAY_MODES)[number];
export type AOConfiguration = Pick<Params, AOSettingName> & { mode: Mode; displayMode: DisplayMode; transparent: boolean };

/** N8AO's setting names, so a configuration copied from N8AO gets told what ours are called. */
const N8AO_NAMES: Record<string, string> = {
  aoRadius: 'radius (world units, as N8AO)',
  aoSamples: 'samples',
  distanceFalloff: 'range (in radii)',
  halfRes: "resolution: 'half'",
  renderMode: 'displayMode',
  denoiseRadius: 'blurRadius',
  denoiseSamples: 'blurRadius',
  intensity: "intensity (technique 'alchemy'), or a technique with no intensity at all ('gtao')",
  gammaCorrection: 'nothing (the pass writes linear light; the composer output pass encodes it)',
};

function validateSetting(name: string, value: unknown): void {
  if (name === 'mode' || name === 'displayMode') {
    const options: readonly string[] = PASS_SETTINGS[name].options;
    if (typeof value !== 'string' || !options.includes(value)) throw new RangeError(`alchemy-ao/three: configuration.${name} = ${JSON.stringify(value)} is not one of ${options.map((o) => `'${o}'`).join(', ')}`);
    // A three whose shader chunk cannot take the patch refuses the mode here, and the frame stays in multiply.
    if (name === 'mode' && value === 'indirect') patchAomapChunk(ShaderChunk.aomap_fragment);
    return;
  }
  if (name === 'transparent') {
    if (typeof value !== 'boolean') throw new TypeError(`alchemy-ao/three: configuration.transparent must be true or false, got ${JSON.stringify(value)}`);
    return;
  }
  if ((PIPELINE_ONLY_NAMES as string[]).includes(name)) {
    throw new TypeError(`alchemy-ao/three: configuration.${name} is the full pipeline's setting: the pass reads the depth three draws at the viewport's size`);
  }
  if (!(AO_SETTING_NAMES as string[]).includes(name)) {
    const hint = N8AO_NAMES[name] ? ` (N8AO's name; here: ${N8AO_NAMES[name]})` : '';
    throw new TypeError(`alchemy-ao/three: configuration has no setting '${name}'${hint}; known: ${[...AO_SETTING_NAMES, ...Object.keys(PASS_SETTINGS)].join(', ')}`);
  }
  validateParam(name, value);
}

export interface Configuration {
  /** The settings; assigning one checks it first and throws TypeError or RangeError without changing anything. */
  readonly values: AOConfiguration;
  /** The AO and filter settings alone, as a patch over the schema's defaults: what createAOOnly's render takes. */
  readonly patch: Partial<Params>;
  /** Applies a named preset (its AO and filter settings; the rest stay). */
  setPreset(name: PresetName): void;
}

export function createConfiguration(): Configuration {
  const values = {
    ...(Object.fromEntries(AO_SETTING_NAMES.map((name) => [name, schema[name].value])) as Pick<Params, AOSettingName>),
    mode: PASS_SETTINGS.mode.value,
    displayMode: PASS_SETTINGS.displayMode.value,
    transparent: PASS_SETTINGS.transparent.value as boolean,
  };
  const patch: Partial<Params> = {};
  const proxy = new Proxy(values, {
    set(target, key, value) {
      if (typeof key !== 'string') return false;
      validateSetting(key, value);
      if ((AO_SETTING_NAMES as string[]).includes(key)) (patch as Record<string, unknown>)[key] = value;
      (target as Record<string, unknown>)[key] = value;
      return true;
    },
    deleteProperty(_target, key) {
      throw new TypeError(`alchemy-ao/three: configuration.${String(key)} cannot be deleted; set it to a value instead`);
    },
  });
  return {
    values: proxy,
    patch,
    setPreset(name) {
      if (!Object.prototype.hasOwnProperty.call(PRESETS, name)) throw new RangeError(`alchemy-ao/three: no preset '${String(name)}' (known: ${Object.keys(PRESETS).join(', ')})`);
      const preset = PRESETS[name] as Partial<Params>;
      // Checked as a whole first, so a preset is applied entirely or not at all.
      for (const [key, value] of Object.entries(preset)) validateSetting(key, value);
      for (const [key, value] of Object.entries(preset)) (proxy as Record<string, unknown>)[key] = value;
    },
  };
}
