/**
 * The one parameter schema. Every user-facing setting is declared exactly once, with its
 * default, range and label: here, or, for an estimator's own settings, in its folder's
 * settings.ts (src/techniques/<name>/), spread in here. Defaults, validation, the lil-gui panel,
 * the HUD and the README table are all derived from it; no other file writes a default. Each
 * setting's sentence of documentation is in src/param-docs.ts (or the folder's docs.ts), keyed by
 * these names (its type requires one for every setting), so that an app's bundle, which validates
 * but never explains, carries none of the prose.
 */
import { SAMPLER_NAMES } from './sampling/kernel.js';
import { SCREEN_TECHNIQUES, TECHNIQUES, type Technique } from './techniques/names.js';
import { ESTIMATOR_SETTINGS } from './techniques/settings.js';
import { sliceLayoutProblem } from './techniques/slice/layout.js';

/** Which part of the frame a parameter belongs to (a folder in the panel, a block in the docs). */
export type ParamGroup = 'ao' | 'blur' | 'temporal' | 'shading' | 'view';

/**
 * The groups whose settings make the obscurance (the estimator, its filter, its accumulation):
 * what the AO-only mode and the three.js passes take, what a preset sets and the overlay lists.
 */
export const OBSCURANCE_GROUPS = ['ao', 'blur', 'temporal'] as const satisfies readonly ParamGroup[];
export type ObscuranceGroup = (typeof OBSCURANCE_GROUPS)[number];

interface ParamBase {
  label: string;
  group: ParamGroup;
  /** True when a change rebuilds a program (a loop bound or a #define), not just a uniform. */
  compileTime?: boolean;
  /** The techniques that read it, where not every one does (the panel greys it out for the others). */
  techniques?: readonly Technique[];
  /**
   * Read by the full pipeline only: the AO-only mode and the three.js passes take a depth buffer
   * the app (or three) drew, and refuse a value other than the default.
   */
  pipelineOnly?: boolean;
  /**
   * A knob the study turns to explain an estimator (how its kernel is drawn, stored and seeded,
   * a numerical guard), not one an app tunes: the pipeline and the AO-only mode take it, the
   * three.js passes' configuration does not (alchemy-ao/three STUDY_ONLY_NAMES).
   */
  studyOnly?: boolean;
}

export interface NumberParam extends ParamBase {
  kind: 'number';
  value: number;
  min: number;
  /** Infinity where the value has no upper bound (a length: scenes come in any unit). */
  max: number;
  /** True when `min` itself is refused (a radius must be > 0). */
  minExclusive?: boolean;
  /**
   * The panel's slider range where `max` is Infinity. For a `length`, a multiple of the loaded
   * scene's bounding-sphere radius; otherwise in the setting's own units.
   */
  sliderMax?: number;
  /** A length in scene units: its slider follows the loaded scene's size. */
  length?: boolean;
  step: number;
  integer?: boolean;
  /** The symbol the papers and the shaders use, e.g. "sigma". */
  symbol?: string;
}

export interface EnumParam<T extends string = string> extends ParamBase {
  kind: 'enum';
  value: T;
  options: readonly T[];
}

export interface BooleanParam extends ParamBase {
  kind: 'boolean';
  value: boolean;
}

/** A linear RGB colour, each channel in [0, 1]. */
export interface ColorParam extends ParamBase {
  kind: 'color';
  value: readonly [number, number, number];
}

export type ParamSpec = NumberParam | EnumParam | BooleanParam | ColorParam;

/** Debug views: what the shading pass writes to the screen. */
export const DEBUG_VIEWS = ['final', 'split', 'aoBlurred', 'aoRaw', 'clay', 'positions', 'normals', 'albedo', 'depth'] as const;
export type DebugView = (typeof DEBUG_VIEWS)[number];

export { TECHNIQUES, KERNEL_TECHNIQUES, SLICE_TECHNIQUES, SCREEN_TECHNIQUES, type Technique } from './techniques/names.js';
export const SAMPLERS = SAMPLER_NAMES;
/** none; the thesis' 2D bilateral; the separable depth/normal bilateral; separable Gaussian; 4x4 box. */
export const FILTERS = ['none', 'bilateral2d', 'bilateral', 'gaussian', 'box'] as const;
export type Filter = (typeof FILTERS)[number];

