/**
 * window.alchemyTest: what the headless tests, the study and the figure scripts call through
 * page.evaluate, in the demo's test mode only (?test: demo/main.ts imports this module then and
 * only then). Buffers come back base64-encoded. It drives the demo app and the public API; it
 * reaches into nothing else.
 */
import { assertNoGlError, describeContext, createAOOnly, createAOOnlyWith, createFullscreenTriangle, createGtaoPass, gtaoEstimator, type Estimator, createGBufferPass, createGpuScene, createPipeline, FILTERS, schema, TECHNIQUES, withParams, type ParamSpec, type Params, type ColourTargetName } from 'alchemy-ao';
import { buildAnalytic, ANALYTIC, buildCrease, CREASE, buildPole, POLE, type AnalyticScene, buildRoom, cameraPath, settingsJson, settingsSnippet, type CameraPath, type OrbitState, type SnippetTarget, stateToQuery } from 'alchemy-ao/scene';
import { createRandom, createResources, createTargets, paramNames, TARGETS } from 'alchemy-ao/internals';
import { createRayScene, meshGeometry, packBvh } from 'alchemy-ao/raytraced';
import { packBvhInWorker } from 'alchemy-ao/raytraced/worker';
import type { App } from './demo-app.js';
import { base64ToBytes, bytesToBase64 } from './encode.js';
import { reprojectedChanges, type FlickerFrame } from '../flicker.js';
import { rmse } from '../metrics.js';
import { createObscuranceProbe, type ObscuranceProbe } from './obscurance-probe.js';
import { byLabel, settleTimer, spread } from './timing.js';

type Capture = (app: App) => Promise<{ png: Blob; json: string }>;
/** A traced truth, as demo/truth.ts makes one. */
interface TracedImage {
  width: number;
  height: number;
  stride: number;
  rays: number;
  rmse: number;
  truth: Float32Array;
  ours: Float32Array;
  final: boolean;
}
/** The demo's truth tracer and tuning over an app (demo/truth.ts, demo/tune.ts), handed in by the demo so this module imports nothing of it. */
export interface TruthTools {
  tracer(app: App): { trace(onPass: (pass: TracedImage) => void, onProgress: (done: number, total: number) => void): Promise<TracedImage | undefined> };
  tune(app: App, image: TracedImage): Promise<{ rmse: number; before: number; scored: number } | undefined>;
}
type GlLive = () => Record<string, number>;
const glLive: GlLive = () => (window as unknown as { __glLive: GlLive }).__glLive();
const contextListeners = () => (window as unknown as { __contextListeners: number }).__contextListeners;

/** Settings, camera and scene: what a test sets before it renders. */
function stateApi(app: App) {
  return {
    params: () => structuredClone(app.params),
    setParams: (next: Partial<Params>) => app.setParams(next),
    orbit: () => structuredClone(app.orbit),
    setOrbit: (next: Partial<App['orbit']>) => {
      app.orbit = { ...app.orbit, ...next };
    },
    query: () => stateToQuery(app.params, app.orbit),
    /** The take-home forms of the current settings, as the panel's copy buttons make them. */
    snippet: (target: SnippetTarget) => settingsSnippet(app.params, target),
    settingsJson: () => settingsJson(app.params, app.orbit),
    sceneLabel: () => app.sceneLabel,
    renderer: () => describeContext(app.gl).renderer,
    camera: () => {
      const camera = app.camera();
      return { view: [...camera.view], projection: [...camera.projection], near: camera.near, far: camera.far };
    },
    project: (point: [number, number, number]) => app.project(point),
    probes: () => app.probes(),
    /** The 90-degree crease (buildCrease), framed by its orbit; returns its probes. */
    loadCrease: () => {
      app.loadMesh(buildCrease(), 'crease', CREASE.orbit);
      return CREASE.probes;
    },
    /** A thin pole `gap` in front of a wall (buildPole), framed head-on. */
    loadPole: (gap: number, width: number) => {
      app.loadMesh(buildPole(gap, width), 'pole', POLE.orbit);
    },
    /** One of the analytic scenes of the horizon tests (buildAnalytic), framed by its orbit; returns its probes. */
    loadAnalytic: (name: AnalyticScene) => {
      app.loadMesh(buildAnalytic(name), name, ANALYTIC[name].orbit);
      return ANALYTIC[name].probes;
    },
    /** The built-in room with every length multiplied by `scale`, framed by the room's own orbit scaled alike. */
    loadScaledRoom: (scale: number, orbit: App['orbit']) => {
      const room = buildRoom();
      const positions = room.positions.map((v) => v * scale);
      const bounds = { min: room.bounds.min.map((v) => v * scale) as [number, number, number], max: room.bounds.max.map((v) => v * scale) as [number, number, number] };
      app.loadMesh({ ...room, positions, bounds }, `room x ${scale}`, { ...orbit, target: orbit.target.map((v) => v * scale) as [number, number, number], distance: orbit.distance * scale });
    },
  };
}

