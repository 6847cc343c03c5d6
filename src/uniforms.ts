/**
 * User settings are not GPU constants: these pure functions turn the schema's values, the camera
 * and the viewport into exactly what each shader reads (XeGTAO's settings -> constants step).
 * They allocate nothing the caller cannot reuse and are unit-tested in Node.
 */
import { mat3, vec3, type mat4 } from 'gl-matrix';
import { DEBUG_VIEWS, type DebugView, type Params } from './params.js';
import { gaussianWeights } from './sampling/gaussian.js';
import type { Camera } from './scene/camera.js';

/** Scalar uniforms of the Alchemy pass (SPEC section 3). */
export interface AlchemyUniforms {
  uProjection: mat4;
  uRadius: number;
  uBias: number;
  /** 2 sigma / N: the estimator's scale folded into one constant. */
  uIntensityScale: number;
  uContrast: number;
  uEpsilon: number;
}

export function alchemyUniforms(params: Params, camera: Camera): AlchemyUniforms {
  return {
    uProjection: camera.projection,
    uRadius: params.radius,
    uBias: params.bias,
    uIntensityScale: (2 * params.intensity) / params.samples,
    uContrast: params.contrast,
    uEpsilon: params.epsilon,
  };
}

export interface BlurUniforms {
  uWeights: Float32Array;
  uDepthTolerance: number;
  uNormalPower: number;
}

export function blurUniforms(params: Params): BlurUniforms {
  return {
    uWeights: gaussianWeights(params.blurRadius, params.blurSigma),
    uDepthTolerance: params.blurDepthTolerance,
    uNormalPower: params.blurNormalPower,
  };
}

/** The world-space unit vector towards a light at (azimuth, elevation) degrees, y up. */
export function lightDirectionWorld(azimuthDeg: number, elevationDeg: number): vec3 {
  const az = (azimuthDeg * Math.PI) / 180;
  const el = (elevationDeg * Math.PI) / 180;
  return vec3.fromValues(Math.cos(el) * Math.sin(az), Math.sin(el), Math.cos(el) * Math.cos(az));
}

export interface ShadingUniforms {
  uProjection: mat4;
  uView: number;
  uAOEnabled: number;
  uAmbient: readonly number[];
  uLightColor: readonly number[];
  uLightDirection: vec3;
  uBackground: readonly number[];
  uFar: number;
}

/** Linear RGB behind the scene. A fixed design choice, not a setting: it only frames the image. */
export const BACKGROUND: readonly [number, number, number] = [0.05, 0.055, 0.065];

export function debugViewIndex(view: DebugView): number {
  return DEBUG_VIEWS.indexOf(view);
}

export function shadingUniforms(params: Params, camera: Camera): ShadingUniforms {
  const toView = mat3.fromMat4(mat3.create(), camera.view);
  const direction = vec3.transformMat3(vec3.create(), lightDirectionWorld(params.lightAzimuth, params.lightElevation), toView);
  return {
    uProjection: camera.projection,
    uView: debugViewIndex(params.debugView),
    uAOEnabled: params.aoEnabled ? 1 : 0,
    uAmbient: params.ambient,
    uLightColor: params.lightColor,
    uLightDirection: vec3.normalize(direction, direction),
    uBackground: BACKGROUND,
    uFar: camera.far,
  };
}

/** `#define VIEW_FINAL 0` ... for the shading shader, so GLSL and the schema share one list. */
export function debugViewDefines(): Record<string, number> {
  return Object.fromEntries(DEBUG_VIEWS.map((view, i) => [`VIEW_${view.replace(/[A-Z]/g, (c) => `_${c}`).toUpperCase()}`, i]));
}
