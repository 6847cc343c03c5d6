/**
 * "Trace the truth": the ray-traced AO the study scores against (harness/truth/raytrace.ts:
 * cosine-weighted rays bounded at r against the scene's own triangles), for the view on screen,
 * in workers, progressively: a coarse preview first (every few pixels, 16 rays), then the truth
 * itself (256 rays, the study's seed), at most about 320 pixels along the longer side. Then the
 * truth, or the difference from the obscurance the frame shades with, drawn over the canvas, and
 * the RMSE between the two. Moving the camera or changing the scene abandons a trace.
 */
import { mergeMeshes, type MeshData, type Params } from 'alchemy-ao';
import { viewSpaceGeometry } from '../harness/truth/points.js';
import { rmse } from '../harness/metrics.js';
import type { App } from './app.js';
import { writeTruthColour } from './truth-colour.js';
import { gridOf, type TruthFrame, type TruthMessage } from './truth-grid.js';

/** The passes: a preview, then the study's truth. */
const PASSES = [
  { rays: 16, seed: 101, coarsen: 4 },
  { rays: 256, seed: 1, coarsen: 1 },
] as const;

/** The longest side the truth is traced at, in points. */
const MAX_SIDE = 320;

export interface TruthImage {
  /** Points across and down (the canvas divided by `stride`). */
  width: number;
  height: number;
  /** Canvas pixels per point: point (x, y) lies at pixel (x stride + stride / 2, y stride + stride / 2). */
  stride: number;
  rays: number;
  /** AO per point (rows bottom-up, NaN on background). */
  truth: Float32Array;
  /** The frame's obscurance at the same points. */
  ours: Float32Array;
  /** RMSE of ours against the truth over the foreground. */
  rmse: number;
  /** Whether this is the final pass (the study's truth) rather than a preview. */
  final: boolean;
}

export interface TruthTracer {
  /** Traces the view on screen; resolves with the final image, or undefined when abandoned. */
  trace(onPass: (image: TruthImage) => void, onProgress: (done: number, total: number) => void): Promise<TruthImage | undefined>;
  cancel(): void;
  /**
   * Starts the workers (they load the ray tracer) ahead of the first trace, so that pressing T
   * costs the page only the readbacks; a page calls it once it is idle.
   */
  warm(): void;
  readonly running: boolean;
}

/** What the frame draws, in world space: the scene, and the mover where it is shown. */
export type SceneGeometry = () => { mesh: MeshData; parts?: { mesh: MeshData; model: ArrayLike<number> }[] } | undefined;