/** Loading models by URL and by drop, as a user would. */
function loadingApi(app: App, canvas: HTMLCanvasElement) {
  return {
    loadUrl: (url: string) => app.loadUrl(url),
    loadBuiltin: (name: string) => app.loadBuiltin(name),
    /** Loads `url` and counts the replies of the workers it started (the OBJ parser answers once). */
    loadUrlCountingWorkers: async (url: string) => {
      const NativeWorker = window.Worker;
      let workerReplies = 0;
      window.Worker = class extends NativeWorker {
        constructor(script: string | URL, options?: WorkerOptions) {
          super(script, options);
          this.addEventListener('message', () => workerReplies++);
        }
      };
      try {
        return { ok: await app.loadUrl(url), workerReplies };
      } finally {
        window.Worker = NativeWorker;
      }
    },
    /** Starts a load of every URL at once (as a user dropping file after file would); answers each result and the most parse workers alive at one time. */
    loadAtOnce: async (urls: string[]) => {
      const NativeWorker = window.Worker;
      let live = 0;
      let most = 0;
      window.Worker = class extends NativeWorker {
        constructor(script: string | URL, options?: WorkerOptions) {
          super(script, options);
          most = Math.max(most, ++live);
        }
        override terminate() {
          live--;
          super.terminate();
        }
      };
      try {
        const started = performance.now();
        const results = await Promise.all(urls.map((url) => app.loadUrl(url)));
        return { results, mostWorkers: most, liveWorkers: live, ms: performance.now() - started };
      } finally {
        window.Worker = NativeWorker;
      }
    },
    /** Fetches each URL into a File and drops them all on the canvas. */
    dropFiles: async (urls: string[]) => {
      const transfer = new DataTransfer();
      for (const url of urls) {
        const response = await fetch(url);
        transfer.items.add(new File([await response.blob()], decodeURIComponent(url.replace(/^.*\//, ''))));
      }
      const loaded = new Promise((resolve) => canvas.addEventListener('alchemy-files-loaded', resolve, { once: true }));
      canvas.dispatchEvent(new DragEvent('drop', { dataTransfer: transfer, bubbles: true, cancelable: true }));
      return loaded.then((event) => (event as CustomEvent<boolean>).detail);
    },
  };
}

/** The demo's ray-traced truth for the view on screen (demo/truth.ts), to its final pass, and the tuning against it (demo/tune.ts). */
function truthApi(app: App, truth: TruthTools) {
  let last: TracedImage | undefined;
  return {
    traceTruth: async () => {
      const passes: { rays: number; rmse: number; ms: number }[] = [];
      const started = performance.now();
      const final = await truth.tracer(app).trace((pass) => passes.push({ rays: pass.rays, rmse: pass.rmse, ms: performance.now() - started }), () => undefined);
      if (!final) throw new Error('the trace was abandoned');
      last = final;
      return { width: final.width, height: final.height, stride: final.stride, rays: final.rays, rmse: final.rmse, truth: bytesToBase64(new Uint8Array(final.truth.buffer)), ours: bytesToBase64(new Uint8Array(final.ours.buffer)), passes };
    },
    /** Tunes against the last traced truth; answers the RMSE before and after, and the settings it applied. */
    tuneForView: async () => {
      if (!last) throw new Error('traceTruth first');
      const result = await truth.tune(app, last);
      if (!result) throw new Error('the tuning was abandoned');
      return { before: result.before, rmse: result.rmse, scored: result.scored, params: structuredClone(app.params) };
    },
  };
}

/** Rendering and reading back: the canvas, a pipeline target, the obscurance the frame shades with. */
function readingApi(app: App, capture: Capture) {
  let probe: { gl: WebGL2RenderingContext; pipeline: App['pipeline']; probe: ObscuranceProbe } | undefined;
  /** The probe over the app's current pipeline (a new one after a context loss). */
  const probeFor = () => {
    if (probe?.pipeline !== app.pipeline) {
      if (probe && !app.gl.isContextLost()) probe.probe.dispose();
      probe = { gl: app.gl, pipeline: app.pipeline, probe: createObscuranceProbe(app.gl) };
    }
    return probe.probe;
  };
  const size = () => ({ width: app.pipeline.width, height: app.pipeline.height });
  return {
    render: (frames = 1) => {
      for (let i = 0; i < frames; i++) app.render();
    },
    /** Renders and reads the canvas: RGBA bytes, rows bottom-up. */
    renderAndReadCanvas: () => {
      app.render();
      const { gl } = app;
      const pixels = new Uint8Array(gl.drawingBufferWidth * gl.drawingBufferHeight * 4);
      gl.readPixels(0, 0, gl.drawingBufferWidth, gl.drawingBufferHeight, gl.RGBA, gl.UNSIGNED_BYTE, pixels);
      return { width: gl.drawingBufferWidth, height: gl.drawingBufferHeight, data: bytesToBase64(pixels) };
    },
    /** Reads a pipeline target as the last frame left it (no render): 4 floats per pixel, rows bottom-up. */
    readTarget: (name: ColourTargetName) => ({ ...size(), data: bytesToBase64(app.pipeline.readTarget(name)) }),
    /** Renders and reads a pipeline target: 4 floats per pixel, rows bottom-up. */
    renderAndReadTarget: (name: ColourTargetName) => {
      app.render();
      return { ...size(), data: bytesToBase64(app.pipeline.readTarget(name)) };
    },
    /** Renders and reads the obscurance the frame shades with (the AO stage's output for these settings). */
    renderAndReadObscurance: () => {
      app.render();
      return { ...size(), data: bytesToBase64(probeFor().read(app.pipeline, app.camera(), app.params, app.rayScene)) };
    },
    /**
     * The study's auto-tune, scored in the page: for each settings patch, the RMSE of the
     * obscurance against `reference` (Float32 per pixel, NaN = masked, base64). The G-buffer is
     * drawn once; only the obscurance stage runs per candidate. The page's settings stay as they are.
     */
    rmseBatch: (reference: string, patches: Partial<Params>[]) => {
      const bytes = base64ToBytes(reference);
      const truth = new Float32Array(bytes.buffer, bytes.byteOffset, bytes.byteLength / 4);
      app.render();
      const camera = app.camera();
      return patches.map((patch) => rmse(truth, probeFor().read(app.pipeline, camera, withParams(app.params, patch), app.rayScene), 4));
    },
    screenshot: async () => {
      const { png, json } = await capture(app);
      const head = new Uint8Array(await png.slice(0, 8).arrayBuffer());
      return { type: png.type, size: png.size, signature: Array.from(head), json };
    },
  };
}

/** Temporal accumulation: the pipeline's own obscurance over a sequence of frames, and its flicker along a camera path. */
function temporalApi(app: App) {
  const size = () => ({ width: app.pipeline.width, height: app.pipeline.height });
  /** The frame just rendered, as the flicker measure reads it. */
  const readFrame = (): FlickerFrame => {
    const camera = app.camera();
    return { ...size(), depth: app.pipeline.readTarget('depth'), normal: app.pipeline.readTarget('normal'), ao: app.pipeline.readObscurance(), view: [...camera.view], projection: [...camera.projection] };
  };
  return {
    resetHistory: () => app.pipeline.resetHistory(),
    /** Shows or hides the room's mover; `time` fixes its clock (seconds), undefined lets it follow the page's. */
    setMover: (on: boolean, time?: number) => {
      app.mover = on;
      app.moverTime = time;
    },
    /**
     * The asynchronous reads against the stalling ones: each target and the obscurance of one
     * frame, read both ways; the async reads are started before a second frame (another view,
     * another radius) is drawn and awaited after it, so they must hold the first frame's texels.
     */
    readAsyncAgainstSync: async () => {
      const { pipeline } = app;
      const names = ['depth', 'normal', 'albedo', 'aoRaw'] as const;
      app.render();
      const sync = [...names.map((name) => pipeline.readTarget(name)), pipeline.readObscurance()];
      const pending = Promise.all([...names.map((name) => pipeline.readTargetAsync(name)), pipeline.readObscuranceAsync()]);
      const [first, orbit] = [app.params, app.orbit];
      app.setParams(withParams(first, { radius: first.radius * 0.5 }));
      app.orbit = { ...orbit, azimuth: orbit.azimuth + 20 };
      app.render();
      const later = await pending;
      const secondDiffers = pipeline.readTarget('depth').some((v, i) => v !== sync[0]![i]);
      app.setParams(first);
      app.orbit = orbit;
      return { equal: later.map((data, i) => data.length === sync[i]!.length && data.every((v, j) => v === sync[i]![j])), secondDiffers, glError: app.gl.getError() };
    },
    /** Renders `frames` frames and reads the obscurance the last one shaded with (the pipeline's own, temporal history included). */
    renderAndReadPipelineObscurance: (frames = 1) => {
      for (let i = 0; i < frames; i++) app.render();
      return { ...size(), data: bytesToBase64(app.pipeline.readObscurance()) };
    },
    /** Resizes the canvas (the next frame resizes the pipeline). */
    setCanvasSize: (width: number, height: number) => {
      const canvas = app.gl.canvas as HTMLCanvasElement;
      [canvas.width, canvas.height] = [width, height];
    },
    /**
     * The flicker along a camera path from the current orbit, per settings patch: a fresh history,
     * `warmup` frames still at the path's start (so an accumulating configuration starts as it would
     * after the camera rested), then the path frame by frame; the RMS change of obscurance at the
     * points consecutive frames both see (harness/flicker.ts), with creases dropped (rms), kept
     * (rmsCreases: by depth alone) and kept but read per face (rmsFaces). The orbit is put back.
     */
    flicker: (path: CameraPath, frames: number, patches: Partial<Params>[], warmup = 16) => {
      const start: OrbitState = structuredClone(app.orbit);
      const params = app.params;
      try {
        return patches.map((patch) => {
          app.setParams(patch);
          app.pipeline.resetHistory();
          app.orbit = start;
          for (let i = 0; i < warmup; i++) app.render();
          let previous: FlickerFrame | undefined;
          let sum = 0;
          let count = 0;
          let pixels = 0;
          // The same frames with creases kept: the taps matched by depth alone, and read per face (harness/flicker.ts).
          let creaseSum = 0;
          let creaseCount = 0;
          let faceSum = 0;
          let faceCount = 0;
          for (let frame = 0; frame < frames; frame++) {
            app.orbit = cameraPath(path, start, frame);
            app.render();
            const current = readFrame();
            if (previous) {
              const { dropped, depth, faces } = reprojectedChanges(previous, current);
              sum += dropped.sum;
              count += dropped.count;
              creaseSum += depth.sum;
              creaseCount += depth.count;
              faceSum += faces.sum;
              faceCount += faces.count;
              pixels += current.width * current.height;
            }
            previous = current;
          }
          return { rms: count ? Math.sqrt(sum / count) : 0, points: count, coverage: pixels ? count / pixels : 0, rmsCreases: creaseCount ? Math.sqrt(creaseSum / creaseCount) : 0, rmsFaces: faceCount ? Math.sqrt(faceSum / faceCount) : 0 };
        });
      } finally {
        app.orbit = start;
        app.setParams(params);
      }
    },
  };
}

/** GPU timings of the app's frames. */
function timingApi(app: App) {
  return {
    /**
     * Renders frames until one is measured, however many that takes (the caller's timeout guards a
     * hang: a loaded machine answers the timer's queries later, and a cap on frames would fail
     * there); returns the GPU ms per pass of the latest. Without timer queries, at once.
     */
    gpuTimings: async () => {
      while (app.timer.available && app.timer.latest().size === 0) {
        app.render();
        app.gl.finish();
        await new Promise((resolve) => setTimeout(resolve, 20));
      }
      return { available: app.timer.available, passes: Object.fromEntries(app.timer.latest()) };
    },
    /** Renders `warmup` frames, then `frames` timed ones; each pass's median GPU ms (with `stats`, { median, min, max }). */
    timePasses: async (warmup = 2, frames = 5, stats = false) => {
      for (let i = 0; i < warmup; i++) app.render();
      await settleTimer(app.timer);
      for (let i = 0; i < frames; i++) app.render();
      const passes = byLabel(await settleTimer(app.timer));
      return Object.fromEntries(Object.entries(passes).map(([pass, list]) => [pass, stats ? spread(list) : spread(list).median]));
    },
  };
}

/** A value for `name` drawn from its range (an unbounded one from its slider's), for the soak. */
function randomValue(name: (typeof paramNames)[number], random: () => number): unknown {
  const spec: ParamSpec = schema[name];
  switch (spec.kind) {
    case 'number': {
      // Keep N modest: the soak is about state changes, not shader size.
      const max = name === 'samples' ? 32 : Number.isFinite(spec.max) ? spec.max : spec.sliderMax!;
      const value = spec.min + random() * (max - spec.min);
      return spec.integer ? Math.round(value) : Math.max(value, spec.minExclusive ? spec.min + spec.step : spec.min);
    }
    case 'enum':
      return spec.options[Math.floor(random() * spec.options.length)];
    case 'boolean':
      return random() < 0.5;
    case 'color':
      return [random(), random(), random()];
  }
}

/** What `run` threw, as its name and message, or 'no error'. */
function outcome(run: () => unknown): string {
  try {
    run();
    return 'no error';
  } catch (error) {
    return `${(error as Error).name}: ${(error as Error).message}`;
  }
}

/** Lifetimes and long runs: GL object counts around create / render / dispose, a soak, a context loss. Needs harness/in-page/gl-counter.ts installed. */
/** The room's hardware depth at `size` from the app's camera, drawn by the G-buffer pass into targets of the caller's own, which `dispose` deletes. */
function roomDepth(app: App, size: { width: number; height: number }): { depth: WebGLTexture; dispose(): void } {
  const { gl } = app;
  const resources = createResources(gl);
  const targets = createTargets(gl, resources, { depth: TARGETS.depth, normal: TARGETS.normal, albedo: TARGETS.albedo, zbuffer: TARGETS.zbuffer });
  targets.resize(size.width, size.height);
  const scene = createGpuScene(gl, buildRoom());
  const gbuffer = createGBufferPass(gl);
  gbuffer.render({ scene, output: { framebuffer: targets.framebuffer(['depth', 'normal', 'albedo'], 'zbuffer'), ...size } }, { camera: app.camera() });
  return {
    depth: targets.textures.zbuffer,
    dispose() {
      for (const d of [gbuffer, scene, resources]) d.dispose();
    },
  };
}

function lifetimeApi(app: App, canvas: HTMLCanvasElement) {
  return {
    /**
     * Creates a pipeline, a scene and an AO-only instance, renders every technique and filter and
     * a resize through them, disposes all three, and returns the live GL object counts before,
     * while alive and after, and the context listeners added meanwhile.
     */
    lifecycle: () => {
      const { gl } = app;
      const before = glLive();
      const listenersBefore = contextListeners();
      const pipeline = createPipeline(gl, 64, 64);
      const scene = createGpuScene(gl, buildRoom());
      const aoOnly = createAOOnly(gl, { width: 64, height: 64 });
      // The ray tracer's scene, replaced once (a rebuild) before the frames, and both disposed.
      const bvh = packBvh(meshGeometry(buildRoom()));
      const firstRays = createRayScene(gl, bvh);
      pipeline.setRayScene(firstRays);
      aoOnly.setRayScene(firstRays);
      const rays = createRayScene(gl, bvh);
      pipeline.setRayScene(rays);
      aoOnly.setRayScene(rays);
      firstRays.dispose();
      const depth = gl.createTexture()!;
      gl.bindTexture(gl.TEXTURE_2D, depth);
      gl.texStorage2D(gl.TEXTURE_2D, 1, gl.DEPTH_COMPONENT24, 64, 64);
      gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
      gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
      for (const technique of TECHNIQUES) {
        for (const filter of FILTERS) {
          pipeline.render(scene, app.camera(), { ...app.params, technique, filter });
          aoOnly.render({ depth, projection: app.camera().projection, view: app.camera().view }, { technique, filter });
        }
      }
      pipeline.resize(80, 48);
      pipeline.render(scene, app.camera(), app.params);
      aoOnly.resize(80, 48);
      assertNoGlError(gl, 'the lifecycle renders');
      const alive = glLive();
      pipeline.dispose();
      scene.dispose();
      aoOnly.dispose();
      rays.dispose();
      gl.deleteTexture(depth);
      return { before, alive, after: glLive(), contextListeners: contextListeners() - listenersBefore };
    },
    /**
     * Renders `frames` frames at small sizes, changing every parameter (a seeded random value from
     * its range each frame; compile-time ones every 100 frames) and the canvas size every 50;
     * asserts no GL error after each frame and returns the live GL object counts over time.
     */
    soak: (frames: number, seed = 1) => {
      const random = createRandom(seed);
      const sizes = [[64, 64], [48, 80], [96, 32], [1, 1], [64, 64]] as const;
      const counts: { frame: number; live: Record<string, number> }[] = [];
      // Warm-up: one frame per option of every enum, so each pass has built a program once;
      // from then on, a growing count is a leak, not a first use.
      for (const name of paramNames) {
        const spec: ParamSpec = schema[name];
        if (spec.kind !== 'enum') continue;
        for (const option of spec.options) {
          app.setParams({ [name]: option } as Partial<Params>);
          app.render();
        }
        app.setParams({ [name]: spec.value } as Partial<Params>);
      }
      for (let frame = 0; frame < frames; frame++) {
        const patch: Record<string, unknown> = {};
        for (const name of paramNames) if (!(schema[name] as ParamSpec).compileTime || frame % 100 === 0) patch[name] = randomValue(name, random);
        app.setParams(patch as Partial<Params>);
        if (frame % 50 === 0) [canvas.width, canvas.height] = sizes[(frame / 50) % sizes.length]!;
        app.render();
        assertNoGlError(app.gl, `soak frame ${frame}`);
        if (frame % 100 === 0 || frame === frames - 1) counts.push({ frame, live: glLive() });
      }
      // Wait for the frames to be drawn: the renderer queues them, and a page opened after this one
      // would otherwise wait behind them (a later test paying for this one's frames).
      app.gl.readPixels(0, 0, 1, 1, app.gl.RGBA, app.gl.UNSIGNED_BYTE, new Uint8Array(4));
      return counts;
    },
    /**
     * The AO-only mode over the app's own depth: renders with a patch object, changes a setting
     * of that same object in place, renders again, and returns the mean obscurance of each render
     * and of a fresh instance given the changed settings.
     */
    /** The pipeline's history, in frames counted (the g channel), before and after a setting of the app's own object changes in place, and after a reset. */
    historyInPlace: () => {
      const pipeline = createPipeline(app.gl, 32, 32);
      const scene = createGpuScene(app.gl, buildRoom());
      const params = withParams(app.params, { guardBand: 0, temporal: true });
      const counted = () => {
        const data = pipeline.readObscurance();
        let most = 0;
        for (let i = 1; i < data.length; i += 4) most = Math.max(most, data[i]!);
        return most;
      };
      for (let i = 0; i < 6; i++) pipeline.render(scene, app.camera(), params);
      const before = counted();
      params.radius *= 0.5;
      pipeline.render(scene, app.camera(), params);
      const afterInPlace = counted();
      pipeline.render(scene, app.camera(), params);
      pipeline.resetHistory();
      pipeline.render(scene, app.camera(), params);
      const afterReset = counted();
      pipeline.dispose();
      scene.dispose();
      return { before, afterInPlace, afterReset };
    },
    /** The live textures of a pipeline without accumulation, once it accumulates, and after dispose, each against the count before it was made. */
    historyTextures: () => {
      const textures = () => glLive().Texture ?? 0;
      const start = textures();
      const pipeline = createPipeline(app.gl, 32, 32);
      const scene = createGpuScene(app.gl, buildRoom());
      const base = textures();
      const off = withParams(app.params, { guardBand: 0, temporal: false });
      for (let i = 0; i < 3; i++) pipeline.render(scene, app.camera(), off);
      const withoutTemporal = textures() - base;
      const on = withParams(off, { temporal: true });
      for (let i = 0; i < 3; i++) pipeline.render(scene, app.camera(), on);
      const accumulating = textures() - base;
      pipeline.render(scene, app.camera(), off);
      pipeline.resize(48, 40);
      pipeline.render(scene, app.camera(), on);
      const afterResize = textures() - base;
      pipeline.dispose();
      scene.dispose();
      return { withoutTemporal, accumulating, afterResize, afterDispose: textures() - start };
    },
    /** The frames the AO-only mode's ray-traced history counts (its g channel) after 24 frames: untold, told still, told not still; and a bad 'still' refused. */
    aoOnlyStill: () => {
      const { gl } = app;
      const size = { width: 32, height: 32 };
      const { depth, dispose: disposeDepth } = roomDepth(app, size);
      const rays = createRayScene(gl, packBvh(meshGeometry(buildRoom())));
      const ao = createAOOnly(gl, size);
      ao.setRayScene(rays);
      const { projection, view } = app.camera();
      const settings = { technique: 'raytraced', temporal: true, temporalBlend: 0.1 } as const;
      const counted = () => {
        const data = ao.readObscurance();
        let most = 0;
        for (let i = 1; i < data.length; i += 4) most = Math.max(most, data[i]!);
        return most;
      };
      const run = (still?: boolean) => {
        ao.resetHistory();
        for (let i = 0; i < 24; i++) ao.render({ depth, projection, view, ...(still === undefined ? {} : { still }) }, settings);
        return counted();
      };
      const untold = run();
      const still = run(true);
      const moving = run(false);
      let refused = '';
      try {
        ao.render({ depth, projection, view, still: 'yes' as never }, settings);
      } catch (error) {
        refused = String(error);
      }
      ao.dispose();
      rays.dispose();
      disposeDepth();
      return { untold, still, moving, refused };
    },
    aoOnlyPatchInPlace: () => {
      const { gl } = app;
      app.render();
      const size = { width: 64, height: 64 };
      const { depth, dispose: disposeDepth } = roomDepth(app, size);
      const meanOf = (ao: ReturnType<typeof createAOOnly>) => {
        const data = ao.readTarget('ao');
        let sum = 0;
        for (let i = 0; i < data.length; i += 4) sum += data[i]!;
        return sum / (data.length / 4);
      };
      const projection = app.camera().projection;
      const patch: Partial<Params> = { radius: 1 };
      const aoOnly = createAOOnly(gl, size);
      aoOnly.render({ depth, projection }, patch);
      const before = meanOf(aoOnly);
      patch.radius = 0.1;
      aoOnly.render({ depth, projection }, patch);
      const after = meanOf(aoOnly);
      const fresh = createAOOnly(gl, size);
      fresh.render({ depth, projection }, { radius: 0.1 });
      const expected = meanOf(fresh);
      // A setting only the full pipeline has is refused, and the next frame is the last good one's.
      let refused = '';
      try {
        aoOnly.render({ depth, projection }, { ...patch, guardBand: 0.1 });
      } catch (error) {
        refused = String(error);
      }
      aoOnly.render({ depth, projection }, patch);
      const afterRefusal = meanOf(aoOnly);
      for (const d of [aoOnly, fresh]) d.dispose();
      disposeDepth();
      assertNoGlError(gl, 'the AO-only renders');
      return { before, after, expected, refused, afterRefusal };
    },
    /**
     * The AO-only mode without a filter, over the room's hardware depth at 64 x 64, for each slice
     * estimator: the largest value of its raw target (the estimate, which may pass 1) and of the
     * obscurance it hands out.
     */
    aoOnlyUnfiltered: () => {
      const { gl } = app;
      const size = { width: 64, height: 64 };
      const { depth, dispose: disposeDepth } = roomDepth(app, size);
      const aoOnly = createAOOnly(gl, size);
      const largest = (data: Float32Array) => data.reduce((m, x, i) => (i % 4 === 0 ? Math.max(m, x) : m), -Infinity);
      const result = (['gtao', 'bitmask'] as const).map((technique) => {
        aoOnly.render({ depth, projection: app.camera().projection }, { technique, filter: 'none' });
        return { technique, raw: largest(aoOnly.readTarget('aoRaw')), handedOut: largest(aoOnly.readObscurance()) };
      });
      aoOnly.dispose();
      disposeDepth();
      assertNoGlError(gl, 'the unfiltered AO-only renders');
      return result;
    },
    /**
     * createAOOnlyWith given GTAO's estimator alone beside createAOOnly, over the room's hardware
     * depth at 64 x 64: the largest difference of their obscurance at the defaults (GTAO), what it
     * says to the bitmask, to `temporal` and to reading a history target, and the largest
     * difference of its next frame from its last good one.
     */
    aoOnlyWith: () => {
      const { gl } = app;
      const size = { width: 64, height: 64 };
      const { depth, dispose: disposeDepth } = roomDepth(app, size);
      const inputs = { depth, projection: app.camera().projection };
      const lean = createAOOnlyWith({ estimators: [gtaoEstimator] }, gl, size);
      const full = createAOOnly(gl, size);
      const largestDifference = (a: Float32Array, b: Float32Array) => a.reduce((m, x, i) => (i % 4 === 0 ? Math.max(m, Math.abs(x - b[i]!)) : m), 0);
      lean.render(inputs);
      full.render(inputs);
      const good = lean.readObscurance();
      const difference = largestDifference(good, full.readObscurance());
      const refusal = (f: () => unknown) => {
        try {
          f();
          return '';
        } catch (error) {
          return String(error);
        }
      };
      const bitmask = refusal(() => lean.render(inputs, { technique: 'bitmask' }));
      const temporal = refusal(() => lean.render(inputs, { temporal: true }));
      const history = refusal(() => lean.readTarget('history0' as never));
      lean.render(inputs);
      const afterRefusals = largestDifference(lean.readObscurance(), good);
      for (const d of [lean, full]) d.dispose();
      disposeDepth();
      assertNoGlError(gl, 'createAOOnlyWith');
      return { difference, bitmask, temporal, history, afterRefusals };
    },
    /**
     * Settings pushed, not polled: an estimator whose pass records each configure it is given,
     * through createAOOnlyWith: the radius of each call over frames with the same patch, a patch
     * changed in place, and a new one; and the error of a pass drawn before it was configured.
     */
    pushedSettings: () => {
      const { gl } = app;
      const size = { width: 32, height: 32 };
      const { depth, dispose: disposeDepth } = roomDepth(app, size);
      const inputs = { depth, projection: app.camera().projection };
      const configured: number[] = [];
      const recording: Estimator<'gtao'> = {
        technique: 'gtao',
        create: (context, triangle) => {
          const pass = gtaoEstimator.create(context, triangle);
          return {
            configure(settings) {
              configured.push(settings.radius);
              pass.configure!(settings);
            },
            render: (passInputs, frame) => pass.render(passInputs, frame),
            dispose: () => pass.dispose(),
          };
        },
      };
      const ao = createAOOnlyWith({ estimators: [recording] }, gl, size);
      const patch = { radius: 0.5 };
      for (let i = 0; i < 4; i++) ao.render(inputs, patch);
      patch.radius = 0.7;
      for (let i = 0; i < 4; i++) ao.render(inputs, patch);
      for (let i = 0; i < 4; i++) ao.render(inputs, { radius: 0.9 });
      const triangle = createFullscreenTriangle(gl);
      const bare = createGtaoPass(gl, triangle);
      const unconfigured = outcome(() => bare.render({ depth, normal: depth, output: { framebuffer: null, ...size } }, { camera: app.camera() }));
      for (const d of [bare, triangle, ao]) d.dispose();
      disposeDepth();
      assertNoGlError(gl, 'pushedSettings');
      return { configured, unconfigured };
    },
    /**
     * The full pipeline and the AO-only mode on the same depth and normals: the pipeline renders
     * the app's scene and view `frames` times (the guard band off, which the AO-only mode lacks);
     * its view-z and decoded normal targets (and, with temporal accumulation, each frame's motion
     * vectors) go to an AO-only instance as a view-z depth and signed normals, rendered as often
     * with the same settings. Returns the largest and mean difference
     * of the obscurance each shaded with, over the viewport, and the pipeline's mean.
     */
    sameObscurance: (patch: Partial<Params>, frames: number) => {
      const { gl } = app;
      const width = 64;
      const height = 64;
      const params = withParams(app.params, { ...patch, guardBand: 0 });
      const camera = app.camera();
      const pipeline = createPipeline(gl, width, height);
      const scene = createGpuScene(gl, buildRoom());
      const aoOnly = createAOOnly(gl, { width, height, depthEncoding: 'view-z', normalEncoding: 'signed' });
      const texture = (data: Float32Array) => {
        const t = gl.createTexture()!;
        gl.bindTexture(gl.TEXTURE_2D, t);
        gl.texStorage2D(gl.TEXTURE_2D, 1, gl.RGBA32F, width, height);
        gl.texSubImage2D(gl.TEXTURE_2D, 0, 0, 0, width, height, gl.RGBA, gl.FLOAT, data);
        gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
        gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
        gl.bindTexture(gl.TEXTURE_2D, null);
        return t;
      };
      let depth: WebGLTexture | undefined;
      let normal: WebGLTexture | undefined;
      let motion: WebGLTexture | undefined;
      for (let frame = 0; frame < frames; frame++) {
        pipeline.render(scene, camera, params);
        if (!depth) depth = texture(pipeline.readTarget('depth'));
        if (!normal) normal = texture(pipeline.readTarget('normal'));
        // The G-buffer's motion vectors, where it drew them: frame by frame (each frame's differ
        // from the last by the interpolation's rounding only, but they are its own).
        if (params.temporal) {
          if (motion) gl.deleteTexture(motion);
          motion = texture(pipeline.readTarget('motion'));
        }
        aoOnly.render({ depth, normal, projection: camera.projection, view: camera.view, ...(motion ? { motion } : {}) }, params);
      }
      const a = pipeline.readObscurance();
      const b = aoOnly.readObscurance();
      let max = 0;
      let sum = 0;
      let mean = 0;
      for (let i = 0; i < a.length; i += 4) {
        const d = Math.abs(a[i]! - b[i]!);
        max = Math.max(max, d);
        sum += d;
        mean += a[i]!;
      }
      for (const d of [pipeline, scene, aoOnly]) d.dispose();
      gl.deleteTexture(depth!);
      gl.deleteTexture(normal!);
      if (motion) gl.deleteTexture(motion);
      assertNoGlError(gl, 'the pipeline and the AO-only mode on the same inputs');
      return { max, mean: sum / (a.length / 4), pipelineMean: mean / (a.length / 4) };
    },
    /**
     * The ray tracer's refusals, each caught (its name and message, or 'no error'): 'raytraced'
     * without a ray scene, with a disposed one, with one from another context, and createRayScene
     * given something that is not a packed BVH; whether the canvas kept the last good frame
     * (its pixels before and after, compared); the GL error state after all of them.
     */
    /** A mesh with an index past its vertices, a GpuScene from another context, a NaN camera: each error, and whether the canvas kept the good frame. */
    carelessScenes: () => {
      const { gl } = app;
      const pipeline = createPipeline(gl, 32, 32);
      const room = buildRoom();
      const scene = createGpuScene(gl, room);
      const camera = app.camera();
      const pixels = () => {
        const out = new Uint8Array(32 * 32 * 4);
        gl.bindFramebuffer(gl.FRAMEBUFFER, null);
        gl.readPixels(0, 0, 32, 32, gl.RGBA, gl.UNSIGNED_BYTE, out);
        return out;
      };
      pipeline.render(scene, camera, app.params);
      const good = pixels();
      const broken = { ...room, groups: [{ material: 0, indices: Uint32Array.from([0, 1, room.positions.length / 3]) }] };
      const other = document.createElement('canvas').getContext('webgl2')!;
      const foreign = createGpuScene(other, room);
      const nanView = { ...camera, view: Float32Array.from(camera.view, (v, i) => (i === 12 ? NaN : v)) };
      const out = {
        indexPastVertices: outcome(() => createGpuScene(gl, broken)),
        foreignScene: outcome(() => pipeline.render(foreign, camera, app.params)),
        nanCamera: outcome(() => pipeline.render(scene, nanView as never, app.params)),
      };
      const kept = pixels().every((v, i) => v === good[i]);
      const error = gl.getError();
      for (const d of [pipeline, scene, foreign]) d.dispose();
      return { out, kept, error };
    },
    /** createAOOnlyWith given what is not an estimator or temporal accumulation: each error, and the live GL objects before and after all of them. */
    carelessFeatures: () => {
      const { gl } = app;
      const before = glLive();
      const size = { width: 32, height: 32 };
      const out = {
        nullEstimator: outcome(() => createAOOnlyWith({ estimators: [null as never] }, gl, size)),
        nameForEstimator: outcome(() => createAOOnlyWith({ estimators: ['gtao' as never] }, gl, size)),
        temporalTrue: outcome(() => createAOOnlyWith({ estimators: [gtaoEstimator], temporal: true as never }, gl, size)),
        createReturnsNull: outcome(() => createAOOnlyWith({ estimators: [gtaoEstimator, { technique: 'alchemy', create: () => null as never }] }, gl, size)),
      };
      return { out, before, after: glLive(), error: gl.getError() };
    },
    /** The room's BVH built in the worker against the one built here (whether every array is equal), and the worker's refusal of a bad index. */
    bvhInWorker: async () => {
      const here = packBvh(meshGeometry(buildRoom()));
      const there = await packBvhInWorker(meshGeometry(buildRoom()));
      const same = (a: Float32Array, b: Float32Array) => a.length === b.length && a.every((v, i) => Object.is(v, b[i]));
      const refused = await packBvhInWorker({ positions: [0, 0, 0, 1, 0, 0, 0, 1, 0], indices: [0, 1, 9] }).then(() => 'no error', (e: Error) => `${e.name}: ${e.message}`);
      const aborting = new AbortController();
      const pending = packBvhInWorker(meshGeometry(buildRoom()), { signal: aborting.signal }).then(() => 'no error', (e: Error) => `${e.name}: ${e.message}`);
      aborting.abort(new Error('stopped'));
      return { nodes: same(here.nodes, there.nodes), triangles: same(here.triangles, there.triangles), depth: here.depth === there.depth, refused, aborted: await pending };
    },
    raytracedRefusals: () => {
      const { gl } = app;
      const pipeline = createPipeline(gl, 32, 32);
      const aoOnly = createAOOnly(gl, { width: 32, height: 32 });
      const scene = createGpuScene(gl, buildRoom());
      const camera = app.camera();
      const params = withParams(app.params, { guardBand: 0, technique: 'raytraced' });
      const bvh = packBvh(meshGeometry(buildRoom()));
      const pixels = () => {
        const out = new Uint8Array(32 * 32 * 4);
        gl.readPixels(0, 0, 32, 32, gl.RGBA, gl.UNSIGNED_BYTE, out);
        return out;
      };
      const rays = createRayScene(gl, bvh);
      pipeline.setRayScene(rays);
      pipeline.render(scene, camera, params);
      const good = pixels();
      const depth = gl.createTexture()!;
      gl.bindTexture(gl.TEXTURE_2D, depth);
      gl.texStorage2D(gl.TEXTURE_2D, 1, gl.DEPTH_COMPONENT24, 32, 32);
      gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
      gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
      const other = document.createElement('canvas').getContext('webgl2')!;
      const foreign = createRayScene(other, bvh);
      const out: Record<string, string> = {
        none: outcome(() => (pipeline.setRayScene(undefined), pipeline.render(scene, camera, params))),
        disposed: outcome(() => {
          const gone = createRayScene(gl, bvh);
          pipeline.setRayScene(gone);
          gone.dispose();
          pipeline.render(scene, camera, params);
        }),
        foreign: outcome(() => pipeline.setRayScene(foreign)),
        notABvh: outcome(() => createRayScene(gl, { nodes: [1, 2, 3] } as never)),
        shortNodes: outcome(() => createRayScene(gl, { ...bvh, nodes: bvh.nodes.subarray(8) })),
        aoOnlyNone: outcome(() => aoOnly.render({ depth, projection: camera.projection, view: camera.view }, { technique: 'raytraced' })),
        aoOnlyNoView: outcome(() => (aoOnly.setRayScene(rays), aoOnly.render({ depth, projection: camera.projection }, { technique: 'raytraced' }))),
        aoOnlyGood: outcome(() => aoOnly.render({ depth, projection: camera.projection, view: camera.view }, { technique: 'raytraced' })),
      };
      const kept = pixels().every((v, i) => v === good[i]);
      const error = gl.getError();
      for (const d of [pipeline, aoOnly, scene, rays, foreign]) d.dispose();
      gl.deleteTexture(depth);
      return { out, kept, error };
    },
    /**
     * Careless and hostile calls to the public API, each caught: what each threw (its name and
     * message, or 'no error'), with the GL error state after all of them and the live GL objects
     * around twenty creates that fail half-way.
     */
    hostileInputs: () => {
      const { gl } = app;
      const texture = (setup: (t: WebGLTexture) => void) => {
        const t = gl.createTexture()!;
        gl.bindTexture(gl.TEXTURE_2D, t);
        setup(t);
        gl.bindTexture(gl.TEXTURE_2D, null);
        return t;
      };
      const nearest = () => {
        gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
        gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
      };
      const depthOf = (size: number, filter: number = gl.NEAREST) => texture(() => {
        gl.texStorage2D(gl.TEXTURE_2D, 1, gl.DEPTH_COMPONENT24, size, size);
        gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, filter);
        gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, filter);
      });
      const depth = depthOf(32);
      const projection = app.camera().projection;
      const ao = createAOOnly(gl, { width: 32, height: 32 });
      const viewZ = createAOOnly(gl, { width: 32, height: 32, depthEncoding: 'view-z' });
      const other = document.createElement('canvas').getContext('webgl2')!;
      const foreign = other.createTexture()!;
      other.bindTexture(other.TEXTURE_2D, foreign);
      const deleted = depthOf(32);
      gl.deleteTexture(deleted);
      const zeroHeight = [...projection];
      zeroHeight[0] = 0;
      const max = gl.getParameter(gl.MAX_TEXTURE_SIZE) as number;
      const pipeline = createPipeline(gl, 32, 32);
      const scene = createGpuScene(gl, buildRoom());
      const params = withParams(app.params, { guardBand: 0 });
      const out: Record<string, string> = {
        good: outcome(() => ao.render({ depth, projection })),
        nanProjection: outcome(() => ao.render({ depth, projection: [...projection].map((v, i) => (i === 5 ? NaN : v)) })),
        zeroHeightProjection: outcome(() => ao.render({ depth, projection: zeroHeight })),
        zeroProjection: outcome(() => ao.render({ depth, projection: new Array(16).fill(0) })),
        linearDepth: outcome(() => ao.render({ depth: depthOf(32, gl.LINEAR), projection })),
        mipmapFilterDepth: outcome(() => ao.render({ depth: texture(() => gl.texStorage2D(gl.TEXTURE_2D, 1, gl.DEPTH_COMPONENT24, 32, 32)), projection })),
        deletedDepth: outcome(() => ao.render({ depth: deleted, projection })),
        foreignDepth: outcome(() => ao.render({ depth: foreign, projection })),
        colourAsDepth: outcome(() => ao.render({ depth: texture(() => (gl.texStorage2D(gl.TEXTURE_2D, 1, gl.RGBA8, 32, 32), nearest())), projection })),
        noStorageDepth: outcome(() => ao.render({ depth: texture(nearest), projection })),
        otherSizeDepth: outcome(() => ao.render({ depth: depthOf(16), projection })),
        integerViewZ: outcome(() => viewZ.render({ depth: texture(() => (gl.texStorage2D(gl.TEXTURE_2D, 1, gl.R32I, 32, 32), nearest())), projection })),
        byteViewZ: outcome(() => viewZ.render({ depth: texture(() => (gl.texStorage2D(gl.TEXTURE_2D, 1, gl.R8, 32, 32), nearest())), projection })),
        byteMotion: outcome(() => ao.render({ depth, projection, motion: texture(() => (gl.texStorage2D(gl.TEXTURE_2D, 1, gl.RGBA8, 32, 32), nearest())) })),
        linearMotion: outcome(() => ao.render({ depth, projection, motion: texture(() => (gl.texStorage2D(gl.TEXTURE_2D, 1, gl.RGBA16F, 32, 32), gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.LINEAR))) })),
        goodAfterBad: outcome(() => ao.render({ depth, projection })),
        pipelineZero: outcome(() => createPipeline(gl, 0, 0)),
        pipelineResizeZero: outcome(() => pipeline.resize(0, 0)),
        aoOnlyTooLarge: outcome(() => createAOOnly(gl, { width: max * 2, height: 8 })),
        aoOnlyResizeTooLarge: outcome(() => ao.resize(max + 1, 8)),
        sizeAfterRefusedResize: `${ao.width} x ${ao.height}`,
        techniqueFoo: outcome(() => pipeline.render(scene, app.camera(), { ...params, technique: 'foo' as never })),
        samples100000: outcome(() => pipeline.render(scene, app.camera(), { ...params, samples: 100000 })),
        nanRadius: outcome(() => pipeline.render(scene, app.camera(), { ...params, radius: NaN })),
        missingSetting: outcome(() => pipeline.render(scene, app.camera(), { ...params, filter: undefined } as never)),
        inPlaceChange: outcome(() => {
          const mutable = { ...params };
          pipeline.render(scene, app.camera(), mutable);
          mutable.samples = 100000;
          pipeline.render(scene, app.camera(), mutable);
        }),
        goodParams: outcome(() => pipeline.render(scene, app.camera(), params)),
        readTargetNope: outcome(() => pipeline.readTarget('nope' as never)),
        readTargetMasks: outcome(() => pipeline.readTarget('masks0' as never)),
        aoOnlyReadTargetNope: outcome(() => ao.readTarget('nope' as never)),
        withParamsUndefined: outcome(() => withParams(app.params, undefined as never)),
        sparseAmbient: outcome(() => withParams(app.params, { ambient: new Array(3) as never })),
      };
      const glError = gl.getError();
      scene.dispose();
      out.disposedScene = outcome(() => pipeline.render(scene, app.camera(), params));
      pipeline.dispose();
      ao.dispose();
      out.pipelineRenderAfterDispose = outcome(() => pipeline.render(scene, app.camera(), params));
      out.pipelineResizeAfterDispose = outcome(() => pipeline.resize(16, 16));
      out.pipelineReadAfterDispose = outcome(() => pipeline.readTarget('depth'));
      out.aoOnlyRenderAfterDispose = outcome(() => ao.render({ depth, projection }));
      out.aoOnlyResizeAfterDispose = outcome(() => ao.resize(16, 16));
      out.disposeTwice = outcome(() => (pipeline.dispose(), ao.dispose()));
      viewZ.dispose();
      gl.deleteTexture(depth);

      // Twenty creates that fail after they have made textures and framebuffers: the k-th
      // framebuffer completeness check reports INCOMPLETE_ATTACHMENT.
      const before = glLive();
      const proto = WebGL2RenderingContext.prototype;
      const check = proto.checkFramebufferStatus;
      const failures: string[] = [];
      for (let k = 0; k < 20; k++) {
        let calls = 0;
        proto.checkFramebufferStatus = function (this: WebGL2RenderingContext, target: number) {
          return calls++ === k % 6 ? this.FRAMEBUFFER_INCOMPLETE_ATTACHMENT : check.call(this, target);
        };
        try {
          failures.push(outcome(() => (k % 2 === 0 ? createPipeline(gl, 32, 32) : createAOOnly(gl, { width: 32, height: 32 }))));
        } finally {
          proto.checkFramebufferStatus = check;
        }
      }
      return { outcomes: out, glError, failures, before, afterFailures: glLive() };
    },
    /** Loses the context; every create and render of the package then throws ContextLostError, and so do objects made before the loss once it is restored. */
    acrossContextLoss: async () => {
      const { gl } = app;
      const extension = gl.getExtension('WEBGL_lose_context')!;
      const pipeline = createPipeline(gl, 32, 32);
      const ao = createAOOnly(gl, { width: 32, height: 32 });
      const room = buildRoom();
      const scene = createGpuScene(gl, room);
      const params = withParams(app.params, { guardBand: 0 });
      const depth = gl.createTexture();
      const event = (name: string) => new Promise((resolve) => canvas.addEventListener(name, resolve, { once: true }));
      pipeline.render(scene, app.camera(), params);
      // A read still on its way when the context goes: it must reject, not hang or answer zeros.
      const pendingRead = pipeline.readTargetAsync('depth').then(
        () => 'resolved',
        (error: Error) => `${error.name}: ${error.message}`,
      );
      const lost = event('webglcontextlost');
      extension.loseContext();
      await lost;
      const whileLost = {
        pendingRead: await pendingRead,
        createPipeline: outcome(() => createPipeline(gl, 32, 32)),
        createAOOnly: outcome(() => createAOOnly(gl, { width: 32, height: 32 })),
        createGpuScene: outcome(() => createGpuScene(gl, room)),
        pipelineRender: outcome(() => pipeline.render(scene, app.camera(), params)),
        pipelineResize: outcome(() => pipeline.resize(40, 40)),
        aoOnlyRender: outcome(() => ao.render({ depth: depth!, projection: app.camera().projection })),
      };
      await new Promise((resolve) => setTimeout(resolve, 0));
      const restored = event('webglcontextrestored');
      extension.restoreContext();
      await restored;
      const afterRestore = {
        pipelineRender: outcome(() => pipeline.render(scene, app.camera(), params)),
        aoOnlyRender: outcome(() => ao.render({ depth: depth!, projection: app.camera().projection })),
        freshPipeline: outcome(() => {
          const fresh = createPipeline(gl, 32, 32);
          const freshScene = createGpuScene(gl, room);
          fresh.render(freshScene, app.camera(), params);
          fresh.dispose();
          freshScene.dispose();
        }),
      };
      pipeline.dispose();
      ao.dispose();
      return { whileLost, afterRestore, glError: gl.getError() };
    },
    /** Loses the context through WEBGL_lose_context and waits until the app has rebuilt it. */
    loseAndRestoreContext: async () => {
      const extension = app.gl.getExtension('WEBGL_lose_context');
      if (!extension) throw new Error('WEBGL_lose_context is not available');
      const event = (name: string) => new Promise((resolve) => canvas.addEventListener(name, resolve, { once: true }));
      const lost = event('webglcontextlost');
      extension.loseContext();
      await lost;
      // Restoring is allowed only once the lost event's dispatch has finished.
      await new Promise((resolve) => setTimeout(resolve, 0));
      const restored = event('webglcontextrestored');
      extension.restoreContext();
      await restored;
    },
  };
}

/** Installs window.alchemyTest over the demo app. */
export function exposeTestApi(app: App, canvas: HTMLCanvasElement, messages: { list(): string[] }, capture: Capture, truth: TruthTools): void {
  const api = {
    ...truthApi(app, truth),
    ...stateApi(app),
    ...loadingApi(app, canvas),
    ...readingApi(app, capture),
    ...timingApi(app),
    ...temporalApi(app),
    ...lifetimeApi(app, canvas),
    messages: () => messages.list(),
  };
  Object.assign(window, { alchemyTest: api });
}
