/**
 * The three.js pass's own settings, declared once: their values, defaults and docs. The half of
 * settings.ts that imports neither three nor the package, so the docs generator reads it alone.
 */
export const MODES = ['multiply', 'indirect'] as const;
export const DISPLAY_MODES = ['combined', 'ao', 'off', 'split'] as const;

/** The pass's own settings, declared once: defaults and docs (the README's table reads these). */
export const PASS_SETTINGS = {
  mode: {
    options: MODES,
    // The same frame a post-process AO gives, so a switch from another pass changes nothing else.
    value: 'multiply' as (typeof MODES)[number],
    doc: "multiply: the obscurance multiplies the whole frame (a post-process, as other web AO does). indirect: it reaches three's lit materials (Standard, Physical, Lambert, Phong, Toon) as their ambient-occlusion term, so it darkens ambient and indirect light only, and direct light stays as it is.",
  },
  displayMode: {
    options: DISPLAY_MODES,
    value: 'combined' as (typeof DISPLAY_MODES)[number],
    doc: 'combined: the frame with AO. ao: the obscurance alone (1 = white). off: the frame without AO (the pass skips its work). split: AO on the left half only.',
  },
  strength: {
    // 1 leaves the estimate as the technique made it: its calibration is the study's.
    value: 1,
    min: 0,
    max: 8,
    doc: "A power on the obscurance, A^strength, whatever the technique (what N8AO's intensity does): 2 darkens what is occluded, 0.5 lightens it, 0 turns AO off; an open surface (A = 1) stays as it is.",
  },
  color: {
    // Black: plain AO, which darkens towards black as light would.
    value: [0, 0, 0] as [number, number, number],
    doc: "Linear RGB, each in [0, 1]: the colour occlusion fades to (N8AO's color), the frame becoming frame x mix(color, 1, A) in the multiply mode and the AO display. Indirect mode darkens three's own ambient-occlusion term, which has no colour, and refuses any colour but black.",
  },
  transparent: {
    // A transparent surface is not where the depth buffer says it is, and the surface behind it
    // shows through: neither should be darkened by it.
    value: false,
    doc: 'false: transparent objects neither cast nor receive AO (they are drawn after it). true: they are treated as opaque.',
  },
} as const;

/**
 * N8AO's quality levels (setQualityMode), as settings of ours: the sample count N (the kernel
 * techniques' samples; the slice estimators march N / (2 slices) steps a side of each slice,
 * rounded, at most SLICE_MAX_STEPS), the slice estimators' slices, and the resolution.
 * docs/three.md's table of the levels says what each level reads. Medium is the schema's
 * defaults (setQualityMode reads them there, so they are written once); each other level says
 * what it changes.
 */
export const QUALITY_MODES = {
  Performance: { samples: 8, slices: 1, resolution: 'half' },
  Low: { samples: 8, slices: 1 },
  Medium: {},
  High: { samples: 32, slices: 3 },
  Ultra: { samples: 64, slices: 4 },
} as const satisfies Record<string, { samples?: number; slices?: number; resolution?: 'full' | 'half' }>;