export function createTruthTracer(app: App, geometry: SceneGeometry, workerCount = Math.max(1, Math.min(4, (navigator.hardwareConcurrency || 2) - 1))): TruthTracer {
  /** The workers, kept between traces (a cancelled trace's are terminated: they may be mid-range). */
  let workers: Worker[] = [];
  let running = false;
  let generation = 0;
  const pool = () => {
    if (workers.length === 0) workers = Array.from({ length: workerCount }, () => new Worker(new URL('./truth-worker.ts', import.meta.url), { type: 'module', name: 'alchemy-ao truth' }));
    return workers;
  };
  const stop = () => {
    for (const worker of workers) worker.terminate();
    workers = [];
    running = false;
  };
  return {
    get running() {
      return running;
    },
    warm: () => void pool(),
    cancel() {
      generation++;
      if (running) stop();
    },
    async trace(onPass, onProgress) {
      this.cancel();
      const mine = ++generation;
      const scene = geometry();
      if (!scene) return undefined;
      running = true;
      // Started now if not warmed: they load while the page reads the frame back.
      pool();
      // The last frame drawn (the G-buffer's depth and normals, and the obscurance it shaded
      // with), read back without a stall: the copies queue behind the frame on the GPU, and the
      // page draws on while they finish.
      const pipeline = app.pipeline;
      const { width, height } = pipeline;
      const camera = app.camera();
      const params: Params = app.params;
      const [depth4, normal4, ours] = await Promise.all([pipeline.readTargetAsync('depth'), pipeline.readTargetAsync('normal'), pipeline.readObscuranceAsync()]);
      if (generation !== mine) return undefined;
      const depth = new Float32Array(width * height);
      const normal = new Float32Array(width * height * 3);
      for (let i = 0; i < width * height; i++) {
        depth[i] = depth4[i * 4]!;
        normal[i * 3] = normal4[i * 4]!;
        normal[i * 3 + 1] = normal4[i * 4 + 1]!;
        normal[i * 3 + 2] = normal4[i * 4 + 2]!;
      }
      const mesh = scene.parts?.length ? mergeMeshes('traced', [{ mesh: scene.mesh }, ...scene.parts]) : scene.mesh;
      const base = Math.max(1, Math.ceil(Math.max(width, height) / MAX_SIDE));
      const geometryView = viewSpaceGeometry(mesh, camera.view);
      for (const worker of workers) worker.postMessage({ scene: { geometry: geometryView } } satisfies TruthMessage);
      let last: TruthImage | undefined;
      for (const pass of PASSES) {
        const stride = base * pass.coarsen;
        const { w, h } = gridOf(width, height, stride);
        const frame: TruthFrame = { width, height, stride, depth, normal, projection: Array.from(camera.projection) };
        for (const worker of workers) worker.postMessage({ frame } satisfies TruthMessage);
        const truth = new Float32Array(w * h);
        // Rows in small bands, handed to whichever worker is free, so progress is even.
        const band = Math.max(1, Math.ceil(2000 / Math.max(1, w)));
        const ranges: [number, number][] = [];
        for (let y = 0; y < h; y += band) ranges.push([y * w, Math.min(h, y + band) * w]);
        let done = 0;
        const finished = await new Promise<boolean>((resolve) => {
          let next = 0;
          const feed = (worker: Worker) => {
            const range = ranges[next++];
            if (!range) return;
            worker.postMessage({ trace: { id: mine, options: { radius: params.radius, rays: pass.rays, seed: pass.seed }, start: range[0], end: range[1] } } satisfies TruthMessage);
          };
          for (const worker of workers) {
            worker.onmessage = (event: MessageEvent<{ id: number; start: number; ao: Float32Array }>) => {
              if (generation !== mine) return resolve(false);
              truth.set(event.data.ao, event.data.start);
              done++;
              onProgress(done, ranges.length);
              if (done === ranges.length) resolve(true);
              else feed(worker);
            };
            worker.onerror = () => resolve(false);
            feed(worker);
          }
          if (ranges.length === 0) resolve(true);
        });
        if (!finished || generation !== mine) {
          if (generation === mine) stop();
          return undefined;
        }
        last = scoreAt(ours, width, { width: w, height: h, stride, rays: pass.rays, truth, final: pass === PASSES[PASSES.length - 1] });
        onPass(last);
      }
      running = false;
      return last;
    },
  };
}

/** A traced image with `ours` (a read-back obscurance, 4 floats per pixel, a frame `width` wide) at its points, and its RMSE against the truth. */
function scoreAt(ours: Float32Array, width: number, image: Omit<TruthImage, 'ours' | 'rmse'>): TruthImage {
  const { pixel } = gridOf(width, image.height * image.stride, image.stride);
  const oursAt = Float32Array.from({ length: image.truth.length }, (_, i) => {
    const { x, y } = pixel(i);
    return Number.isNaN(image.truth[i]!) ? NaN : Math.min(1, ours[(y * width + x) * 4]!);
  });
  return { ...image, ours: oursAt, rmse: rmse(image.truth, oursAt) };
}

/** The obscurance the app's last frame shaded with (read without a stall), at a traced image's points, and its RMSE against the truth. */
export async function rescore(app: App, image: TruthImage): Promise<TruthImage> {
  const { pipeline } = app;
  const width = pipeline.width;
  return scoreAt(await pipeline.readObscuranceAsync(), width, image);
}

/** Draws a traced image into a 2D canvas of its own size (rows bottom-up in the image, top-down on the canvas). */
export function drawTruth(canvas: HTMLCanvasElement, image: TruthImage, show: 'truth' | 'difference'): void {
  canvas.width = image.width;
  canvas.height = image.height;
  const context = canvas.getContext('2d');
  if (!context) return;
  const pixels = context.createImageData(image.width, image.height);
  for (let y = 0; y < image.height; y++) {
    for (let x = 0; x < image.width; x++) writeTruthColour(pixels.data, ((image.height - 1 - y) * image.width + x) * 4, image, y * image.width + x, show);
  }
  context.putImageData(pixels, 0, 0);
}
