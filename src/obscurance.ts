/**
 * The obscurance stage, shared by the full pipeline and the AO-only mode: from a view-space
 * depth and normal, the chosen AO estimator writes raw obscurance, and the chosen filter turns
 * it into the obscurance the frame uses.
 *
 *   full: depth + normal -> AO (Alchemy, Crytek, GTAO, bitmask or the ray tracer) -> aoRaw -> filter (H then V when separable) -> ao
 *   half: depth + normal -> downsample -> AO -> filter, all at half size -> depth-aware upsample -> ao
 */
import type { FullscreenTriangle } from './gl/fullscreen.js';
import type { Rect, Targets, TargetSpec } from './gl/targets.js';
import type { GpuTimer } from './gl/timer.js';
import { techniqueReads, type Filter, type Params } from './params.js';
import { createBilateral2dPass, createBoxBlurPass, createSeparableBlurPass } from './passes/blur.js';
import { createDownsamplePass, createUpsamplePass } from './passes/resample.js';
import { unconfigured, type AOPassInputs, type Frame, type Output, type Pass } from './passes/types.js';
import type { Estimator, RayTracedScene } from './techniques/passes.js';
import type { Technique } from './techniques/names.js';
import { createDepthMipChain } from './techniques/slice/depth-mips.js';

/** The targets the stage writes; their owner (pipeline or AO-only) allocates and sizes them. */
export const OBSCURANCE_TARGETS = {
  aoRaw: { format: 'rg32f', linear: true, doc: 'r: obscurance straight from the AO pass, 1 = unoccluded; g: view z (0 = background), for the filter' },
  aoBlurH: { format: 'rg32f', linear: true, doc: 'r: obscurance after the horizontal pass of a separable filter; g: view z' },
  ao: { format: 'r8', doc: 'obscurance after the filter (and the upsample, at half resolution)' },
  depthHalf: { format: 'r32f', scale: 'half', doc: 'half resolution: view z of one texel of each 2x2 block' },
  normalHalf: { format: 'normal8', scale: 'half', doc: 'half resolution: the normal of that texel, as stored' },
  aoRawHalf: { format: 'rg32f', scale: 'half', linear: true, doc: 'half resolution: r raw obscurance, g view z' },
  aoBlurHHalf: { format: 'rg32f', scale: 'half', linear: true, doc: 'half resolution: after the horizontal filter pass' },
  aoHalf: { format: 'rg32f', scale: 'half', linear: true, doc: 'half resolution: r filtered obscurance, g view z, for the upsample' },
} as const satisfies Record<string, TargetSpec>;

type ObscuranceTarget = keyof typeof OBSCURANCE_TARGETS;

export interface ObscuranceInputs {
  /** View-space z (R32F), 0 = background. */
  depth: WebGLTexture;
  /** Unit view-space normal, packed (RGBA8: shaders/chunks/normal.glsl). */
  normal: WebGLTexture;
  /**
   * Where in the full-size targets the obscurance is needed (default: everywhere): with a guard
   * band, the viewport. The AO and the filter run over it and the few pixels around it the filter
   * reads; the depth and normals are read everywhere.
   */
  region?: Rect;
  /**
   * The ray tracer only: the G-buffer's motion target, whose alpha marks the objects its BVH does
   * not hold. They occlude through the ray scene's occluder pass (GTAO with them as its only
   * occluders: AOPassInputs.occluders), its visibility multiplied into the traced one.
   */
  occluders?: WebGLTexture;
}

export interface ObscuranceResult {
  /** The obscurance the frame uses, full size, in r (aoRaw when unfiltered at full resolution). */
  ao: WebGLTexture;
  /** The obscurance before the filter, in r (half size at half resolution), for the aoRaw view. */
  raw: WebGLTexture;
  /** Which full-size target `ao` is. */
  target: 'ao' | 'aoRaw';
}

export interface ObscuranceStage {
  /** The techniques it was given estimators for: render refuses any other. */
  readonly techniques: ReadonlySet<Technique>;
  /**
   * Takes the settings (validated: validateParams), before the first render and after each change:
   * which technique, filter and resolution run, and what each pass reads, pushed to them.
   */
  configure(settings: Readonly<Params>): void;
  /** Renders AO, its filter and (at half resolution) the resampling with the settings last configured; returns the textures that hold the result. */
  render(inputs: ObscuranceInputs, frame: Frame, timer?: GpuTimer): ObscuranceResult;
  /**
   * The scene the ray tracer traces ('raytraced'), or undefined to drop it: its estimator's pass is
   * made now (and the previous one's deleted). The scene itself stays the caller's.
   */
  setRayScene(scene: RayTracedScene | undefined): void;
  /** Why 'raytraced' cannot run now (no ray scene, or a disposed one), or undefined. */
  rayProblem(): string | undefined;
  /** Whether `technique`'s frames are unbiased estimates of the truth (Estimator.unbiased). */
  unbiased(technique: Technique): boolean;
  /** Deletes the passes' programs and textures (the targets are the owner's). */
  dispose(): void;
}