export const schema = {
  // --- ambient obscurance (McGuire et al., HPG 2011) -----------------------------------------------
  technique: {
    kind: 'enum',
    group: 'ao',
    value: 'gtao',
    options: TECHNIQUES,
    compileTime: true,
    label: 'technique',
    // GTAO estimates the cosine-weighted visibility the ray-traced truth measures, at the lowest
    // cost of the two estimators that do (the bitmask's sectors cost more a step); docs/study.md
    // compares every technique against that truth by scene class. Alchemy, the algorithm this
    // project is named after, and Crytek stay for comparison.
  },
  samples: {
    kind: 'number',
    group: 'ao',
    techniques: SCREEN_TECHNIQUES,
    value: 16,
    min: 4,
    max: 576,
    step: 1,
    integer: true,
    compileTime: true,
    symbol: 'N',
    label: 'samples N',
    // The paper used 12; 16 leaves noise that a 4x4-tile blur removes, at interactive cost.
  },
  resolution: {
    kind: 'enum',
    group: 'ao',
    value: 'full',
    options: ['full', 'half'],
    label: 'AO resolution',
    // Full by default: the reference images and the study measure the estimator itself. Half
    // costs a fraction as much (docs/performance.md); the study reports its error.
  },
  guardBand: {
    kind: 'number',
    group: 'ao',
    value: 0.05,
    min: 0,
    max: 0.5,
    step: 0.01,
    pipelineOnly: true,
    label: 'guard band',
    // A twentieth of the height: the study finds most of a four times wider band's gain inside
    // buildings at a quarter of its extra G-buffer pixels, and nothing worse anywhere (an object
    // seen whole is unchanged). The band is a fraction of the height, not of r: how far past the
    // edge an occluder can lie and still count is the projected radius, largest for the nearest
    // surfaces, so no fixed count of r covers every view.
  },
  radius: {
    kind: 'number',
    group: 'ao',
    value: 1,
    min: 0,
    minExclusive: true,
    max: Infinity,
    length: true,
    sliderMax: 0.5,
    step: 0.001,
    symbol: 'r',
    label: 'radius r',
    // A metre: the size of the room's furniture, so creases and contact read at a glance.
  },
  range: {
    kind: 'number',
    group: 'ao',
    techniques: SCREEN_TECHNIQUES,
    value: 2,
    min: 0,
    max: 100,
    step: 0.05,
    symbol: 'R',
    label: 'range R',
    // The truth the study measures against counts an occluder only within r of the shaded point.
    // A column seen in front of a far wall lands inside the wall's screen-space kernel while lying
    // metres in front of it, and without a range it darkens a halo around itself. 1 fades such
    // occluders out between 3 r / 4 and r, the truth's own bound; the study finds 2 closer to the
    // truth for GTAO (its march finds fewer occluders than the truth's rays, and a wider range
    // makes up part of it) and no worse for Alchemy. The bitmask cuts its slabs at R r instead of
    // fading them (shaders/bitmask.frag.glsl), and at N = 16 is closer to the truth at R = 2 too.
  },
  // Each estimator's own settings and its family's (src/techniques/<name>/settings.ts).
  ...ESTIMATOR_SETTINGS,
  // --- blur ---------------------------------------------------------------------------------
  filter: {
    kind: 'enum',
    group: 'blur',
    value: 'bilateral',
    options: FILTERS,
    label: 'filter',
    // The Alchemy paper's choice: keeps AO from bleeding across depth edges.
  },
  blurRadius: {
    kind: 'number',
    group: 'blur',
    value: 2,
    min: 1,
    max: 8,
    step: 1,
    integer: true,
    compileTime: true,
    label: 'blur radius',
    // With sigma 1.7 a radius of 2 spans the 4-pixel noise tile and cancels it exactly (see
    // blurSigma), in 3 reads per direction: the default that keeps the blur under a quarter of the AO pass.
  },
  blurSigma: {
    kind: 'number',
    group: 'blur',
    value: 1.7,
    min: 0.5,
    max: 8,
    step: 0.1,
    symbol: 'sigma_s',
    label: 'blur sigma_s',
    // At radius 2, sigma = 2 / sqrt(2 ln 2) = 1.70 makes G(2) = G(0) / 2, so the 5 taps' response
    // at the noise tile's period of 4 pixels, G(0) + 2 G(1) cos(pi/2) + 2 G(2) cos(pi), is 0: the
    // tile's pattern is removed exactly, in each direction. (The thesis used sigma_s 3 at radius 4.)
  },
  blurRangeSigma: {
    kind: 'number',
    group: 'blur',
    value: 0.3,
    min: 0.01,
    max: 10,
    step: 0.01,
    symbol: 'sigma_r',
    label: 'range sigma_r',
    // A neighbour 0.3 away in AO keeps 60% weight: small noise averages out, a hard contact edge survives.
  },
  blurDepthTolerance: {
    kind: 'number',
    group: 'blur',
    value: 0.02,
    min: 0.001,
    max: 1,
    step: 0.001,
    label: 'depth tolerance',
    // 2% of the depth: neighbours on the same surface pass, a silhouette edge does not.
  },
  blurNormalPower: {
    kind: 'number',
    group: 'blur',
    value: 8,
    min: 0,
    max: 64,
    step: 1,
    label: 'normal power',
    // 8 halves a neighbour's weight at 24 degrees. Depth alone (0, SAO's and the Alchemy paper's
    // filter) finds silhouettes but not creases, where the depth runs on continuously: the blur
    // then spreads a crease's dark line over both faces, which the study finds to be much of the
    // error inside buildings (ribs, mouldings, cornices). It costs two more reads per tap pair.
  },
  temporal: {
    kind: 'boolean',
    group: 'temporal',
    value: false,
    label: 'temporal',
    // Off by default: one frame then depends on nothing before it (the study's references, the
    // screenshot tests, apps that render one still). docs/temporal.md measures what it buys.
  },
  temporalBlend: {
    kind: 'number',
    group: 'temporal',
    value: 0.1,
    min: 0.02,
    max: 1,
    step: 0.01,
    symbol: 'alpha',
    label: 'temporal blend alpha',
    // A tenth: about ten frames of memory, so a still camera converges within a third of a second
    // at 30 fps and a history that the clamp lets through fades as fast.
  },
  // --- shading (Rouabeh 2018, §4.3-4.4, pass 4) ---------------------------------------------------
  aoEnabled: {
    kind: 'boolean',
    group: 'shading',
    value: true,
    label: 'AO on',
    // The point of the project; off shows what the ambient term looks like without it.
  },
  ambient: {
    kind: 'color',
    group: 'shading',
    value: [0.58, 0.6, 0.64],
    label: 'ambient Ka',
    // A strong, slightly blue sky term, stronger than the key light, so the AO shapes the image.
  },
  lightColor: {
    kind: 'color',
    group: 'shading',
    value: [0.5, 0.47, 0.42],
    label: 'light colour',
    // A warm key light, weaker than the ambient so the AO stays visible.
  },
  lightAzimuth: {
    kind: 'number',
    group: 'shading',
    value: 35,
    min: -180,
    max: 180,
    step: 1,
    label: 'light azimuth',
    // From the front right, so the room's back wall is lit.
  },
  lightElevation: {
    kind: 'number',
    group: 'shading',
    value: 55,
    min: -90,
    max: 90,
    step: 1,
    label: 'light elevation',
    // High enough that the floor is lit, low enough to model the objects.
  },
  // --- view -----------------------------------------------------------------------------------
  debugView: {
    kind: 'enum',
    group: 'view',
    value: 'final',
    options: DEBUG_VIEWS,
    label: 'debug view',
    // The shaded frame; the rest show each buffer of the pipeline.
  },
} as const satisfies Record<string, ParamSpec>;

