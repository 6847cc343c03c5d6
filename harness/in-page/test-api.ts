/**
 * window.alchemyTest: what the headless tests (tests/browser) call through page.evaluate, in
 * test mode only (?test). Buffers come back base64-encoded. Nothing here runs in the
 * interactive demo.
 */
import { createPipeline, type TargetName } from '../src/pipeline.js';
import { createAOOnly } from '../src/ao-only.js';
import { createGpuScene } from '../src/scene/gpu.js';
import { buildRoom } from '../src/scene/builtin.js';
import { FILTERS, paramNames, schema, TECHNIQUES, withParams, type ParamSpec, type Params } from '../src/params.js';
import { createRandom } from '../src/sampling/prng.js';
import { assertNoGlError } from '../src/gl/context.js';
import type { App } from './app.js';
import { toQuery } from './url.js';
import { base64ToBytes, bytesToBase64 } from '../tools/encode.js';
import { rmse } from '../tools/rmse.js';


/** The canvas as PNG and the state that made it (settings, camera, the URL that reopens it). */
/** What headless tests call through page.evaluate. Buffers come back base64-encoded. */
export function exposeTestApi(app: App, canvas: HTMLCanvasElement, messages: { list(): string[] }, captureScreenshot: (app: App) => Promise<{ png: Blob; json: string }>) {
  const api = {
    params: () => structuredClone(app.params),
    setParams: (next: Partial<Params>) => app.setParams(next),
    orbit: () => structuredClone(app.orbit),
    setOrbit: (next: Partial<App['orbit']>) => {
      app.orbit = { ...app.orbit, ...next };
    },
    query: () => toQuery(app.params, app.orbit),
    loadUrl: (url: string) => app.loadUrl(url),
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
    /** Fetches each URL into a File and drops them all on the canvas, as a user would. */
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
    /** Renders and reads a pipeline target: 4 floats per pixel, rows bottom-up. */
    renderAndReadTarget: (name: Exclude<TargetName, 'zbuffer'>) => {
      app.render();
      return { width: app.pipeline.width, height: app.pipeline.height, data: bytesToBase64(app.pipeline.readTarget(name)) };
    },
    /** Renders and reads the obscurance the frame shades with (pipeline.readObscurance). */
    renderAndReadObscurance: () => {
      app.render();
      return { width: app.pipeline.width, height: app.pipeline.height, data: bytesToBase64(app.pipeline.readObscurance()) };
    },
    /**
     * The study's auto-tune, scored in the page: for each settings patch, renders the frame and
     * returns the RMSE of the obscurance the shading reads against `reference` (Float32 per pixel, NaN =
     * masked, base64). One call for a whole grid instead of one AO buffer sent back per candidate;
     * the page's own settings are not changed.
     */
    rmseBatch: (reference: string, patches: Partial<Params>[]) => {
      const bytes = base64ToBytes(reference);
      const truth = new Float32Array(bytes.buffer, bytes.byteOffset, bytes.byteLength / 4);
      // The G-buffer is the same for every candidate: draw it once, then rerun only the AO.
      app.render();
      const camera = app.camera();
      return patches.map((patch) => {
        const p = withParams(app.params, patch);
        app.pipeline.renderObscurance(camera, p);
        return rmse(truth, app.pipeline.readObscurance(), 4);
      });
    },
    /** Renders `frames` frames and returns the GPU ms per pass of the latest measured one. */
    gpuTimings: async (frames = 6) => {
      for (let i = 0; i < frames && app.timer.latest().size === 0; i++) {
        app.render();
        app.gl.finish();
        await new Promise((resolve) => setTimeout(resolve, 20));
      }
      return { available: app.timer.available, passes: Object.fromEntries(app.timer.latest()) };
    },
    /** Renders `warmup` frames, then `frames` timed ones; returns each pass's median GPU ms (with `stats`, { median, min, max }). */
    timePasses: async (warmup = 2, frames = 5, stats = false) => {
      const settle = async () => {
        for (let tries = 0; app.timer.pending > 0 && tries < 2000; tries++) {
          app.timer.endFrame();
          await new Promise((resolve) => setTimeout(resolve, 0));
        }
      };
      for (let i = 0; i < warmup; i++) app.render();
      await settle();
      app.timer.drain();
      for (let i = 0; i < frames; i++) app.render();
      await settle();
      const byPass: Record<string, number[]> = {};
      for (const frame of app.timer.drain()) for (const [pass, ms] of frame) (byPass[pass] ??= []).push(ms);
      return Object.fromEntries(
        Object.entries(byPass).map(([pass, list]) => {
          const sorted = list.sort((a, b) => a - b);
          const median = sorted[sorted.length >> 1]!;
          return [pass, stats ? { median, min: sorted[0]!, max: sorted[sorted.length - 1]! } : median];
        }),
      );
    },
    screenshot: async () => {
      const { png, json } = await captureScreenshot(app);
      const head = new Uint8Array(await png.slice(0, 8).arrayBuffer());
      return { type: png.type, size: png.size, signature: Array.from(head), json };
    },
    camera: () => {
      const camera = app.camera();
      return { view: [...camera.view], projection: [...camera.projection], near: camera.near, far: camera.far };
    },
    project: (point: [number, number, number]) => app.project(point),
    probes: () => app.probes(),
    messages: () => messages.list(),
    sceneLabel: () => app.sceneLabel,
    /**
     * Creates a pipeline, a scene and an AO-only instance, renders every technique and filter and
     * a resize through them, disposes all three, and returns the live GL object counts (needs
     * tools/gl-counter.ts installed) before, while alive, and after.
     */
    lifecycle: () => {
      const { gl } = app;
      const live = () => (window as unknown as { __glLive: () => Record<string, number> }).__glLive();
      const before = live();
      const pipeline = createPipeline(gl, 64, 64);
      const scene = createGpuScene(gl, buildRoom());
      const aoOnly = createAOOnly(gl, { width: 64, height: 64 });
      const depth = gl.createTexture()!;
      gl.bindTexture(gl.TEXTURE_2D, depth);
      gl.texStorage2D(gl.TEXTURE_2D, 1, gl.DEPTH_COMPONENT24, 64, 64);
      gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
      gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
      const listenersBefore = (window as unknown as { __contextListeners: number }).__contextListeners;
      for (const technique of TECHNIQUES) {
        for (const filter of FILTERS) {
          pipeline.render(scene, app.camera(), { ...app.params, technique, filter });
          aoOnly.render({ depth, projection: app.camera().projection }, { technique, filter });
        }
      }
      pipeline.resize(80, 48);
      pipeline.render(scene, app.camera(), app.params);
      aoOnly.resize(80, 48);
      assertNoGlError(gl, 'the lifecycle renders');
      const alive = live();
      pipeline.dispose();
      scene.dispose();
      aoOnly.dispose();
      gl.deleteTexture(depth);
      const contextListeners = (window as unknown as { __contextListeners: number }).__contextListeners - listenersBefore;
      return { before, alive, after: live(), contextListeners };
    },
    /**
     * Renders `frames` frames at small sizes, changing every parameter (a seeded random value from
     * its range each frame; compile-time ones every 100 frames) and the canvas size every 50;
     * asserts no GL error after each frame and returns the live GL object counts over time.
     */
    soak: (frames: number, seed = 1) => {
      const random = createRandom(seed);
      const live = () => (window as unknown as { __glLive: () => Record<string, number> }).__glLive();
      const sizes = [[64, 64], [48, 80], [96, 32], [1, 1], [64, 64]] as const;
      const counts: { frame: number; live: Record<string, number> }[] = [];
      const pick = (name: (typeof paramNames)[number]): unknown => {
        const spec: ParamSpec = schema[name];
        switch (spec.kind) {
          case 'number': {
            // Keep N and the blur radius modest: the soak is about state changes, not shader size.
            const max = name === 'samples' ? 32 : spec.max;
            const value = spec.min + random() * (max - spec.min);
            return spec.integer ? Math.round(value) : value;
          }
          case 'enum': return spec.options[Math.floor(random() * spec.options.length)];
          case 'boolean': return random() < 0.5;
          case 'color': return [random(), random(), random()];
        }
      };
      // Warm-up: one frame per option of every enum, so each pass has built a program once;
      // from then on, a growing count is a leak, not a first use.
      for (const name of paramNames) {
        const spec: ParamSpec = schema[name];
        if (spec.kind !== 'enum' || name === 'scene') continue;
        for (const option of spec.options) {
          app.setParams({ [name]: option } as Partial<Params>);
          app.render();
        }
        app.setParams({ [name]: spec.value } as Partial<Params>);
      }
      for (let frame = 0; frame < frames; frame++) {
        const patch: Record<string, unknown> = {};
        for (const name of paramNames) {
          if (name === 'scene') continue;
          const spec: ParamSpec = schema[name];
          if (spec.compileTime && frame % 100 !== 0) continue;
          patch[name] = pick(name);
        }
        app.setParams(patch as Partial<Params>);
        if (frame % 50 === 0) [canvas.width, canvas.height] = sizes[(frame / 50) % sizes.length]!;
        app.render();
        assertNoGlError(app.gl, `soak frame ${frame}`);
        if (frame % 250 === 0 || frame === frames - 1) counts.push({ frame, live: live() });
      }
      return counts;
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
  Object.assign(window, { alchemyTest: api });
}

