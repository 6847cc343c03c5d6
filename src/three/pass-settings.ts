/**
 * The three.js pass's own settings, declared once: their values, defaults and docs. The GUI-free
 * half of settings.ts, so the docs generator reads it without loading the package.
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
  transparent: {
    // A transparent surface is not where the depth buffer says it is, and the surface behind it
    // shows through: neither should be darkened by it.
    value: false,
    doc: 'false: transparent objects neither cast nor receive AO (they are drawn after it). true: they are treated as opaque.',
  },
} as const;

