/**
 * Shading pass (Rouabeh 2018, §4.3-4.4, pass 4): Blinn-Phong with the AO on the ambient term, or one of
 * the debug views (shaders/shading.frag.glsl).
 */
import type { FullscreenTriangle } from '../gl/fullscreen.js';
import type { Defines } from '../gl/include.js';
import type { DebugView, Params } from '../params.js';
import type { vec3 } from 'gl-matrix';
import { mat3Create } from '../math.js';
import { debugViewDefines, debugViewIndex, lightDirectionWorld, shadingUniforms, createProjectionConstants, type ShadingScratch } from '../uniforms.js';
import { createFullscreenPass } from './fullscreen-pass.js';
import type { Output, Pass } from './types.js';
import fragment from '../../shaders/shading.frag.glsl?raw';

export interface ShadingInputs {
  depth: WebGLTexture;
  normal: WebGLTexture;
  albedo: WebGLTexture;
  /** The obscurance the frame uses (filtered, or raw when the filter is off). */
  ao: WebGLTexture;
  /** The obscurance before the filter, for the aoRaw view. */
  aoRaw: WebGLTexture;
  /** Pixels the G-buffer reaches past the output on every side (the guard band); 0 = the same size. */
  guard?: number;
  output: Output;
}

const VIEW_DEFINES = debugViewDefines();

/** What each view's program reads, beyond the depth every view reads; the rest are compiled out. */
const VIEW_READS: Record<DebugView, readonly string[]> = {
  final: ['uNormal', 'uAlbedo', 'uAO', 'uAOEnabled', 'uAmbient', 'uLightColor', 'uLightDirection', 'uBackground'],
  split: ['uNormal', 'uAlbedo', 'uAO', 'uAOEnabled', 'uAmbient', 'uLightColor', 'uLightDirection', 'uBackground'],
  aoBlurred: ['uAO'],
  aoRaw: ['uAORaw'],
  clay: ['uNormal', 'uAO', 'uAOEnabled', 'uAmbient', 'uLightColor', 'uLightDirection'],
  positions: ['uFar'],
  normals: ['uNormal'],
  albedo: ['uAlbedo', 'uBackground'],
  depth: ['uFar'],
};

/** The record the view's program declares: the uniform check in src/gl/program.ts holds it to exactly that. */
function shadingRecord(view: DebugView, all: Record<string, unknown>): Record<string, unknown> {
  const record: Record<string, unknown> = { uToTexture: all.uToTexture, uToView: all.uToView, uDepth: all.uDepth, uGuard: all.uGuard };
  for (const name of VIEW_READS[view]) record[name] = all[name];
  return record;
}

/** Creates the Blinn-Phong shading pass, which also draws the debug views. */
export function createShadingPass(gl: WebGL2RenderingContext, triangle: FullscreenTriangle): Pass<ShadingInputs> {
  const projection = createProjectionConstants();
  let settings: Readonly<Params> | undefined;
  let defines: Defines = {};
  const scratch: ShadingScratch = { world: lightDirectionWorld(0, 0), toView: mat3Create(), direction: new Float32Array(3) as vec3 };
  return createFullscreenPass<ShadingInputs>(gl, triangle, {
    name: 'shading',
    fragment,
    configure(next) {
      settings = next;
      // One program per debug view (VIEW): the final image's holds only what it reads.
      defines = { ...VIEW_DEFINES, VIEW: debugViewIndex(next.debugView) };
      scratch.world = lightDirectionWorld(next.lightAzimuth, next.lightElevation);
    },
    defines: () => defines,
    // The light's direction is turned into the view each frame: it needs the settings and the camera.
    uniforms: ({ depth, normal, albedo, ao, aoRaw, guard }, { camera }) =>
      shadingRecord(settings!.debugView, {
        ...shadingUniforms(settings!, camera, projection, scratch),
        uDepth: depth,
        uNormal: normal,
        uAlbedo: albedo,
        uAO: ao,
        uAORaw: aoRaw,
        uGuard: guard ?? 0,
      }),
  });
}
