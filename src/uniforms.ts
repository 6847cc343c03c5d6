/**
 * User settings are not GPU constants: these pure functions turn the schema's values, the camera
 * and the viewport into exactly what each shader reads (XeGTAO's settings -> constants step).
 * Each writes into a record or vector the caller keeps, and they are unit-tested in Node.
 */
import type { mat3, vec3, mat4 } from 'gl-matrix';
import { mat3Create, mat3FromMat4, vec3Normalize, vec3TransformMat3 } from './math.js';
import { DEBUG_VIEWS, type DebugView, type Params } from './params.js';
import { gaussianWeights, pairedTaps } from './sampling/gaussian.js';
import type { Camera } from './scene/camera.js';

/** The uniforms shaders/chunks/projection.glsl reads: view space to texture coordinates and back. */
export interface ProjectionConstants {
  uToTexture: Float32Array;
  uToView: Float32Array;
}

/** A record for projectionConstants to write into: a pass makes one and fills it every frame. */
export const createProjectionConstants = (): ProjectionConstants => ({ uToTexture: new Float32Array(8), uToView: new Float32Array(8) });

/**
 * The projection to and from texture coordinates (shaders/chunks/projection.glsl derives them),
 * written into `out`. Valid for projections whose w row is (0, 0, m23, m33): perspective and
 * orthographic.
 */
export function projectionConstants(projection: mat4, out: ProjectionConstants = createProjectionConstants()): ProjectionConstants {
  const m = projection; // column-major: m[c * 4 + r]
  const { uToTexture: toTexture, uToView: toView } = out;
  // Element by element: this runs every frame, and an array literal would be a fresh allocation.
  toTexture[0] = m[0]! / 2;
  toTexture[1] = m[5]! / 2;
  toTexture[2] = m[8]! / 2;
  toTexture[3] = m[9]! / 2;
  toTexture[4] = m[12]! / 2;
  toTexture[5] = m[13]! / 2;
  toTexture[6] = m[11]!;
  toTexture[7] = m[15]!;
  toView[0] = 2 / m[0]!;
  toView[1] = 2 / m[5]!;
  toView[2] = -1 / m[0]!;
  toView[3] = -1 / m[5]!;
  toView[4] = -m[8]! / m[0]!;
  toView[5] = -m[9]! / m[5]!;
  toView[6] = -m[12]! / m[0]!;
  toView[7] = -m[13]! / m[5]!;
  return out;
}

/** The unit the scale-dependent settings are measured in: r with relativeToRadius, else 1 scene unit. */
export const lengthUnit = (params: Params) => (params.relativeToRadius ? params.radius : 1);

/**
 * The range weight w(d) = clamp(a - b d, 0, 1) of an occluder at distance d, as (a, b): 1 up to
 * 3/4 R r, 0 from R r on (schema.range); R = 0 gives (1, 0), no limit. Written into `out`.
 */
export function rangeFade(params: Params, out: [number, number] = [0, 0]): [number, number] {
  if (params.range === 0) {
    out[0] = 1;
    out[1] = 0;
  } else {
    out[0] = 4;
    out[1] = 4 / (params.range * params.radius);
  }
  return out;
}

/**
 * The sampling pattern's offset for frame `frameIndex` of a temporal sequence, in [0, 1)^2: the
 * R2 sequence (Roberts, "The Unreasonable Effectiveness of Quasirandom Sequences", 2018), the
 * additive recurrence on the plastic number, whose first n points spread evenly over the square
 * for every n, so the frames a history holds see evenly spread patterns however long it is.
 * Frame 0 is (0, 0): without temporal accumulation the pattern is the one a still image has.
 */
export function temporalJitter(frameIndex: number, out: [number, number] = [0, 0]): [number, number] {
  out[0] = (frameIndex * 0.7548776662466927) % 1;
  out[1] = (frameIndex * 0.5698402909980532) % 1;
  return out;
}

/**
 * The kernel estimators' use of the same offset: the noise tile turned by 2 pi times its first
 * coordinate, as (cos, sin). (GTAO shifts its slice and step strata by both coordinates.)
 */
export function noiseTurn(frameIndex: number, out: [number, number] = [1, 0]): [number, number] {
  const angle = 2 * Math.PI * temporalJitter(frameIndex, out)[0];
  out[0] = Math.cos(angle);
  out[1] = Math.sin(angle);
  return out;
}

/**
 * The Gaussian table for (radius, sigma), computed once per change rather than once per frame:
 * the filter passes ask for it every frame with the same settings.
 */
