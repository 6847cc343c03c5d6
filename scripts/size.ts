/**
 * The package's size as a user's bundle pays for it: each JavaScript file of dist/, minified
 * (esbuild) and gzipped. `npm run size` prints it; tests/browser/pack.test.ts holds it to BUDGET.
 * Dependencies (package.json "dependencies") are not counted: they stay
 * external in dist/index.js (the parse worker bundles webgl-obj-loader, and is counted).
 */
import { readdirSync, readFileSync, statSync } from 'node:fs';
import { join, relative } from 'node:path';
import { fileURLToPath } from 'node:url';
import { gzipSync } from 'node:zlib';
import { transform } from 'esbuild';
import { repoRoot } from '../harness/paths.js';

/**
 * Minified + gzip bytes allowed for each part of dist/: the core (dist/index.js and the chunks it
 * shares with the other entries: the estimators and their shaders, temporal accumulation, the
 * schema), the scene entry (OBJ, MTL, PLY and glTF loading, the built-in scenes, orbit cameras)
 * beyond the core, its OBJ/PLY parse worker (webgl-obj-loader and both parsers), its glTF worker
 * (glTF-Transform with the meshopt decoder: fetched only by a page that loads a glTF), and the
 * three.js entries together (the pre-pass and composite, both composers' passes and the react
 * component, the configuration and its checks, and the scene-graph test that tells a still view).
 * Each counts what its entry loads (staticClosure), not every file.
 * The core's file holds everything it exports, the settings' prose (PARAM_DOCS) and all four
 * estimators, the slice estimators' depth MIP chain and the bitmask's refinement of a still view
 * included; an app's bundler keeps only what the app imports (APP_BUDGET). The ray tracer's entry
 * (its BVH's build and upload, its pass and shader, and GTAO's variant for the objects outside its
 * BVH, which it compiles from GTAO's shader with its own chunk in place of gtao_occluders) is
 * counted beyond the core: an app without it carries only the technique's name, its two settings,
 * the frame's setRayScene, the G-buffer's mark on untraced objects and the running mean of a still
 * view in the temporal shader. The core's files sum to more than that adds:
 * the modules it shares with the ray tracer's entry are a chunk of their own, and each file is
 * gzipped alone. The checks that refuse careless calls by name (estimators that are not, a mesh
 * whose indices run past it, a NaN camera, a GpuScene of another context) cost about half a KiB more.
 */
export const BUDGET = { index: 42 * 1024, scene: 14 * 1024, worker: 26 * 1024, gltfWorker: 80 * 1024, three: 11 * 1024, raytraced: 6 * 1024 } as const;

/**
 * The files an entry of dist/ loads before it runs: itself and the chunks it imports statically,
 * transitively (a dynamic import() is loaded only when called: the scene entry's main-thread
 * parsers, for a page without workers).
 */
export function staticClosure(dist: string, entries: readonly string[]): Set<string> {
  const out = new Set<string>();
  const visit = (file: string) => {
    if (out.has(file)) return;
    out.add(file);
    const source = readFileSync(join(dist, file), 'utf8');
    for (const m of source.matchAll(/(?:from|import)\s*"\.\/([\w.-]+\.js)"/g)) visit(m[1]!);
  };
  entries.forEach(visit);
  return out;
}

/**
 * What an app's own bundle grows by, minified and gzipped by its bundler (Vite), in a fresh project
 * that installed the packed tarball: AlchemyAOPass over three alone, createAOOnly in a plain
 * WebGL2 app, and createAOOnlyWith given GTAO's estimator alone there. The first is N8AO's habit
 * to beat (it adds about 100 KiB). `raytraced` is what alchemy-ao/raytraced adds to createAOOnly
 * in a plain WebGL2 app: its own code and the three-mesh-bvh and three it builds the BVH with (a
 * three.js app has three already). The three.js app's went from 33 to 34 KiB with GTAO's slabs,
 * the default technique's thickness model: the pass itself did not grow.
 */
export const APP_BUDGET = { three: 34 * 1024, aoOnly: 27 * 1024, aoOnlyWith: 21 * 1024, raytraced: 56 * 1024 } as const;

/**
 * Bundles `main` with Vite in `app` (a folder with node_modules) and answers the JavaScript it
 * emitted: the files, their gzip bytes together, and the bundler's warnings.
 */
export async function bundleCost(app: string, main: string): Promise<{ gzip: number; files: string[]; warnings: string[]; code: string }> {
  const { build } = await import('vite');
  const { mkdirSync, writeFileSync, rmSync } = await import('node:fs');
  const root = join(app, `bundle-${Math.random().toString(36).slice(2)}`);
  mkdirSync(root);
  writeFileSync(join(root, 'index.html'), '<!doctype html><script type="module" src="./main.js"></script>');
  writeFileSync(join(root, 'main.js'), main);
  const warnings: string[] = [];
  const note = (message: string) => void warnings.push(message);
  try {
    await build({
      root,
      configFile: false,
      logLevel: 'warn',
      customLogger: { info() {}, warn: note, warnOnce: note, error: note, clearScreen() {}, hasWarned: false, hasErrorLogged: () => false },
      build: { outDir: join(root, 'dist'), rollupOptions: { onwarn: (warning) => note(String(warning.message ?? warning)) } },
    });
    const emitted = files(join(root, 'dist'));
    return { gzip: emitted.reduce((n, f) => n + gzipSync(readFileSync(f)).length, 0), files: emitted.map((f) => relative(root, f)), warnings, code: emitted.map((f) => readFileSync(f, 'utf8')).join('\n') };
  } finally {
    rmSync(root, { recursive: true, force: true });
  }
}

function files(dir: string): string[] {
  return readdirSync(dir).flatMap((name) => {
    const path = join(dir, name);
    return statSync(path).isDirectory() ? files(path) : path.endsWith('.js') ? [path] : [];
  });
}

export async function measure(dist = join(repoRoot, 'dist')): Promise<{ file: string; raw: number; minGzip: number }[]> {
  return Promise.all(
    files(dist).map(async (path) => {
      const source = readFileSync(path, 'utf8');
      const { code } = await transform(source, { minify: true, format: 'esm', target: 'es2022', legalComments: 'none' });
      return { file: relative(dist, path), raw: source.length, minGzip: gzipSync(code, { level: 9 }).length };
    }),
  );
}

if (process.argv[1] === fileURLToPath(import.meta.url)) {
  for (const { file, raw, minGzip } of await measure()) console.log(`${file}: ${(raw / 1024).toFixed(1)} KiB raw, ${(minGzip / 1024).toFixed(1)} KiB minified + gzip`);
}