export type Schema = typeof schema;

/** Whether `technique` reads the setting `name` (the schema's `techniques`; every technique where it names none). */
export const techniqueReads = (name: ParamName, technique: Technique): boolean => (schema[name] as ParamSpec).techniques?.includes(technique) ?? true;

/** Whether a setting is one of OBSCURANCE_GROUPS'. */
export const isObscuranceSetting = (name: ParamName): boolean => (OBSCURANCE_GROUPS as readonly ParamGroup[]).includes(schema[name].group);
export type ParamName = keyof Schema;

type ValueOf<S> = S extends { kind: 'number' }
  ? number
  : S extends { kind: 'boolean' }
    ? boolean
    : S extends { kind: 'color' }
      ? [number, number, number]
      : S extends { kind: 'enum'; options: readonly (infer T)[] }
        ? T
        : never;

/** The full set of settings, typed from the schema. */
export type Params = { -readonly [K in ParamName]: ValueOf<Schema[K]> };

export const paramNames = Object.keys(schema) as ParamName[];

/** The settings only the full pipeline reads (`pipelineOnly`): the AO-only mode and the three.js passes have none of them. */
export type PipelineOnlyName = { [K in ParamName]: Schema[K] extends { pipelineOnly: true } ? K : never }[ParamName];
export const PIPELINE_ONLY_NAMES = paramNames.filter((name) => (schema[name] as { pipelineOnly?: boolean }).pipelineOnly) as PipelineOnlyName[];

