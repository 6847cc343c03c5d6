import type { ParamSpec } from '../../params.js';
import { SAMPLER_NAMES } from '../../sampling/kernel.js';
import { KERNEL_TECHNIQUES } from '../names.js';

/** The settings the kernel estimators (Alchemy, Crytek) share: how the kernel is made and stored, and the unit their lengths are in. */
export const KERNEL_SETTINGS = {
  sampler: {
    kind: 'enum',
    group: 'ao',
    techniques: KERNEL_TECHNIQUES,
    value: 'random',
    options: SAMPLER_NAMES,
    studyOnly: true,
    label: 'sampler',
    // The original Alchemy choice; the study compares the others against it.
  },
  kernelStorage: {
    kind: 'enum',
    group: 'ao',
    techniques: KERNEL_TECHNIQUES,
    value: 'texture',
    options: ['texture', 'uniforms'],
    compileTime: true,
    studyOnly: true,
    label: 'kernel storage',
    // The texture: any N with one fetch per sample, and the faster of the two on SwiftShader
    // (docs/performance.md). On a GPU both are cheap beside the depth reads.
  },
  relativeToRadius: {
    kind: 'boolean',
    group: 'ao',
    techniques: KERNEL_TECHNIQUES,
    value: true,
    label: 'relative to r',
    // Alchemy's sum has units of 1 / length: with sigma in scene units, settings made for a 12 m
    // room blacken a 15 cm bunny (further from the truth than no AO at all: docs/study.md). Relative
    // to r, one setting fits every scale, and at r = 1 nothing changes.
  },
  seed: {
    kind: 'number',
    group: 'ao',
    techniques: KERNEL_TECHNIQUES,
    value: 1,
    min: 0,
    max: 2147483647,
    step: 1,
    integer: true,
    studyOnly: true,
    label: 'seed',
    // Any fixed value: the point is that one seed gives one image.
  },
} as const satisfies Record<string, ParamSpec>;
