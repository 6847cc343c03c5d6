/**
 * One view of the study: a scene seen by one camera, opened in the demo's test mode. It traces
 * the view's ground truths (cached), renders each configuration, and scores its obscurance and
 * its shaded frame against them; the auto-tune's whole grid is scored in the page in one call.
 */
import { writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { PNG } from 'pngjs';
import { defaultParams, SLICE_TECHNIQUES, type Params } from '../src/params.js';
import { boundingSphere, type MeshData } from '../src/scene/mesh.js';
import { openDemo, type DemoPage } from '../harness/demo-page.js';
import { launchBrowser, startDemoServer, withoutKnownSceneNoise } from '../harness/browser.js';
import { sharedModelsDir } from '../harness/paths.js';
import { differenceImage, linearToSrgb, luma, rmse, srgbToLinear } from '../harness/metrics.js';
import { structuralSimilarity } from '../harness/ssim.js';
import { groundTruth } from '../harness/truth/reference.js';
import { imageKey, settingsOf } from '../harness/settings.js';
import type { Configuration } from './configurations.js';
import type { StudyCell } from './report.js';
import type { SceneSpec } from '../harness/scenes.js';

export interface ViewOptions {
  outDir: string;
  size: { width: number; height: number };
  rays: number;
  quick: boolean;
}

/** A view, opened and with its truths traced, ready to score configurations. */
export interface View {
  scene: SceneSpec;
  camera: number;
  radius: number;
  demo: DemoPage;
  /** Ray-traced AO per pixel, NaN on background, GL row order. */
  truth: Float32Array;
  /** The same weighed by the Alchemy paper's falloff: what its estimator aims at. */
  falloffTruth: Float32Array;
  truthError: number;
  /** `${scene}-cam${camera}`, with `-r${scale}` at a radius other than the scene's: the prefix of the view's image files. */
  prefix: string;
}

/**
 * `values` (GL rows) with NaN everywhere but the pixels within a tenth of the image's height of
 * its edge: the band where an occluder off screen can matter for the radii the study uses.
 */
export function edgeOnly(values: Float32Array, width: number, height: number): Float32Array {
  const band = Math.round(height / 10);
  return values.map((v, i) => {
    const x = i % width;
    const y = Math.floor(i / width);
    return x < band || y < band || x >= width - band || y >= height - band ? v : NaN;
  });
}

/** A grey PNG of per-pixel values (GL rows, NaN black), scaled by `scale`. */
export function writeGrey(file: string, values: ArrayLike<number>, width: number, height: number, scale = 1): void {
  const png = new PNG({ width, height });
  for (let y = 0; y < height; y++) {
    for (let x = 0; x < width; x++) {
      const v = values[(height - 1 - y) * width + x]!; // GL rows are bottom-up
      const g = Number.isNaN(v) ? 0 : Math.round(Math.min(1, Math.max(0, v * scale)) * 255);
      png.data.set([g, g, g, 255], (y * width + x) * 4);
    }
  }
  writeFileSync(file, PNG.sync.write(png));
}

const channel0 = (data: Float32Array) => Float32Array.from({ length: data.length / 4 }, (_, i) => data[i * 4]!);

/** A canvas read back (rows top-down, RGBA bytes) as RGB in [0, 1], rows bottom-up like the targets. */
const glOrder = ({ width, height, data }: { width: number; height: number; data: Uint8Array }) => {
  const out = new Float32Array(width * height * 3);
  for (let y = 0; y < height; y++) for (let x = 0; x < width; x++) for (let k = 0; k < 3; k++) out[((height - 1 - y) * width + x) * 3 + k] = data[(y * width + x) * 4 + k]! / 255;
  return out;
};

/** Opens one view, frames the camera and traces both truths at `radius` (`scale` times the scene's, for the file names). */
export async function openView(open: (query: Record<string, string | number>) => Promise<DemoPage>, scene: SceneSpec, mesh: MeshData, camera: number, radius: number, options: ViewOptions, scale = 1): Promise<View> {
  const sphere = boundingSphere(mesh.bounds);
  const spec = scene.cameras[camera]!;
  const demo = await open({ ...scene.query, radius });
  await demo.call('setOrbit', { azimuth: spec.azimuth, elevation: spec.elevation, ...(spec.distance ? { distance: spec.distance * sphere.radius, target: sphere.center } : {}) });
  const matrices = await demo.call<{ view: number[]; projection: number[] }>('camera');
  const buffers = { depth: await demo.target('depth'), normal: await demo.target('normal'), view: matrices.view, projection: matrices.projection };
  const key = `${scene.name}/${camera}`;
  const truth = await groundTruth(buffers, mesh, { radius, rays: options.rays, seed: 1 }, key);
  const falloff = await groundTruth(buffers, mesh, { radius, rays: options.rays, seed: 1, falloff: 'alchemy' }, key);
  const prefix = `${scene.name}-cam${camera}${scale === 1 ? '' : `-r${scale}`}`;
  writeGrey(join(options.outDir, 'images', `${prefix}-truth.png`), truth.ao, options.size.width, options.size.height);
  return { scene, camera, radius, demo, truth: truth.ao, falloffTruth: falloff.ao, truthError: truth.standardError, prefix };
}

/**
 * The final image's reference: the frame shaded with the truth as its AO. Shading is linear in
 * AO (I = AO Ka + direct, shaders/shading.frag.glsl), so it is the frame with AO off less
 * Ka (1 - truth), Ka = ambient x albedo (both read from the page, sRGB-decoded).
 */
async function shadedReference(view: View): Promise<{ shadedTruth: Float32Array; unoccluded: Float32Array }> {
  await view.demo.call('setParams', { ...settingsOf({ radius: view.radius }), debugView: 'albedo' });
  const albedo = glOrder(await view.demo.canvas());
  await view.demo.call('setParams', { ...settingsOf({ radius: view.radius, aoEnabled: false }), debugView: 'final' });
  const unoccluded = glOrder(await view.demo.canvas());
  const ambient = defaultParams().ambient;
  const shadedTruth = new Float32Array(unoccluded.length);
  for (let i = 0; i < shadedTruth.length; i++) {
    const ka = ambient[i % 3]! * srgbToLinear(albedo[i]!);
    const ao = view.truth[Math.floor(i / 3)]!;
    shadedTruth[i] = Number.isNaN(ao) ? NaN : linearToSrgb(srgbToLinear(unoccluded[i]!) - ka * (1 - ao));
  }
  return { shadedTruth, unoccluded };
}

/**
 * Scores every configuration on a training view: RMSE and SSIM against the truths, against the
 * 576-sample reference of the same settings, and of the shaded frame; GPU ms of the AO stage;
 * the AO and difference images. A configuration several studies share is rendered once.
 */
export async function scoreConfigurations(view: View, configs: readonly Configuration[], options: ViewOptions, step: (label: string) => void): Promise<StudyCell[]> {
  const { demo, radius, truth } = view;
  const { width, height } = options.size;
  const depth = (await demo.target('depth')).data;
  const mask = (values: Float32Array) => values.map((v, i) => (depth[i * 4]! < 0 ? v : NaN));
  const obscurance = async (patch: Partial<Params>) => {
    await demo.call('setParams', settingsOf({ radius, ...patch }));
    return channel0((await demo.obscurance()).data);
  };
  const { shadedTruth, unoccluded } = await shadedReference(view);
  const edgeTruth = edgeOnly(truth, width, height);
  // The thesis' reference: the same settings at 576 samples, unfiltered, keyed by every setting
  // that changes the image (sample space included).
  const sampledReferences = new Map<string, Float32Array>();
  const measured = new Map<string, StudyCell>();
  const cells: StudyCell[] = [];
  for (const config of configs) {
    const patch = { radius, ...config.patch };
    const key = `${config.off ?? false}:${imageKey(patch)}`;
    const same = measured.get(key);
    if (same) {
      cells.push({ ...same, study: config.study, label: config.label });
      step(`${view.prefix} ${config.label}`);
      continue;
    }
    // The slice estimators' reference is 8 slices of 16 steps a side, 256 reads: the march is
    // capped at 16 steps (src/techniques/slice/layout.ts), and SwiftShader fails to build the program with 16
    // slices of them.
    const referencePatch = { ...patch, filter: 'none', resolution: 'full', ...((SLICE_TECHNIQUES as readonly string[]).includes(settingsOf(patch).technique ?? '') ? { samples: 256, slices: 8 } : { samples: 576 }) } as const;
    const referenceKey = imageKey(referencePatch);
    if (!sampledReferences.has(referenceKey)) sampledReferences.set(referenceKey, mask(await obscurance(referencePatch)));
    const result = config.off ? new Float32Array(width * height).fill(1) : await obscurance(patch);
    let finalImage = unoccluded;
    if (!config.off) {
      await demo.call('setParams', settingsOf(patch));
      finalImage = glOrder(await demo.canvas());
    }
    // Medians after a warm-up: the first frame of a new N also pays for its shader's JIT.
    const passes = config.off ? {} : await demo.call<Record<string, { median: number; min: number; max: number }>>('timePasses', 1, options.quick ? 2 : 5, true);
    const ms = Object.entries(passes).filter(([k]) => k !== 'gbuffer' && k !== 'shading').reduce((sum, [, v]) => sum + v.median, 0);
    const frameMs = Object.values(passes).reduce((sum, v) => sum + v.median, 0);
    const id = `${view.prefix}-${config.study.replace(/\W+/g, '')}-${config.label.replace(/\W+/g, '_')}`;
    writeGrey(join(options.outDir, 'images', `${id}.png`), mask(result), width, height);
    writeGrey(join(options.outDir, 'images', `${id}-diff.png`), differenceImage(truth, result), width, height, 4);
    const cell: StudyCell = {
      scene: view.scene.name,
      camera: view.camera,
      study: config.study,
      label: config.label,
      params: settingsOf(patch),
      rmseTruth: rmse(truth, result),
      // null (in the JSON) where no foreground reaches the edge: an object seen whole.
      rmseEdge: edgeTruth.some((v) => !Number.isNaN(v)) ? rmse(edgeTruth, result) : NaN,
      rmseFalloff: rmse(view.falloffTruth, result),
      rmseShaded: rmse(shadedTruth, finalImage),
      ssimShaded: structuralSimilarity(luma(shadedTruth), luma(finalImage), width, height),
      rmseSampled: rmse(sampledReferences.get(referenceKey)!, result),
      ssimTruth: structuralSimilarity(truth, result, width, height),
      ms,
      frameMs,
      passes,
      image: `images/${id}.png`,
      diff: `images/${id}-diff.png`,
      truth: `images/${view.prefix}-truth.png`,
      truthError: view.truthError,
    };
    cells.push(cell);
    measured.set(key, cell);
    step(`${view.prefix} ${config.label}`);
  }
  return cells;
}

/** Renders `patch` on the view and writes its obscurance as images/`name`.png; returns that path. */
export async function writeObscurance(view: View, patch: Partial<Params>, options: ViewOptions, name: string): Promise<string> {
  await view.demo.call('setParams', settingsOf({ radius: view.radius, ...patch }));
  const ao = channel0((await view.demo.obscurance()).data).map((v, i) => (Number.isNaN(view.truth[i]!) ? NaN : v));
  writeGrey(join(options.outDir, 'images', `${name}.png`), ao, options.size.width, options.size.height);
  return `images/${name}.png`;
}

/** The RMSE against the view's truth of each settings patch, scored in the page over one G-buffer. */
export async function scoreInPage(view: View, patches: readonly Partial<Params>[]): Promise<number[]> {
  const truth = Buffer.from(view.truth.buffer, view.truth.byteOffset, view.truth.byteLength).toString('base64');
  return view.demo.call<number[]>('rmseBatch', truth, patches.map((patch) => settingsOf({ radius: view.radius, ...patch })));
}

/** A study's browser: the demo served (with ../shared/models when there), pages opened at the study's size, and each closed with its page errors checked. */
export async function openStudyBrowser(size: { width: number; height: number }) {
  const shared = sharedModelsDir();
  const server = await startDemoServer(shared ? [shared] : []);
  const browser = await launchBrowser();
  return {
    server,
    browser,
    /** Opens the demo in test mode with `query`, at `at` (default: the study's size). */
    open: (query: Record<string, string | number>, at = size) => openDemo(browser.browser, server.url, query, at),
    /** Closes a page; throws with its errors if it had any beyond the known scene warnings. */
    async closeChecked(demo: DemoPage) {
      const errors = withoutKnownSceneNoise(demo.problems.errors);
      await demo.close();
      if (errors.length) throw new Error(errors.join('\n'));
    },
    async close() {
      await browser.close();
      await server.close();
    },
  };
}
