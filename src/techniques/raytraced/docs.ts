import type { RAYTRACED_SETTINGS } from './settings.js';

export const RAYTRACED_DOCS: { readonly [K in keyof typeof RAYTRACED_SETTINGS]: string } = {
  rays: "Ray-traced only: cosine-distributed rays traced a pixel each frame against the scene's triangles. A still view with `temporal` on accumulates them without limit, so the frame converges to the ray-traced truth.",
  rayOffset:
    'Ray-traced only: how far along the normal a ray starts off its surface, per unit of 1 + |z| (a point read back from a float depth buffer lies a little off its triangle). Too large and a crease loses its contact shadow.',
};
