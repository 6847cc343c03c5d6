import type { ParamSpec } from '../../params.js';

/** Crytek SSAO's own settings (Mittring 2007): its depth test's bias and the power of its result. */
export const CRYTEK_SETTINGS = {
  crytekBias: {
    kind: 'number',
    group: 'ao',
    techniques: ['crytek'],
    value: 0.02,
    min: 0,
    max: Infinity,
    sliderMax: 0.5,
    step: 0.001,
    label: 'Crytek depth bias',
    // 2 cm: above the depth error of a flat floor seen at a grazing angle, below any real crease.
  },
  crytekPower: {
    kind: 'number',
    group: 'ao',
    techniques: ['crytek'],
    value: 2,
    min: 0.1,
    max: 10,
    step: 0.1,
    symbol: 'p',
    label: 'Crytek power',
    // Matches the Alchemy default's contrast k; the thesis used 3 with r = 0.1.
  },
} as const satisfies Record<string, ParamSpec>;