/** The study's own knobs (`studyOnly`): the three.js passes' configuration leaves them out. */
export type StudyOnlyName = { [K in ParamName]: Schema[K] extends { studyOnly: true } ? K : never }[ParamName];
export const STUDY_ONLY_NAMES = paramNames.filter((name) => (schema[name] as { studyOnly?: boolean }).studyOnly) as StudyOnlyName[];

/** The settings an app's AO takes (the AO-only mode's patch; the three.js passes' configuration less STUDY_ONLY_NAMES): OBSCURANCE_GROUPS' less the full pipeline's own. */
export type AOSettingName = Exclude<{ [K in ParamName]: Schema[K]['group'] extends ObscuranceGroup ? K : never }[ParamName], PipelineOnlyName>;
export const AO_SETTING_NAMES = paramNames.filter((name) => isObscuranceSetting(name) && !(PIPELINE_ONLY_NAMES as string[]).includes(name)) as AOSettingName[];

/** A fresh object of every default. */
export function defaultParams(): Params {
  const out: Record<string, unknown> = {};
  for (const name of paramNames) {
    const spec: ParamSpec = schema[name];
    out[name] = spec.kind === 'color' ? [...spec.value] : spec.value;
  }
  return out as Params;
}

/** A number setting's range as a reader writes it: [0, 2], (0, inf), [1e-6, inf). */
export function describeRange(spec: NumberParam): string {
  const upper = Number.isFinite(spec.max) ? `${spec.max}]` : 'inf)';
  return `${spec.minExclusive ? '(' : '['}${spec.min}, ${upper}`;
}

/**
 * Checks one value against its declaration.
 * @throws TypeError for an unknown name or a value of the wrong type, RangeError for a number
 * outside its range (infinities included), a non-integer where an integer is required, or an
 * unknown enum option.
 * Each message names the option, the value and what was expected.
 */
export function validateParam(name: string, value: unknown): void {
  if (!Object.prototype.hasOwnProperty.call(schema, name)) {
    throw new TypeError(`alchemy-ao: unknown option '${name}' (known: ${paramNames.join(', ')})`);
  }
  const spec: ParamSpec = schema[name as ParamName];
  const shown = typeof value === 'string' ? `'${value}'` : Array.isArray(value) ? `[${value.join(', ')}]` : String(value);
  switch (spec.kind) {
    case 'number':
      if (typeof value !== 'number' || Number.isNaN(value)) {
        throw new TypeError(`alchemy-ao: option '${name}' must be a number, got ${shown}`);
      }
      if (!Number.isFinite(value) || value < spec.min || value > spec.max || (spec.minExclusive && value === spec.min)) {
        throw new RangeError(`alchemy-ao: option '${name}' = ${shown} is outside ${describeRange(spec)}`);
      }
      if (spec.integer && !Number.isInteger(value)) {
        throw new RangeError(`alchemy-ao: option '${name}' = ${shown} must be an integer in [${spec.min}, ${spec.max}]`);
      }
      return;
    case 'boolean':
      if (typeof value !== 'boolean') throw new TypeError(`alchemy-ao: option '${name}' must be a boolean, got ${shown}`);
      return;
    case 'enum':
      if (typeof value !== 'string') throw new TypeError(`alchemy-ao: option '${name}' must be a string, got ${shown}`);
      if (!(spec.options as readonly string[]).includes(value)) {
        throw new RangeError(`alchemy-ao: option '${name}' = ${shown} is not one of ${spec.options.map((o) => `'${o}'`).join(', ')}`);
      }
      return;
    case 'color':
      // Indexed, not .some(): a sparse array's holes are skipped by .some() and would pass.
      if (!Array.isArray(value) || value.length !== 3) throw new TypeError(`alchemy-ao: option '${name}' must be an [r, g, b] array of numbers, got ${shown}`);
      for (let i = 0; i < 3; i++) {
        const c: unknown = value[i];
        if (typeof c !== 'number' || Number.isNaN(c))
          throw new TypeError(
            `alchemy-ao: option '${name}' must be an [r, g, b] array of numbers, got ${shown} (channel ${i} is ${c === undefined ? 'missing' : String(c)})`,
          );
        if (c < 0 || c > 1) throw new RangeError(`alchemy-ao: option '${name}' = ${shown} has a channel outside [0, 1]`);
      }
      return;
  }
}

