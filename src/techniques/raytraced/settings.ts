import type { ParamSpec } from '../../params.js';

/** The ray-traced technique's own settings: how many rays a pixel each frame, and how far off its surface a ray starts. */
export const RAYTRACED_SETTINGS = {
  rays: {
    kind: 'number',
    group: 'ao',
    techniques: ['raytraced'],
    value: 4,
    min: 1,
    max: 64,
    step: 1,
    integer: true,
    label: 'rays a pixel',
    // Four: one frame is noisy but the filter makes it an image, and a still view accumulates
    // them towards the truth (each frame traces the next points of the sequence).
  },
  rayOffset: {
    kind: 'number',
    group: 'ao',
    techniques: ['raytraced'],
    value: 0.001,
    min: 0,
    max: 0.1,
    step: 0.0005,
    label: 'ray offset',
    // Per unit of 1 + |z|: a point read back from a float depth buffer lies up to about 1e-4 |z|
    // off its surface, and a ray that starts behind it is hidden by the surface itself. The
    // study's ray tracer pushes off by the same rule, so the two agree at convergence.
  },
} as const satisfies Record<string, ParamSpec>;
