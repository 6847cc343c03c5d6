/**
 * The guard band (McGuire, Mara, Luebke, "Scalable Ambient Obscurance", HPG 2012, section 4.4):
 * the G-buffer is drawn past the viewport's edges, so that an occluder just off screen is in the
 * depth buffer the AO reads, while the AO, its filter and the shading run only over the viewport.
 *
 * The band is `guard` pixels on every side. The projection is widened by scaling clip x and y, so
 * a viewport pixel (x, y) is pixel (x + guard, y + guard) of the larger target, exactly: the pixel
 * size stays the same, and every pass that reconstructs positions from the G-buffer does so with
 * the widened projection and its own texture coordinates.
 */
import { mat4Create, mat4Multiply } from './math.js';
import type { Rect } from './gl/targets.js';
import { NOISE_SIZE } from './sampling/noise.js';
import type { Camera } from './scene/camera.js';

const scale = mat4Create();

/**
 * The band for a viewport `height` pixels high and a `guardBand` fraction of it: whole noise
 * tiles (NOISE_SIZE pixels, even), so that the AO passes' 4 x 4 noise tile and the half-resolution grid fall on the
 * viewport's pixels as they do without a band.
 */
export function guardPixels(guardBand: number, height: number): number {
  return NOISE_SIZE * Math.round((guardBand * height) / NOISE_SIZE);
}

/** Where the viewport lies in a target with a band of `guard` pixels. */
export function viewportRegion(out: Rect, guard: number, width: number, height: number): Rect {
  out.x = guard;
  out.y = guard;
  out.width = width;
  out.height = height;
  return out;
}

/**
 * Writes into `out` the camera the G-buffer is drawn with: `camera`'s view, near and far, and its
 * projection widened so that a `width` x `height` viewport lands `guard` pixels in from every
 * edge of a (width + 2 guard) x (height + 2 guard) target. With no band, `camera` itself.
 */
export function guardBandCamera(out: Camera, camera: Camera, guard: number, width: number, height: number): Camera {
  if (guard === 0) return camera;
  out.view = camera.view;
  out.near = camera.near;
  out.far = camera.far;
  // Clip x and y shrink (rows 0 and 1 of the column-major matrix), so the wider view fits the target.
  const sx = width / (width + 2 * guard);
  const sy = height / (height + 2 * guard);
  scale[0] = sx;
  scale[5] = sy;
  mat4Multiply(out.projection, scale, camera.projection);
  return out;
}
