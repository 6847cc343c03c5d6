/**
 * The package as npm delivers it: `npm pack` gives an ESM package with types, an exports map,
 * sideEffects false and no test or demo files; installed into a fresh project and bundled there
 * with Vite, it renders AO in headless Chromium; and it stays within its size budget.
 */
import { execFileSync } from 'node:child_process';
import { mkdtempSync, mkdirSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { build } from 'vite';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { APP_BUDGET, BUDGET, bundleCost, measure, staticClosure } from '../../scripts/size.js';
import { openPage } from '../../harness/browser.js';
import { serveFolder } from '../../harness/static-server.js';
import { repoRoot } from '../../harness/paths.js';
import { useBrowser } from './demo.js';

const session = useBrowser();
let work: string;
let tarball: string;
let files: string[];

beforeAll(() => {
  work = mkdtempSync(join(tmpdir(), 'alchemy-ao-pack-'));
  // What prepack does, run on its own so that the build's log cannot mix with pack's JSON.
  execFileSync('npm', ['run', 'build:lib'], { cwd: repoRoot, stdio: 'pipe' });
  execFileSync('npm', ['run', 'build:cli'], { cwd: repoRoot, stdio: 'pipe' });
  const out = execFileSync('npm', ['pack', '--json', '--ignore-scripts', '--pack-destination', work], { cwd: repoRoot, encoding: 'utf8', stdio: ['ignore', 'pipe', 'pipe'] });
  const info = JSON.parse(out) as { filename: string; files: { path: string }[] }[];
  tarball = join(work, info[0]!.filename);
  files = info[0]!.files.map((f) => f.path);
}, 300_000);

afterAll(() => {
  if (work) rmSync(work, { recursive: true, force: true });
});

describe('npm pack', () => {
  it('ships ESM with types and an exports map, and no tests, demo, examples or tools', () => {
    const manifest = JSON.parse(readFileSync(join(repoRoot, 'package.json'), 'utf8'));
    expect(manifest.type).toBe('module');
    expect(manifest.sideEffects).toBe(false);
    expect(manifest.exports['.']).toEqual({ types: './dist/index.d.ts', import: './dist/index.js' });
    expect(manifest.exports['./three']).toEqual({ types: './dist/three/index.d.ts', import: './dist/three.js' });
    expect(manifest.exports['./three/postprocessing']).toEqual({ types: './dist/three/postprocessing.d.ts', import: './dist/three-postprocessing.js' });
    for (const f of ['dist/three.js', 'dist/three-postprocessing.js', 'dist/three/index.d.ts', 'dist/three/postprocessing.d.ts']) expect(files).toContain(f);
    expect(files).toContain('dist/index.js');
    expect(files).toContain('dist/index.d.ts');
    expect(files.some((f) => /^dist\/assets\/parse-worker-.*\.js$/.test(f))).toBe(true);
    for (const f of files) expect(f, f).not.toMatch(/^(tests|demo|examples|tools|scripts|public|\.ci)\//);
    expect(files).not.toContain('index.html');
  });

  it('declares as runtime dependencies exactly the packages the core imports, and three and postprocessing as optional peers of the three.js entries only', () => {
    const manifest = JSON.parse(readFileSync(join(repoRoot, 'package.json'), 'utf8')) as { dependencies: Record<string, string>; peerDependencies: Record<string, string>; peerDependenciesMeta: Record<string, { optional?: boolean }> };
    const importsOf = (selected: string[]) => {
      const imported = new Set<string>();
      for (const file of selected) {
        const text = readFileSync(join(repoRoot, file), 'utf8');
        for (const m of text.matchAll(/(?:\bfrom\s*|\bimport\s*\(?\s*)["']([^"'./][^"']*)["']/g)) imported.add(m[1]!.startsWith('@') ? m[1]!.split('/').slice(0, 2).join('/') : m[1]!.split('/')[0]!);
      }
      return [...imported].sort();
    };
    // The workers under dist/assets/ carry their dependencies inside (and their error messages name
    // other packages): only the entries and their chunks import packages.
    const bundled = files.filter((f) => /^dist\/.*\.js$/.test(f) && !f.startsWith('dist/cli/') && !f.startsWith('dist/assets/'));
    // The three.js entries and the chunks only they load; the ray tracer's entries and the chunks only they load (its BVH build).
    const dist = join(repoRoot, 'dist');
    const coreClosure = staticClosure(dist, ['index.js']);
    const threeFiles: string[] = [...staticClosure(dist, ['three.js', 'three-postprocessing.js', 'three-react.js'])].filter((f) => !coreClosure.has(f)).map((f) => `dist/${f}`);
    const rayFiles: string[] = [...staticClosure(dist, ['raytraced.js', 'raytraced-worker.js'])].filter((f) => !coreClosure.has(f)).map((f) => `dist/${f}`);
    const core = bundled.filter((f) => !threeFiles.includes(f) && !rayFiles.includes(f));
    // The ray tracer's entry builds its BVH with three-mesh-bvh (over three's BufferGeometry): optional peers it alone imports.
    expect(importsOf(rayFiles)).toEqual(['three', 'three-mesh-bvh']);
    expect(manifest.peerDependenciesMeta['three-mesh-bvh']?.optional).toBe(true);
    expect(threeFiles.length).toBeGreaterThanOrEqual(2);
    expect(importsOf(core)).toEqual(Object.keys(manifest.dependencies).sort());
    // The three.js entries import the core by its name (one copy of it in the app), three, pmndrs
    // postprocessing, and (the react-three-fiber component) react and @react-three/postprocessing.
    expect(importsOf(threeFiles)).toEqual(['@react-three/postprocessing', 'alchemy-ao', 'postprocessing', 'react', 'three']);
    for (const peer of ['three', 'postprocessing', 'react', '@react-three/fiber', '@react-three/postprocessing']) expect(manifest.peerDependenciesMeta[peer]?.optional, peer).toBe(true);
    expect(manifest.dependencies).not.toHaveProperty('lil-gui');
    expect(manifest.dependencies).not.toHaveProperty('three');
  });

  it(`stays within its size budget (minified + gzip: the core ${BUDGET.index / 1024} KiB, the scene entry beyond it ${BUDGET.scene / 1024} KiB, its parse worker ${BUDGET.worker / 1024} KiB, its glTF worker ${BUDGET.gltfWorker / 1024} KiB, the three.js entries ${BUDGET.three / 1024} KiB, the ray tracer's ${BUDGET.raytraced / 1024} KiB)`, async () => {
    const dist = join(repoRoot, 'dist');
    const sizes = await measure(dist);
    const sizeOf = (files: Iterable<string>) => [...files].reduce((n, f) => n + sizes.find((s) => s.file === f)!.minGzip, 0);
    const core = staticClosure(dist, ['index.js']);
    const scene = [...staticClosure(dist, ['scene.js'])].filter((f) => !core.has(f));
    const three = [...staticClosure(dist, ['three.js', 'three-postprocessing.js', 'three-react.js'])].filter((f) => !core.has(f));
    const raytraced = [...staticClosure(dist, ['raytraced.js', 'raytraced-worker.js'])].filter((f) => !core.has(f));
    const report = JSON.stringify({ sizes, core: [...core], scene, three, raytraced });
    expect(sizeOf(raytraced), report).toBeLessThanOrEqual(BUDGET.raytraced);
    expect(sizeOf(core), report).toBeLessThanOrEqual(BUDGET.index);
    expect(sizeOf(scene), report).toBeLessThanOrEqual(BUDGET.scene);
    expect(sizes.find((s) => s.file.startsWith('assets/parse-worker'))!.minGzip, report).toBeLessThanOrEqual(BUDGET.worker);
    expect(sizes.find((s) => s.file.startsWith('assets/gltf-worker'))!.minGzip, report).toBeLessThanOrEqual(BUDGET.gltfWorker);
    expect(sizeOf(three), report).toBeLessThanOrEqual(BUDGET.three);
  });

  it(`costs an app what it uses: a three.js app adds at most ${APP_BUDGET.three / 1024} KiB for AlchemyAOPass, a plain WebGL2 app at most ${APP_BUDGET.aoOnly / 1024} KiB for createAOOnly and ${APP_BUDGET.aoOnlyWith / 1024} KiB for createAOOnlyWith GTAO alone, none with a worker file or an eval`, async () => {
    const three = createApp('three-only', { three: THREE_VERSION });
    const base = await bundleCost(three, `import * as THREE from 'three'; window.x = [THREE.WebGLRenderer, THREE.Scene];`);
    const withPass = await bundleCost(three, `import * as THREE from 'three'; import { AlchemyAOPass } from 'alchemy-ao/three'; window.x = [THREE.WebGLRenderer, THREE.Scene, AlchemyAOPass];`);
    const plain = createApp('plain', {});
    const aoOnly = await bundleCost(plain, `import { createAOOnly } from 'alchemy-ao'; window.x = createAOOnly;`);
    const aoOnlyWith = await bundleCost(plain, `import { createAOOnlyWith, gtaoEstimator } from 'alchemy-ao'; window.x = () => createAOOnlyWith({ estimators: [gtaoEstimator] }, null, {});`);
    const report = JSON.stringify({ base: base.gzip, withPass: withPass.gzip, aoOnly: aoOnly.gzip, aoOnlyWith: aoOnlyWith.gzip });
    // An app that does not use the ray tracer carries none of it: not its pass, its shader or its BVH build.
    for (const [name, cost] of Object.entries({ withPass, aoOnly, aoOnlyWith })) for (const marker of ['raytraced_occluded', 'MeshBVH', 'STACK_DEPTH', 'gtao_occluders_saw']) expect(cost.code.includes(marker), `${name} holds '${marker}'`).toBe(false);
    for (const cost of [withPass, aoOnly, aoOnlyWith]) {
      expect(cost.files.filter((f) => /worker/i.test(f)), report).toEqual([]);
      expect(cost.warnings.filter((w) => /eval/i.test(w)), report).toEqual([]);
    }
    expect(withPass.gzip - base.gzip, report).toBeLessThanOrEqual(APP_BUDGET.three);
    expect(aoOnly.gzip, report).toBeLessThanOrEqual(APP_BUDGET.aoOnly);
    expect(aoOnlyWith.gzip, report).toBeLessThanOrEqual(APP_BUDGET.aoOnlyWith);
    // What choosing at build time leaves out is real: the other three estimators and temporal accumulation.
    expect(aoOnlyWith.gzip, report).toBeLessThan(aoOnly.gzip - 2 * 1024);
  }, 300_000);

  it('installs into a fresh project, bundles with Vite there, and renders AO in Chromium', async () => {
    const app = createApp('app', {});
    // The command-line renderer is installed as a bin with its page beside it.
    expect(execFileSync(join(app, 'node_modules/.bin/alchemy-ao'), ['--help'], { encoding: 'utf8' })).toMatch(/^usage: alchemy-ao render/);
    expect(files).toContain('dist/cli/render/index.html');
    const result = await runApp<{ min: number; error: number; triangles: number | string }>(
      app,
      `import { createPipeline, createGpuScene, defaultParams } from 'alchemy-ao';
import { buildRoom, orbitCamera, ROOM, loadObj } from 'alchemy-ao/scene';
      const gl = document.getElementById('c').getContext('webgl2');
      const pipeline = createPipeline(gl, 128, 128);
      const scene = createGpuScene(gl, buildRoom());
      const camera = orbitCamera(ROOM.orbit, 1, 10);
      pipeline.render(scene, camera, defaultParams());
      const ao = pipeline.readTarget('aoRaw');
      let min = 1; for (let i = 0; i < ao.length; i += 4) min = Math.min(min, ao[i]);
      // The worker ships and starts from the bundle: parse a tiny OBJ through it.
      const blob = new Blob(['v 0 0 0\\nv 1 0 0\\nv 0 1 0\\nf 1 2 3\\n']);
      const url = URL.createObjectURL(blob);
      const model = await loadObj(url + '#tiny.obj').catch((e) => ({ error: String(e) }));
      window.result = { min, error: gl.getError(), triangles: model.mesh ? model.mesh.groups[0].indices.length / 3 : model.error };`,
    );
    expect(result.error).toBe(0);
    expect(result.min).toBeLessThan(0.7);
    expect(result.triangles).toBe(1);
  }, 300_000);

  it(`alchemy-ao/raytraced: a plain WebGL2 app with three and three-mesh-bvh installs it, bundles, and traces AO (the corner dark, no GL error); it costs at most ${APP_BUDGET.raytraced / 1024} KiB beyond createAOOnly`, async () => {
    const app = createApp('raytraced-app', { three: THREE_VERSION, 'three-mesh-bvh': devVersion('three-mesh-bvh') });
    const result = await runApp<{ min: number; max: number; error: number; triangles: number }>(
      app,
      `import { createPipeline, createGpuScene, defaultParams, withParams } from 'alchemy-ao';
      import { buildRoom, orbitCamera, ROOM } from 'alchemy-ao/scene';
      import { createRayScene, meshGeometry, packBvh } from 'alchemy-ao/raytraced';
      const gl = document.getElementById('c').getContext('webgl2');
      const pipeline = createPipeline(gl, 128, 128);
      const room = buildRoom();
      const scene = createGpuScene(gl, room);
      const rays = createRayScene(gl, packBvh(meshGeometry(room)));
      pipeline.setRayScene(rays);
      pipeline.render(scene, orbitCamera(ROOM.orbit, 1, 10), withParams(defaultParams(), { technique: 'raytraced', rays: 16, filter: 'none' }));
      const ao = pipeline.readTarget('aoRaw');
      let min = 1, max = 0; for (let i = 0; i < ao.length; i += 4) { min = Math.min(min, ao[i]); max = Math.max(max, ao[i]); }
      window.result = { min, max, error: gl.getError(), triangles: rays.triangleCount };`,
    );
    expect(result.error).toBe(0);
    expect(result.min).toBeLessThan(0.5);
    expect(result.max).toBe(1);
    expect(result.triangles).toBeGreaterThan(1000);
    const aoOnly = await bundleCost(app, `import { createAOOnly } from 'alchemy-ao'; window.x = createAOOnly;`);
    const traced = await bundleCost(app, `import { createAOOnly } from 'alchemy-ao'; import { createRayScene, packBvh } from 'alchemy-ao/raytraced'; window.x = [createAOOnly, createRayScene, packBvh];`);
    expect(traced.gzip - aoOnly.gzip, JSON.stringify({ aoOnly: aoOnly.gzip, traced: traced.gzip })).toBeLessThanOrEqual(APP_BUDGET.raytraced);
    // The markers the apps without it are searched for are the ray tracer's: its bundle holds them.
    for (const marker of ['raytraced_occluded', 'MeshBVH', 'STACK_DEPTH', 'gtao_occluders_saw']) expect(traced.code.includes(marker), marker).toBe(true);
  }, 300_000);

  it('alchemy-ao/three: a three.js app with three and postprocessing installs, bundles and draws AO with both passes', async () => {
    const app = createApp('three-app', { three: THREE_VERSION, postprocessing: POSTPROCESSING_VERSION });
    const result = await runApp<{ three: number[]; pmndrs: number[]; error: number }>(
      app,
      `import * as THREE from 'three';
      import { EffectComposer as ThreeComposer } from 'three/addons/postprocessing/EffectComposer.js';
      import { EffectComposer } from 'postprocessing';
      import { buildRoom, orbitEye, ROOM } from 'alchemy-ao/scene';
      import { AlchemyAOPass, toBufferGeometry } from 'alchemy-ao/three';
      import { AlchemyAOPostPass } from 'alchemy-ao/three/postprocessing';
      const canvas = document.getElementById('c');
      const renderer = new THREE.WebGLRenderer({ canvas, preserveDrawingBuffer: true });
      renderer.setSize(128, 128, false);
      const room = buildRoom();
      const geometry = toBufferGeometry(room);
      const scene = new THREE.Scene();
      scene.add(new THREE.Mesh(geometry, new THREE.MeshLambertMaterial({ side: THREE.DoubleSide })), new THREE.AmbientLight(0xffffff, 2));
      const camera = new THREE.PerspectiveCamera(ROOM.orbit.fovY, 1, 0.5, 40);
      camera.position.fromArray(orbitEye(ROOM.orbit));
      camera.lookAt(...ROOM.orbit.target);
      camera.updateMatrixWorld();
      const gl = renderer.getContext();
      // The obscurance itself (display 'ao') at the corner and on the open floor.
      const read = () => ['corner', 'openFloor'].map((name) => {
        const p = new THREE.Vector3(...ROOM.probes[name]).project(camera);
        const pixel = new Uint8Array(4);
        gl.readPixels(Math.floor((p.x * 0.5 + 0.5) * 128), Math.floor((p.y * 0.5 + 0.5) * 128), 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel);
        return pixel[0] / 255;
      });
      const three = new ThreeComposer(renderer);
      const pass = new AlchemyAOPass(scene, camera, 128, 128);
      pass.configuration.displayMode = 'ao';
      three.addPass(pass);
      three.render();
      const threeProbes = read();
      pass.dispose();
      const pmndrs = new EffectComposer(renderer);
      const post = new AlchemyAOPostPass(scene, camera, 128, 128);
      post.configuration.displayMode = 'ao';
      pmndrs.addPass(post);
      pmndrs.render();
      window.result = { three: threeProbes, pmndrs: read(), error: gl.getError() };`,
    );
    expect(result.error).toBe(0);
    for (const [corner, floor] of [result.three, result.pmndrs] as [number, number][]) {
      expect(floor, JSON.stringify(result)).toBeGreaterThan(0.9);
      expect(corner, JSON.stringify(result)).toBeLessThan(floor - 0.15);
    }
  }, 300_000);
});

describe('the published types', () => {
  it("compile as users compile them: strict, no skipLibCheck, moduleResolution bundler and node16, every entry, and the README's N8AO diff as it reads", () => {
    const app = createApp('typed', { three: THREE_VERSION, postprocessing: POSTPROCESSING_VERSION, '@types/three': devVersion('@types/three'), 'three-mesh-bvh': devVersion('three-mesh-bvh') });
    // The diff's new side (its + and unchanged lines), in an app that has a scene, a camera and a composer.
    const diff = /```diff\n([\s\S]*?)```/.exec(readFileSync(join(repoRoot, 'README.md'), 'utf8'))![1]!;
    const ours = diff.split('\n').filter((l) => l[0] === '+' || l[0] === ' ').map((l) => l.slice(1));
    writeFileSync(
      join(app, 'readme.ts'),
      `import * as THREE from 'three';
      import type { EffectComposer } from 'three/addons/postprocessing/EffectComposer.js';
      ${ours.filter((l) => l.startsWith('import ')).join('\n')}
      declare const scene: THREE.Scene, camera: THREE.PerspectiveCamera, width: number, height: number, composer: EffectComposer;
      export function fromN8AO() {
        ${ours.filter((l) => !l.startsWith('import ')).join('\n')}
      }
      `,
    );
    writeFileSync(
      join(app, 'main.ts'),
      `import { createAOOnly, createPipeline, defaultParams, ContextLostError, type Params } from 'alchemy-ao';
      import { loadObj, buildRoom, orbitCamera, type LoadOptions } from 'alchemy-ao/scene';
      import { createTargets } from 'alchemy-ao/internals';
      import { AlchemyAOPass } from 'alchemy-ao/three';
      import { AlchemyAOPostPass } from 'alchemy-ao/three/postprocessing';
      import { createRayScene, objectGeometry, packBvh, rayTracing, type RayScene } from 'alchemy-ao/raytraced';
      const params: Params = defaultParams();
      const options: LoadOptions = { references: 'folder' };
      const rays: RayScene | undefined = undefined;
      export const all = [createAOOnly, createPipeline, ContextLostError, params, options, loadObj, buildRoom, orbitCamera, createTargets, AlchemyAOPass, AlchemyAOPostPass, createRayScene, objectGeometry, packBvh, rayTracing, rays];
      `,
    );
    const tsc = join(repoRoot, 'node_modules/typescript/bin/tsc');
    for (const [module, moduleResolution] of [['esnext', 'bundler'], ['node16', 'node16']] as const) {
      writeFileSync(join(app, 'tsconfig.json'), JSON.stringify({ compilerOptions: { strict: true, skipLibCheck: false, noEmit: true, target: 'ES2022', lib: ['ES2022', 'DOM'], module, moduleResolution, types: [] }, files: ['main.ts', 'readme.ts'] }));
      let output = '';
      try {
        execFileSync(process.execPath, [tsc, '-p', join(app, 'tsconfig.json')], { cwd: app, encoding: 'utf8', stdio: 'pipe' });
      } catch (error) {
        output = `${(error as { stdout?: string }).stdout ?? ''}${(error as { stderr?: string }).stderr ?? ''}`;
      }
      expect(output, moduleResolution).toBe('');
    }
  }, 300_000);
});

/** The versions the three.js app installs: the ones this repository develops against. */
const devVersion = (name: string) => (JSON.parse(readFileSync(join(repoRoot, 'node_modules', name, 'package.json'), 'utf8')) as { version: string }).version;
const THREE_VERSION = devVersion('three');
const POSTPROCESSING_VERSION = devVersion('postprocessing');

/** A fresh npm project in the work folder with the packed tarball and `dependencies` installed. */
function createApp(name: string, dependencies: Record<string, string>): string {
  const app = join(work, name);
  mkdirSync(app);
  writeFileSync(join(app, 'package.json'), JSON.stringify({ name: 'consumer', private: true, type: 'module', dependencies: { 'alchemy-ao': `file:${tarball}`, ...dependencies } }));
  // A timeout of its own: a synchronous child blocks the event loop, so the test's would never fire
  // (an install stalled on npm's cache lock once held the whole suite).
  execFileSync('npm', ['install', '--no-audit', '--no-fund', '--prefer-offline', '--ignore-scripts'], { cwd: app, stdio: 'pipe', timeout: 240_000 });
  return app;
}

/** Bundles `main` (a module that sets window.result) with Vite in `app`, serves the bundle, and returns what it set; fails on any page error. */
async function runApp<T>(app: string, main: string): Promise<T> {
  writeFileSync(join(app, 'index.html'), '<!doctype html><link rel="icon" href="data:,"><canvas id="c" width="128" height="128"></canvas><script type="module" src="./main.js"></script>');
  writeFileSync(join(app, 'main.js'), main);
  await build({ root: app, configFile: false, logLevel: 'error', build: { outDir: join(app, 'dist') } });
  const server = await serveFolder(join(app, 'dist'));
  const { page, problems } = await openPage(session.browser, `${server.url}/`, { width: 128, height: 128 });
  try {
    await page.waitForFunction(() => 'result' in window, { timeout: 0 });
    const result = await page.evaluate(() => (window as unknown as { result: T }).result);
    expect(problems.errors, JSON.stringify(problems.errors)).toEqual([]);
    return result as T;
  } finally {
    await page.close();
    await server.close();
  }
}
