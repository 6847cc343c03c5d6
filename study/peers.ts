/**
 * npm run study:peers: the AO a user would pick instead of alchemy-ao, tuned against the same
 * ray-traced truth as alchemy-ao's own auto-tune, on the study's scenes and cameras.
 *
 * Each peer (three.js GTAOPass, SAOPass and SSAOPass, N8AO at its defaults and at 8 samples, in
 * three's EffectComposer; pmndrs postprocessing's SSAOEffect in its own) runs on the study's meshes, seen through the study's own view and projection matrices at the study's size
 * (bench/peers.html, as the bench uses it), and shows its AO alone. Its own parameters span a
 * grid around the scene's radius r (the radius the truth integrates over); the setting whose
 * worst scene class (interiors, rooms, objects) is lowest on the training views is chosen, as
 * alchemy-ao's auto-tune chooses, and scored on the held-out views beside the peer's defaults.
 * alchemy-ao's own three.js pass runs through the same page at its defaults and its tuned
 * preset, so both sides of the table go through the same harness.
 *
 *   npm run study:peers -- --out DIR     writes DIR/peers.json and DIR/images/*-peer-*.png
 *   npm run study:peers -- --quick       the room only, 64 x 64, a two-point grid per peer
 *   npm run study:peers -- --ours --merge docs/data/peers.json --out DIR
 *                                        alchemy-ao's entries alone, re-scored, beside that run's peers
 */
import { mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { join, resolve } from 'node:path';
import { PNG } from 'pngjs';
import { schema } from '../src/params.js';
import { aoRadiusFor, type MeshData } from '../src/scene/mesh.js';
import { TUNED_PRESETS } from '../src/tuned-presets.js';
import { parseArgs } from '../harness/args.js';
import { openDemo } from '../harness/demo-page.js';
import { launchBrowser, openPage, startDemoServer, withoutKnownSceneNoise } from '../harness/browser.js';
import { machineInfo } from '../harness/machine.js';
import { rmse, srgbToLinear } from '../harness/metrics.js';
import { repoRoot, sharedModelsDir } from '../harness/paths.js';
import { classOf, SCENE_CLASSES, type SceneClass } from './configurations.js';
import { isTraining, studyScenes, type SceneSpec } from '../harness/scenes.js';
import { openView, writeGrey, type ViewOptions } from './view.js';

type Settings = Record<string, number | string | boolean>;

/** A peer: the page's name for it, its defaults, and its grid around the radius r. */
export interface PeerSpec {
  name: string;
  /** The page's peer (harness/peer-names.ts). */
  page: string;
  /** What its own defaults are, as the grid's names (documentation; the page starts from them). */
  defaults: Settings;
  /** The grid at the scene's radius r, for a camera whose far plane is `far`. */
  grid: (r: number, quick: boolean, far: number) => Settings[];
}

/** Every combination of the axes' values. */
function product(axes: Record<string, readonly (number | string)[]>): Settings[] {
  return Object.entries(axes).reduce<Settings[]>((sets, [name, values]) => sets.flatMap((set) => values.map((v) => ({ ...set, [name]: v }))), [{}]);
}
const scaled = (r: number, factors: readonly number[]) => factors.map((f) => Number((f * r).toPrecision(3)));

/**
 * The grids: each peer's radius at half, once and twice the truth's r (the truth is cosine AO
 * bounded at r), and its other shape parameters around their defaults. Where a first run chose a
 * value at a grid's end, the grid goes further that way, and an axis whose choice was clear
 * (GTAOPass's distance exponent, SAO's bias) is held there to keep the run's length. Units as each peer
 * documents them: N8AO's and GTAOPass's radius and SSAOPass's kernel radius in world units,
 * SSAOPass's distances in linear depth over (far - near), SAOPass's kernel radius in pixels; each
 * grid includes the values that make the peer's falloff match r, so no peer loses to a unit.
 */
export const PEER_SPECS: PeerSpec[] = [
  {
    name: 'N8AO',
    page: 'N8AO default',
    defaults: { aoRadius: 5, distanceFalloff: 1, intensity: 5 },
    grid: (r, quick) => product(quick ? { aoRadius: scaled(r, [1]), distanceFalloff: [1], intensity: [1, 5] } : { aoRadius: scaled(r, [0.5, 1, 2]), distanceFalloff: [0.25, 1, 4], intensity: [1, 2, 3, 5] }),
  },
  {
    // N8AO's cheaper mode (the bench's 'N8AO 8 samples'), tuned on its own over the same grid.
    name: 'N8AO (8 samples)',
    page: 'N8AO 8 samples',
    defaults: { aoRadius: 5, distanceFalloff: 1, intensity: 5 },
    grid: (r, quick) => product(quick ? { aoRadius: scaled(r, [1]), distanceFalloff: [1], intensity: [1, 5] } : { aoRadius: scaled(r, [0.5, 1, 2]), distanceFalloff: [0.25, 1, 4], intensity: [1, 2, 3, 5] }),
  },
  {
    name: 'pmndrs SSAOEffect',
    page: 'pmndrs SSAOEffect',
    defaults: { radius: 0.1825, intensity: 1, bias: 0.025, fade: 0.01 },
    // Its radius is a fraction of the screen, not a length, so it is spanned as such; its world
    // proximity threshold (beyond which an occluder counts less) at 0.5, 1 and 2 r, the falloff
    // half of it.
    grid: (r, quick) => {
      const proximity = (f: number) => ({ worldProximityThreshold: Number((f * r).toPrecision(3)), worldProximityFalloff: Number((0.5 * f * r).toPrecision(3)) });
      const radii = quick ? [0.1] : [0.05, 0.1, 0.18, 0.3];
      // Widened where a first run chose the end: intensity 4 and 2 r.
      const intensities = quick ? [1, 2] : [1, 2, 4, 8];
      const factors = quick ? [1] : [0.5, 1, 2, 4];
      return radii.flatMap((radius) => intensities.flatMap((intensity) => factors.map((f) => ({ radius, intensity, ...proximity(f) }))));
    },
  },
  {
    name: 'three GTAOPass',
    page: 'three GTAOPass',
    defaults: { radius: 0.25, distanceExponent: 1, thickness: 1, scale: 1, distanceFallOff: 1 },
    grid: (r, quick) => product(quick ? { radius: scaled(r, [1]), scale: [0.5, 1] } : { radius: scaled(r, [0.5, 1, 2]), distanceExponent: [2], scale: [0.5, 1, 1.5, 2.5], thickness: [1, 4, 10] }),
  },
  {
    name: 'three SSAOPass',
    page: 'three SSAOPass',
    defaults: { kernelRadius: 8, minDistance: 0.005, maxDistance: 0.1 },
    // Its distances are depth differences over (far - near): spanned in units of r / far.
    grid: (r, quick, far) => {
      const depth = (f: number) => Number(((f * r) / far).toPrecision(3));
      return product(quick ? { kernelRadius: scaled(r, [1]), maxDistance: [depth(1), 0.1] } : { kernelRadius: scaled(r, [0.5, 1, 2, 4]), minDistance: [depth(0.005), depth(0.05)], maxDistance: [1, 2, 4].map(depth) });
    },
  },
  {
    name: 'three SAOPass',
    page: 'three SAOPass',
    defaults: { saoKernelRadius: 100, saoScale: 1, saoIntensity: 0.18, saoBias: 0.5 },
    // SAO divides its scale by the camera's far plane: its falloff 1 / (1 + (scale d / far)^2)
    // halves at d = far / scale, so the grid puts that distance at 0.5, 1 and 2 r; its occlusion
    // term then goes as cos(theta) r, so its intensity is spanned in units of 1 / r.
    grid: (r, quick, far) => {
      const at = (f: number) => Number(((f * far) / r).toPrecision(3));
      const per = (i: number) => Number((i / r).toPrecision(3));
      return product(quick ? { saoKernelRadius: [16, 100], saoScale: [at(1)], saoIntensity: [per(0.3)] } : { saoKernelRadius: [50, 100, 200], saoScale: [2, 1, 0.5, 0.25].map(at), saoIntensity: [0.3, 1, 3].map(per), saoBias: [0.05] });
    },
  },
];

/** alchemy-ao through the same page: its defaults, its cheaper settings and, where one ships, its tuned GTAO preset (src/tuned-presets.ts). */
const OUR_DEFAULTS = { technique: schema.technique.value, range: schema.range.value, slices: schema.slices.value, thinOccluder: schema.thinOccluder.value, samples: schema.samples.value, resolution: schema.resolution.value };
export const OURS: { name: string; settings: Settings }[] = [
  { name: 'alchemy-ao (defaults: GTAO)', settings: OUR_DEFAULTS },
  // Its cheaper settings, timed by the bench as alchemy-ao/three half resolution and N=8.
  { name: 'alchemy-ao (half resolution)', settings: { ...OUR_DEFAULTS, resolution: 'half' } },
  { name: 'alchemy-ao (N = 8)', settings: { ...OUR_DEFAULTS, samples: 8 } },
  // Where the last study shipped one: a tuned preset the held-out views scored worse than the defaults is left out.
  ...Object.entries(TUNED_PRESETS as Record<string, Settings>)
    .filter(([name]) => name === 'tuned: gtao')
    .map(([name, preset]) => ({ name: `alchemy-ao (${name})`, settings: { ...OUR_DEFAULTS, ...preset } })),
  { name: 'alchemy-ao (Alchemy at the defaults)', settings: { ...OUR_DEFAULTS, technique: 'alchemy' } },
  { name: 'alchemy-ao (bitmask at the defaults)', settings: { ...OUR_DEFAULTS, technique: 'bitmask' } },
  // Not screen space: one frame of rays against the view's own triangles (bench/peers.ts builds
  // the BVH of the mesh it loaded), filtered as the defaults filter.
  { name: 'alchemy-ao (ray-traced, 1 ray)', settings: { ...OUR_DEFAULTS, technique: 'raytraced', rays: 1 } },
  { name: 'alchemy-ao (ray-traced, 4 rays)', settings: { ...OUR_DEFAULTS, technique: 'raytraced', rays: 4 } },
];

export interface PeerResult {
  name: string;
  /** The setting chosen on the training views, and the grid it came from. */
  chosen: Settings;
  gridSize: number;
  onGridEdge: string[];
  trainingByClass: Partial<Record<SceneClass, number>>;
  defaultTrainingByClass: Partial<Record<SceneClass, number>>;
  /** Per held-out view: RMSE at the peer's defaults and at the chosen setting, and the chosen image. */
  heldOut: { scene: string; camera: number; rmseDefault: number; rmseTuned: number; image: string; truth: string }[];
}

const mean = (values: readonly number[]) => values.reduce((a, b) => a + b, 0) / Math.max(1, values.length);

function byClass(errors: readonly number[], scenes: readonly string[]): Partial<Record<SceneClass, number>> {
  const sums: Partial<Record<SceneClass, number[]>> = {};
  for (const [i, scene] of scenes.entries()) (sums[classOf(scene) ?? 'rooms'] ??= []).push(errors[i]!);
  return Object.fromEntries(Object.entries(sums).map(([c, v]) => [c, mean(v)]));
}
const worst = (classes: Partial<Record<SceneClass, number>>) => Math.max(...Object.values(classes));

/** A peer's AO-only canvas (sRGB-encoded by three's OutputPass, rows top-down) as linear obscurance in GL row order. */
function decodeAO(base64: string): Float32Array {
  const image = PNG.sync.read(Buffer.from(base64, 'base64'));
  const out = new Float32Array(image.width * image.height);
  for (let y = 0; y < image.height; y++) for (let x = 0; x < image.width; x++) out[(image.height - 1 - y) * image.width + x] = srgbToLinear(image.data[(y * image.width + x) * 4]! / 255);
  return out;
}

const base64Of = (a: Float32Array | Uint32Array) => Buffer.from(a.buffer, a.byteOffset, a.byteLength).toString('base64');
const indicesOf = (mesh: MeshData) => Uint32Array.from(mesh.groups.flatMap((g) => Array.from(g.indices)));

/** Which axes of the grid the chosen setting sits at an end of (a hint that the grid is too narrow). */
function edges(grid: readonly Settings[], chosen: Settings): string[] {
  return Object.keys(chosen).filter((k) => {
    const values = [...new Set(grid.map((s) => s[k]))].filter((v): v is number => typeof v === 'number').sort((a, b) => a - b);
    return values.length > 2 && (chosen[k] === values[0] || chosen[k] === values[values.length - 1]);
  });
}

async function main() {
  const { flag, option } = parseArgs();
  const quick = flag('quick');
  const outDir = resolve(option('out') ?? join(repoRoot, 'study/out'));
  const options: ViewOptions = { outDir, size: quick ? { width: 64, height: 64 } : { width: 320, height: 240 }, rays: quick ? 64 : 256, quick };
  const only = option('peers');
  // --ours: no peer is run; with --merge, an earlier run's peers stand beside the new scores.
  const oursOnly = flag('ours');
  const merge = option('merge');
  if (merge && !oursOnly) throw new Error('--merge keeps an earlier run\'s peers: give it with --ours');
  const specs = oursOnly ? [] : only ? PEER_SPECS.filter((p) => only.split(',').some((n) => p.name.includes(n))) : PEER_SPECS;
  const scenes = studyScenes(quick);
  mkdirSync(join(outDir, 'images'), { recursive: true });
  const shared = sharedModelsDir();
  const server = await startDemoServer(shared ? [shared] : []);
  const browser = await launchBrowser();
  const browserVersion = browser.browser.version();
  const started = Date.now();
  const open = (query: Record<string, string | number>) => openDemo(browser.browser, server.url, query, options.size);
  const peerPage = await openPage(browser.browser, `${server.url}/bench/peers.html`, options.size);
  await peerPage.page.waitForFunction(() => 'alchemyPeersReady' in window, { timeout: 120_000 });
  const call = <T>(name: string, ...args: unknown[]) => peerPage.page.evaluate((n, a) => (window as unknown as { alchemyPeers: Record<string, (...x: unknown[]) => unknown> }).alchemyPeers[n]!(...a), name, args) as Promise<T>;
  const training = new Map<string, number[][]>(); // per peer: [candidate][training view] RMSE
  const trainingDefaults = new Map<string, number[]>();
  const trainingScenes: string[] = [];
  const ours: { name: string; scene: string; camera: number; rmse: number; image?: string }[] = [];
  const results: PeerResult[] = specs.map((s) => ({ name: s.name, chosen: {}, gridSize: 0, onGridEdge: [], trainingByClass: {}, defaultTrainingByClass: {}, heldOut: [] }));
  /** Per peer, the index of its chosen setting: every scene's grid has the same axes in the same order, only r differs. */
  const chosenIndex: number[] = [];
  const radii: Record<string, number> = {};
  let renderer = '';
  /** Scores `settings` of `page` on the open view: RMSE against its truth, and the AO itself. */
  const score = async (truth: Float32Array, settings: Settings) => {
    const ao = decodeAO(await call<string>('aoWith', settings));
    return { rmse: rmse(truth, ao), ao };
  };
  const views: { scene: SceneSpec; mesh: MeshData; camera: number; radius: number }[] = [];
  for (const scene of scenes) {
    const mesh = scene.mesh();
    const radius = scene.radius ?? aoRadiusFor(mesh.bounds);
    radii[scene.name] = radius;
    for (const camera of scene.cameras.keys()) views.push({ scene, mesh, camera, radius });
  }
  try {
    // Training first (every peer's whole grid), then the held-out views with each peer's choice.
    for (const pass of ['training', 'held out'] as const) {
      let loaded = '';
      for (const { scene, mesh, camera, radius } of views) {
        if ((pass === 'training') !== isTraining(scene, camera)) continue;
        const view = await openView(open, scene, mesh, camera, radius, options);
        const { view: viewMatrix, projection } = await view.demo.call<{ view: number[]; projection: number[] }>('camera');
        renderer ||= await view.demo.call<string>('renderer');
        const errors = withoutKnownSceneNoise(view.demo.problems.errors);
        await view.demo.close();
        if (errors.length) throw new Error(errors.join('\n'));
        if (loaded !== scene.name) {
          await call('loadMesh', base64Of(mesh.positions), base64Of(mesh.normals), base64Of(indicesOf(mesh)));
          loaded = scene.name;
        }
        if (pass === 'training') trainingScenes.push(scene.name);
        for (const [k, spec] of specs.entries()) {
          await call('setupView', options.size.width, options.size.height, spec.page, viewMatrix, projection);
          const far = projection[14]! / (projection[10]! + 1);
          const defaults = await score(view.truth, {});
          if (pass === 'training') {
            const grid = spec.grid(radius, quick, far);
            const errs = training.get(spec.name) ?? training.set(spec.name, grid.map(() => [])).get(spec.name)!;
            // The defaults first: a setting the grid changes stays changed for the next one.
            (trainingDefaults.get(spec.name) ?? trainingDefaults.set(spec.name, []).get(spec.name)!).push(defaults.rmse);
            for (const [i, settings] of grid.entries()) errs[i]!.push((await score(view.truth, { ...spec.defaults, ...settings })).rmse);
          } else {
            const result = results[k]!;
            // The choice at this scene's own radius.
            const settings = spec.grid(radius, quick, far)[chosenIndex[k]!]!;
            const tuned = await score(view.truth, { ...spec.defaults, ...settings });
            const image = `images/${view.prefix}-peer-${spec.name.replace(/\W+/g, '_')}.png`;
            writeGrey(join(outDir, image), tuned.ao.map((v, i) => (Number.isNaN(view.truth[i]!) ? NaN : v)), options.size.width, options.size.height);
            result.heldOut.push({ scene: scene.name, camera, rmseDefault: defaults.rmse, rmseTuned: tuned.rmse, image, truth: `images/${view.prefix}-truth.png` });
          }
          process.stderr.write(`\r${pass} ${view.prefix} ${spec.name}`.padEnd(60) + `${((Date.now() - started) / 1000).toFixed(0)} s`);
        }
        if (pass === 'held out') {
          await call('setupView', options.size.width, options.size.height, 'alchemy-ao/three multiply', viewMatrix, projection);
          for (const [i, o] of OURS.entries()) {
            const result = await score(view.truth, { ...o.settings, radius });
            // The defaults' image, for the side-by-side figures.
            const image = `images/${view.prefix}-peer-alchemy-ao.png`;
            if (i === 0) writeGrey(join(outDir, image), result.ao.map((v, j) => (Number.isNaN(view.truth[j]!) ? NaN : v)), options.size.width, options.size.height);
            ours.push({ name: o.name, scene: scene.name, camera, rmse: result.rmse, ...(i === 0 ? { image } : {}) });
          }
          process.stderr.write(`\r${pass} ${view.prefix} alchemy-ao`.padEnd(60) + `${((Date.now() - started) / 1000).toFixed(0)} s`);
        }
      }
      if (pass === 'training') {
        for (const [k, spec] of specs.entries()) {
          const errs = training.get(spec.name)!;
          const scoreOf = (i: number) => worst(byClass(errs[i]!, trainingScenes));
          const best = errs.map((_, i) => i).reduce((a, b) => (scoreOf(b) < scoreOf(a) ? b : a));
          const result = results[k]!;
          chosenIndex[k] = best;
          // Reported at r = 1 and far = 1: a radius-like setting is a multiple of the scene's r (SAO's scale, of far / r).
          const unit = spec.grid(1, quick, 1);
          result.chosen = unit[best]!;
          result.gridSize = errs.length;
          result.onGridEdge = edges(unit, unit[best]!);
          result.trainingByClass = byClass(errs[best]!, trainingScenes);
          result.defaultTrainingByClass = byClass(trainingDefaults.get(spec.name)!, trainingScenes);
        }
      }
    }
  } finally {
    process.stderr.write('\n');
    await peerPage.page.close();
    await browser.close();
    await server.close();
  }
  const report = {
    date: new Date().toISOString(),
    quick,
    size: options.size,
    rays: options.rays,
    machine: machineInfo(),
    renderer,
    browser: await browserVersion,
    radii,
    classes: SCENE_CLASSES,
    seconds: Math.round((Date.now() - started) / 1000),
    note: 'chosen: each peer setting at r = 1 (radius-like settings scale with the scene radius r; the others are as written)',
    peers: results,
    ours,
  };
  if (merge) {
    // The earlier run's peers, meta and date; this run's alchemy-ao entries, dated on their own.
    const earlier = JSON.parse(readFileSync(resolve(merge), 'utf8')) as typeof report;
    if (earlier.quick !== quick) throw new Error(`--merge ${merge}: a ${earlier.quick ? 'quick' : 'full'} run's peers cannot stand beside a ${quick ? 'quick' : 'full'} run's scores`);
    const merged = { ...earlier, ours, oursRun: { date: report.date, seconds: report.seconds, renderer: report.renderer, browser: report.browser } };
    writeFileSync(join(outDir, 'peers.json'), `${JSON.stringify(merged, null, 1)}\n`);
  } else writeFileSync(join(outDir, 'peers.json'), `${JSON.stringify(report, null, 1)}\n`);
  for (const r of results) {
    const held = mean(r.heldOut.map((h) => h.rmseTuned));
    console.log(`${r.name}: chosen ${JSON.stringify(r.chosen)}${r.onGridEdge.length ? ` (grid edge: ${r.onGridEdge.join(', ')})` : ''}; training worst class ${worst(r.defaultTrainingByClass).toFixed(4)} -> ${worst(r.trainingByClass).toFixed(4)}; held out ${mean(r.heldOut.map((h) => h.rmseDefault)).toFixed(4)} -> ${held.toFixed(4)}`);
  }
  for (const name of new Set(ours.map((o) => o.name))) console.log(`${name}: held out ${mean(ours.filter((o) => o.name === name).map((o) => o.rmse)).toFixed(4)}`);
  console.log(`wrote ${join(outDir, 'peers.json')}`);
}

await main();