/**
 * Creates the obscurance stage over targets its caller owns (they must include OBSCURANCE_TARGETS),
 * with the passes of `estimatorList` (one per technique; src/techniques/passes.ts).
 */
export function createObscuranceStage(
  gl: WebGL2RenderingContext,
  triangle: FullscreenTriangle,
  targets: Targets<ObscuranceTarget | (string & {})>,
  estimatorList: readonly Estimator[],
): ObscuranceStage {
  const t = targets.textures as Record<ObscuranceTarget, WebGLTexture>;
  const linear = targets.linear as Record<ObscuranceTarget, boolean>;
  // Every framebuffer up front: a frame creates no GL object, whichever settings it switches to.
  const names = Object.keys(OBSCURANCE_TARGETS).filter((name) => name !== 'depthHalf' && name !== 'normalHalf') as ObscuranceTarget[];
  const framebuffer = Object.fromEntries(names.map((name) => [name, targets.framebuffer([name])])) as Record<ObscuranceTarget, WebGLFramebuffer>;
  const halfGBuffer = targets.framebuffer(['depthHalf', 'normalHalf']);
  const output = (name: ObscuranceTarget, region?: Rect): Output => ({ framebuffer: framebuffer[name], texture: t[name], ...targets.sizeOf(name), region });
  /** The widened regions, kept between frames and written in place. */
  const around: Rect = { x: 0, y: 0, width: 0, height: 0 };
  const halfAround: Rect = { x: 0, y: 0, width: 0, height: 0 };
  /**
   * `region` (in full-size pixels) scaled by 1 / `scale` and widened by `margin` pixels on every
   * side, within a target of `size`. The margin is what the filter reads beyond a pixel: the
   * separable filter's paired taps reach blurRadius + 1 texels, the 2D bilateral blurRadius, the
   * box 2, and at half resolution the upsample one more.
   */
  const widen = (out: Rect, region: Rect, scale: number, margin: number, size: { width: number; height: number }): Rect => {
    const x0 = Math.max(0, Math.floor(region.x / scale) - margin);
    const y0 = Math.max(0, Math.floor(region.y / scale) - margin);
    out.x = x0;
    out.y = y0;
    out.width = Math.min(size.width, Math.ceil((region.x + region.width) / scale) + margin) - x0;
    out.height = Math.min(size.height, Math.ceil((region.y + region.height) / scale) + margin) - y0;
    return out;
  };
  const estimators: Partial<Record<Technique, Pass<AOPassInputs>>> = {};
  const made = (technique: Technique, pass: unknown): Pass<AOPassInputs> => {
    const p = pass as Partial<Pass<AOPassInputs>> | null;
    if (typeof p !== 'object' || p === null || typeof p.render !== 'function' || typeof p.dispose !== 'function')
      throw new TypeError(`alchemy-ao: the '${technique}' estimator's create() returned ${String(pass)}, not a pass { render, dispose }`);
    return p as Pass<AOPassInputs>;
  };
  try {
    for (const { technique, create } of estimatorList) estimators[technique] ??= made(technique, create(gl, triangle));
  } catch (error) {
    // What was made before the bad one goes with it: nothing leaks from a refused create.
    for (const pass of Object.values(estimators)) pass.dispose();
    throw error;
  }
  // The ray tracer joins while a ray scene is set.
  const techniques = new Set(Object.keys(estimators) as Technique[]);
  let rayScene: RayTracedScene | undefined;
  /** The estimator's pass; the AO frame's owners refuse a missing technique before a frame starts (AOFrame.problem), so reaching here without one is a bug. */
  const estimator = (technique: Technique): Pass<AOPassInputs> => {
    const pass = estimators[technique];
    if (!pass) throw new Error(`alchemy-ao: the obscurance stage has no '${technique}' estimator (it was given ${[...techniques].join(', ')})`);
    return pass;
  };
  const depthMips = createDepthMipChain(gl, triangle);
  /** The estimator's inputs: with `depthMips`, a slice estimator's far steps read the chain built from `depth` (of `size`) first. */
  const estimatorInputs = (
    depth: WebGLTexture,
    normal: WebGLTexture,
    size: { width: number; height: number },
    params: Readonly<Params>,
    timer: GpuTimer | undefined,
  ) => {
    if (!params.depthMips || !techniqueReads('depthMips', params.technique)) return { depth, normal };
    timer?.begin('depthMips');
    const chain = depthMips.render(depth, size.width, size.height);
    timer?.end();
    return { depth, normal, depthMips: chain };
  };
  const passes = {
    separable: createSeparableBlurPass(gl, triangle),
    bilateral2d: createBilateral2dPass(gl, triangle),
    box: createBoxBlurPass(gl, triangle),
    downsample: createDownsamplePass(gl, triangle),
    upsample: createUpsamplePass(gl, triangle),
  };

  /** Runs the chosen filter on `raw` (the AO pass's output) and returns the texture that holds the result. */
  const filter = (
    name: Filter,
    raw: ObscuranceTarget,
    blurH: ObscuranceTarget,
    out: ObscuranceTarget,
    { depth, normal }: ObscuranceInputs,
    frame: Frame,
    region: Rect | undefined,
  ): ObscuranceTarget => {
    switch (name) {
      case 'none':
        return raw;
      case 'bilateral':
      case 'gaussian': {
        const edgeAware = name === 'bilateral';
        passes.separable.render({ ao: t[raw], aoLinear: linear[raw], normal, direction: 'horizontal', edgeAware, output: output(blurH, region) }, frame);
        passes.separable.render({ ao: t[blurH], aoLinear: linear[blurH], normal, direction: 'vertical', edgeAware, output: output(out, region) }, frame);
        return out;
      }
      case 'bilateral2d':
      case 'box':
        passes[name].render({ ao: t[raw], depth, output: output(out, region) }, frame);
        return out;
    }
  };

  /** The settings last configured. */
  let settings: Readonly<Params> | undefined;
  const configurable = [passes.separable, passes.bilateral2d, passes.upsample] as const;

  return {
    techniques,
    configure(next) {
      settings = next;
      for (const pass of Object.values(estimators)) pass.configure?.(next);
      for (const pass of configurable) pass.configure!(next);
    },
    setRayScene(scene) {
      if (scene === rayScene) return;
      if (scene !== undefined && typeof scene?.estimator?.create !== 'function')
        throw new TypeError("alchemy-ao: setRayScene needs createRayScene's ray scene, or undefined");
      // Its estimator refuses a scene of another context, or a disposed one, by name.
      const pass = scene?.estimator.create(gl, triangle);
      estimators.raytraced?.dispose();
      delete estimators.raytraced;
      techniques.delete('raytraced');
      rayScene = scene;
      if (pass) {
        if (settings) pass.configure?.(settings);
        estimators.raytraced = pass;
        techniques.add('raytraced');
      }
    },
    unbiased: (technique) =>
      technique === 'raytraced' ? rayScene?.estimator.unbiased === true : estimatorList.some((e) => e.technique === technique && e.unbiased === true),
    rayProblem() {
      if (!rayScene) return "technique 'raytraced' needs a ray scene (setRayScene, alchemy-ao/raytraced)";
      if (rayScene.disposed) return "technique 'raytraced': its ray scene was disposed";
      return undefined;
    },
    render(inputs, frame, timer) {
      const params = settings;
      if (!params) throw unconfigured('obscurance');
      const margin = params.blurRadius + 2;
      if (params.resolution === 'full') {
        const region = inputs.region && widen(around, inputs.region, 1, margin, targets.sizeOf('aoRaw'));
        const aoInputs = estimatorInputs(inputs.depth, inputs.normal, targets.sizeOf('aoRaw'), params, timer);
        timer?.begin(params.technique);
        estimator(params.technique).render(
          { ...aoInputs, occluders: inputs.occluders, scratch: inputs.occluders && output('aoBlurH', region), output: output('aoRaw', region) },
          frame,
        );
        timer?.end();
        timer?.begin(params.filter);
        const ao = filter(params.filter, 'aoRaw', 'aoBlurH', 'ao', inputs, frame, region);
        timer?.end();
        return { ao: t[ao], raw: t.aoRaw, target: ao === 'aoRaw' ? 'aoRaw' : 'ao' };
      }
      timer?.begin('downsample');
      // All of it: the AO reads the half-size depth wherever its samples fall, guard band included.
      passes.downsample.render({ ...inputs, output: { framebuffer: halfGBuffer, ...targets.sizeOf('depthHalf') } }, frame);
      timer?.end();
      const halfInputs = { depth: t.depthHalf, normal: t.normalHalf };
      const halfRegion = inputs.region && widen(halfAround, inputs.region, 2, margin + 1, targets.sizeOf('aoRawHalf'));
      const aoInputs = estimatorInputs(t.depthHalf, t.normalHalf, targets.sizeOf('depthHalf'), params, timer);
      timer?.begin(params.technique);
      estimator(params.technique).render(
        { ...aoInputs, occluders: inputs.occluders, scratch: inputs.occluders && output('aoBlurHHalf', halfRegion), output: output('aoRawHalf', halfRegion) },
        frame,
      );
      timer?.end();
      timer?.begin(params.filter);
      const filtered = filter(params.filter, 'aoRawHalf', 'aoBlurHHalf', 'aoHalf', halfInputs, frame, halfRegion);
      timer?.end();
      timer?.begin('upsample');
      passes.upsample.render({ depth: inputs.depth, aoHalf: t[filtered], output: output('ao', inputs.region) }, frame);
      timer?.end();
      return { ao: t.ao, raw: t.aoRawHalf, target: 'ao' };
    },
    dispose() {
      for (const pass of [...Object.values(estimators), ...Object.values(passes), depthMips]) pass.dispose();
    },
  };
}
