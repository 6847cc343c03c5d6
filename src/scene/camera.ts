/**
 * Cameras. A camera is its two matrices plus the numbers passes need; the orbit camera is the
 * demo's way of making one. Right-handed, looking down -z in view space (gl-matrix conventions).
 */
import { mat4, vec3 } from 'gl-matrix';
import { boundingSphere, type Bounds } from './mesh.js';

export interface Camera {
  /** World -> view. Rigid (rotation + translation), so view-space units are scene units. */
  view: mat4;
  /** View -> clip. Perspective or orthographic. */
  projection: mat4;
  near: number;
  far: number;
}

/** An orbit around a target: angles in degrees, elevation measured up from the horizon. */
export interface OrbitState {
  target: [number, number, number];
  distance: number;
  azimuth: number;
  elevation: number;
  /** Vertical field of view, degrees. */
  fovY: number;
}

export const ELEVATION_LIMIT = 89;

/** The eye position of an orbit state, in world space. */
export function orbitEye(state: OrbitState): vec3 {
  const az = (state.azimuth * Math.PI) / 180;
  const el = (state.elevation * Math.PI) / 180;
  return vec3.fromValues(
    state.target[0] + state.distance * Math.cos(el) * Math.sin(az),
    state.target[1] + state.distance * Math.sin(el),
    state.target[2] + state.distance * Math.cos(el) * Math.cos(az),
  );
}

/**
 * Builds the camera of an orbit state for an aspect ratio. Near and far bracket a scene of
 * bounding radius `sceneRadius` around the target, so depth precision is spent on the scene.
 */
export function orbitCamera(state: OrbitState, aspect: number, sceneRadius: number): Camera {
  const eye = orbitEye(state);
  const view = mat4.lookAt(mat4.create(), eye, state.target, [0, 1, 0]);
  const far = state.distance + sceneRadius * 2;
  const near = Math.max(far / 2000, state.distance - sceneRadius * 2, 0.01);
  const projection = mat4.perspective(mat4.create(), (state.fovY * Math.PI) / 180, aspect, near, far);
  return { view, projection, near, far };
}

/** Returns the state after a drag of (dx, dy) pixels; elevation stays off the poles. */
export function orbitRotate(state: OrbitState, dx: number, dy: number, degreesPerPixel = 0.3): OrbitState {
  const elevation = Math.max(-ELEVATION_LIMIT, Math.min(ELEVATION_LIMIT, state.elevation + dy * degreesPerPixel));
  return { ...state, azimuth: state.azimuth - dx * degreesPerPixel, elevation };
}

/** Returns the state after a zoom by `factor` (> 1 moves away), kept within [min, max]. */
export function orbitZoom(state: OrbitState, factor: number, min: number, max: number): OrbitState {
  return { ...state, distance: Math.max(min, Math.min(max, state.distance * factor)) };
}

/** An orbit that frames `bounds`: aimed at its centre, far enough back to see all of it. */
export function orbitAround(bounds: Bounds): OrbitState {
  const { center, radius } = boundingSphere(bounds);
  return { target: center, distance: radius * 2.2, azimuth: 30, elevation: 25, fovY: 50 };
}

/** The camera paths temporal stability is measured along (the study) and shown with (the demo). */
export const CAMERA_PATHS = ['orbit', 'dolly', 'strafe'] as const;
export type CameraPath = (typeof CAMERA_PATHS)[number];

/** Frames in one pass along a camera path. */
export const CAMERA_PATH_FRAMES = 32;

/**
 * The orbit state `frame` steps along a slow camera path from `start`: an orbit turns 0.5 degrees
 * a frame about the target, a dolly moves 0.5% of the way to the target a frame, a strafe slides
 * eye and target sideways by 0.4% of the distance a frame. Slow enough that a frame moves the
 * image by a few pixels, as a person walking or turning does at 60 frames a second.
 */
export function cameraPath(path: CameraPath, start: OrbitState, frame: number): OrbitState {
  switch (path) {
    case 'orbit':
      return { ...start, azimuth: start.azimuth + 0.5 * frame };
    case 'dolly':
      return { ...start, distance: start.distance * 0.995 ** frame };
    case 'strafe': {
      const az = (start.azimuth * Math.PI) / 180;
      const step = 0.004 * start.distance * frame;
      // The camera's right vector: horizontal, perpendicular to the view direction.
      const right = [Math.cos(az), 0, -Math.sin(az)] as const;
      return { ...start, target: [start.target[0] + right[0] * step, start.target[1], start.target[2] + right[2] * step] };
    }
  }
}