/**
 * Returns `base` with `patch` applied, after validating every patched value. `base` is not
 * modified, so a rejected patch leaves the caller's settings (and the frame) as they were.
 */
export function withParams(base: Params, patch: Partial<Params>): Params {
  if (typeof patch !== 'object' || patch === null || Array.isArray(patch))
    throw new TypeError(
      `alchemy-ao: withParams needs a patch object of settings, got ${patch === null ? 'null' : Array.isArray(patch) ? 'an array' : typeof patch}`,
    );
  for (const [name, value] of Object.entries(patch)) validateParam(name, value);
  const next = { ...base, ...patch } as Params;
  for (const name of paramNames) {
    if (schema[name].kind === 'color') (next as Record<string, unknown>)[name] = [...(next[name] as number[])];
  }
  const problem = settingsProblem(next);
  if (problem) throw new RangeError(`alchemy-ao: ${problem}`);
  return next;
}

/**
 * Why settings that are each valid cannot run together, or undefined: the one rule across
 * settings (a slice estimator's N past what its slices march: sliceLayoutProblem). withParams,
 * validateParams and the three.js configuration all ask it, so every way in refuses the same.
 */
export function settingsProblem(params: Pick<Params, 'technique' | 'samples' | 'slices'>): string | undefined {
  return sliceLayoutProblem(params);
}

/**
 * Checks a whole Params object (one an app built by hand rather than with withParams): every
 * setting present and valid. Throws the first problem, naming the setting.
 */
export function validateParams(params: Params): void {
  if (typeof params !== 'object' || params === null)
    throw new TypeError(`alchemy-ao: params must be an object of settings (defaultParams(), withParams()), got ${params === null ? 'null' : typeof params}`);
  for (const name of paramNames) {
    if (!(name in params)) throw new TypeError(`alchemy-ao: params lacks '${name}' (build it with withParams(defaultParams(), patch))`);
    validateParam(name, params[name]);
  }
  const problem = settingsProblem(params);
  if (problem) throw new RangeError(`alchemy-ao: ${problem}`);
}

/**
 * Whether two values of a setting are the same: numbers, strings and booleans as they are, a colour
 * channel by channel (sameSettings compares with it).
 */
export function sameSetting(a: unknown, b: unknown): boolean {
  if (!Array.isArray(a)) return a === b;
  if (!Array.isArray(b) || a.length !== b.length) return false;
  for (let i = 0; i < a.length; i++) if (a[i] !== b[i]) return false;
  return true;
}

/**
 * The one "did the settings change" check: whether `a` and `b` hold the same value (sameSetting)
 * for each of `names`, or, without names, name the same settings with the same values (two
 * patches). The renderer's check below and the AO-only mode's patch ask it every frame, so it
 * allocates nothing; the temporal stage asks it when settings are pushed, whether the change
 * touches the obscurance.
 */
export function sameSettings(a: Partial<Params>, b: Partial<Params>, names?: readonly ParamName[]): boolean {
  if (a === b) return true;
  if (names) {
    for (const name of names) if (!sameSetting(a[name], b[name])) return false;
    return true;
  }
  let keys = 0;
  for (const key in a) {
    keys++;
    if (!(key in b) || !sameSetting(a[key as ParamName], b[key as ParamName])) return false;
  }
  for (const _ in b) keys--;
  return keys === 0;
}

/** A copy of a settings record that later changes to it, or to its colours in place, cannot reach. */
export function copySettings<T extends Partial<Params>>(settings: T): T {
  const copy = {} as Record<string, unknown>;
  for (const [name, value] of Object.entries(settings)) copy[name] = Array.isArray(value) ? [...value] : value;
  return copy as T;
}

/**
 * Remembers the last Params object a renderer validated, field by field, so that a frame with the
 * same settings costs a comparison (no allocation) and any change, in place or a new object, is
 * validated before it reaches a shader. It answers the validated copy when the settings changed
 * (what the renderer pushes to its passes: Pass.configure), undefined when they did not.
 */
export function createParamsCheck(): (params: Params) => Params | undefined {
  let seen: Params | undefined;
  return (params) => {
    // Against a copy (never `seen === params`): a change made in place is seen.
    if (seen && typeof params === 'object' && params !== null && sameSettings(params, seen, paramNames)) return undefined;
    seen = undefined;
    validateParams(params);
    seen = copySettings(params);
    return seen;
  };
}