let cachedTable: { radius: number; sigma: number; weights: Float32Array; taps: Float32Array } | undefined;
function gaussianTable(radius: number, sigma: number): { weights: Float32Array; taps: Float32Array } {
  if (!cachedTable || cachedTable.radius !== radius || cachedTable.sigma !== sigma) {
    const weights = gaussianWeights(radius, sigma);
    cachedTable = { radius, sigma, weights, taps: pairedTaps(weights) };
  }
  return cachedTable;
}

/** Whether the separable bilateral weighs neighbours by their normals (a #define: m = 0 reads no normals). */
export function blurReadsNormals(params: Params, edgeAware: boolean): boolean {
  return edgeAware && params.blurNormalPower > 0;
}

/**
 * The separable filter's uniforms: the Gaussian table as paired bilinear taps, plus the edge
 * weights when it runs as the bilateral (the Gaussian form's shader has no such uniforms, and a
 * record must match its GLSL). uStep (the direction) is the pass's to add.
 */
export function separableBlurUniforms(params: Params, edgeAware: boolean): Record<string, unknown> {
  const { weights, taps } = gaussianTable(params.blurRadius, params.blurSigma);
  const common = { uCentreWeight: weights[0], uTaps: taps };
  if (!edgeAware) return common;
  return blurReadsNormals(params, edgeAware)
    ? { ...common, uDepthTolerance: params.blurDepthTolerance, uNormalPower: params.blurNormalPower }
    : { ...common, uDepthTolerance: params.blurDepthTolerance };
}

/** The thesis' 2D bilateral: the same Gaussian table (used as w[|dx|] w[|dy|]) and 1 / (2 sigma_r^2). */
export function bilateral2dUniforms(params: Params): { uWeights: Float32Array; uRangeFactor: number } {
  return { uWeights: gaussianTable(params.blurRadius, params.blurSigma).weights, uRangeFactor: 1 / (2 * params.blurRangeSigma * params.blurRangeSigma) };
}

/** The world-space unit vector towards a light at (azimuth, elevation) degrees, y up. */
export function lightDirectionWorld(azimuthDeg: number, elevationDeg: number): vec3 {
  const az = (azimuthDeg * Math.PI) / 180;
  const el = (elevationDeg * Math.PI) / 180;
  return new Float32Array([Math.cos(el) * Math.sin(az), Math.sin(el), Math.cos(el) * Math.cos(az)]) as vec3;
}

export interface ShadingUniforms {
  uToTexture: Float32Array;
  uToView: Float32Array;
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

/**
 * What a pass that draws every frame keeps for shadingUniforms: the light's world direction
 * (lightDirectionWorld of the settings, made when they change) and the vectors written in place.
 */
export interface ShadingScratch {
  world: vec3;
  toView: mat3;
  direction: vec3;
}

/**
 * The shading pass's uniforms: the light moved into view space (the debug view is a #define,
 * debugViewIndex). `projection` receives the projection constants and `scratch` the light's
 * vectors, so a pass that keeps both allocates none of them per frame.
 */
export function shadingUniforms(
  params: Params,
  camera: Camera,
  projection?: { uToTexture: Float32Array; uToView: Float32Array },
  scratch?: ShadingScratch,
): ShadingUniforms {
  const toView = mat3FromMat4(scratch?.toView ?? mat3Create(), camera.view);
  const world = scratch?.world ?? lightDirectionWorld(params.lightAzimuth, params.lightElevation);
  const direction = vec3TransformMat3(scratch?.direction ?? (new Float32Array(3) as vec3), world, toView);
  return {
    ...projectionConstants(camera.projection, projection),
    uAOEnabled: params.aoEnabled ? 1 : 0,
    uAmbient: params.ambient,
    uLightColor: params.lightColor,
    uLightDirection: vec3Normalize(direction, direction),
    uBackground: BACKGROUND,
    uFar: camera.far,
  };
}

/**
 * An enum setting as #defines, so GLSL and the schema share one list: `PREFIX_OPTION i` for
 * each option (camelCase to SNAKE_CASE) and, given the current value, `PREFIX` = its index.
 */
export function enumDefines(prefix: string, options: readonly string[], value?: string): Record<string, number> {
  const defines: Record<string, number> = Object.fromEntries(
    options.map((option, i) => [`${prefix}_${option.replace(/[A-Z]/g, (c) => `_${c}`).toUpperCase()}`, i]),
  );
  if (value !== undefined) defines[prefix] = options.indexOf(value);
  return defines;
}

/** `#define VIEW_FINAL 0` ... for the shading shader. */
export function debugViewDefines(): Record<string, number> {
  return enumDefines('VIEW', DEBUG_VIEWS);
}
