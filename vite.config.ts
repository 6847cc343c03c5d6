/**
 * One config for the three things Vite does here:
 * - `vite` / `vite build`: the demo (index.html -> demo/main.ts), built to dist-demo/;
 * - `vite build --mode lib`: the library (src/index.ts, and the three.js entries) as ESM in dist/, dependencies external;
 * - vitest: two projects, `unit` (Node, no GPU) and `browser` (puppeteer + SwiftShader).
 */
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import type { Plugin } from 'vite';
import { defineConfig } from 'vitest/config';

// The library's runtime dependencies stay external in its build: package.json says which.
const manifest = JSON.parse(readFileSync(new URL('./package.json', import.meta.url), 'utf8')) as { dependencies: Record<string, string>; peerDependencies: Record<string, string> };
const dependencies = Object.keys(manifest.dependencies);
// So do the optional peers (three, postprocessing: the app's own copies) and the package itself,
// which the three.js entries import by name so that they share the app's one copy of the core.
const external = [...dependencies, ...Object.keys(manifest.peerDependencies), 'alchemy-ao'];
// Pre-bundled for the dev server: the demo's panel, and what the workers import by a subpath
// (the glTF worker's meshopt decoder): found only when a worker first starts, such an import
// would make the dev server re-optimise and answer the page's next request with a 504.
const demoOnly = ['lil-gui', 'meshoptimizer/decoder'];
// Pre-bundled for the dev server only: the examples' three.js is a dev dependency, never a package one.
const devOnly = ['three-mesh-bvh', 'twgl.js', 'react', 'react-dom', '@react-three/fiber', '@react-three/postprocessing', 'three', 'n8ao', 'postprocessing', 'three/addons/postprocessing/Pass.js', 'three/examples/jsm/postprocessing/Pass.js', 'three/examples/jsm/postprocessing/EffectComposer.js', 'three/examples/jsm/postprocessing/RenderPass.js', 'three/examples/jsm/postprocessing/GTAOPass.js', 'three/examples/jsm/postprocessing/SAOPass.js', 'three/examples/jsm/postprocessing/SSAOPass.js', 'three/examples/jsm/postprocessing/OutputPass.js'];

/** The package's entry points by the names an app imports them with (exact names: 'alchemy-ao' must not swallow 'alchemy-ao/three'). */
export const ENTRIES = { 'alchemy-ao': 'src/index.ts', 'alchemy-ao/scene': 'src/scene/index.ts', 'alchemy-ao/internals': 'src/internals.ts', 'alchemy-ao/three': 'src/three/index.ts', 'alchemy-ao/three/postprocessing': 'src/three/postprocessing.ts', 'alchemy-ao/three/react': 'src/three/react.ts', 'alchemy-ao/raytraced': 'src/techniques/raytraced/index.ts', 'alchemy-ao/raytraced/worker': 'src/techniques/raytraced/worker.ts' } as const;
const PACKAGE_ALIASES = Object.entries(ENTRIES).map(([name, path]) => ({ find: new RegExp(`^${name.replace(/\//g, '\\/')}$`), replacement: fileURLToPath(new URL(`./${path}`, import.meta.url)) }));

/**
 * In the library build, shader text ships without its comments and indentation: the annotated
 * sources ship beside it in shaders/, and users' bundles should not pay for the prose.
 * #version stays on line 1; every line that carries code is kept as it is.
 */
export function stripGlslComments(source: string): string {
  return source
    .replace(/\/\*[\s\S]*?\*\//g, '')
    .split('\n')
    .map((line) => line.replace(/\/\/.*$/, '').trim())
    .filter((line) => line !== '')
    .join('\n');
}

const glslForLibrary: Plugin = {
  name: 'alchemy-ao:glsl-strip-comments',
  enforce: 'pre',
  load(id) {
    if (!/\.glsl\?raw$/.test(id)) return null;
    return `export default ${JSON.stringify(stripGlslComments(readFileSync(id.replace(/\?raw$/, ''), 'utf8')))};`;
  },
};

export default defineConfig(({ mode }) => ({
  base: './',
  // Where the dev server keeps its pre-bundled dependencies: ALCHEMY_VITE_CACHE gives a run its
  // own (a long study beside a test run in another checkout that shares node_modules).
  ...(process.env.ALCHEMY_VITE_CACHE ? { cacheDir: process.env.ALCHEMY_VITE_CACHE } : {}),
  plugins: mode === 'lib' || mode === 'render-page' ? [glslForLibrary] : [],
  // `vite build --mode render-page`: the page the command-line renderer drives, into dist/cli/render.
  ...(mode === 'render-page' ? { root: fileURLToPath(new URL('./cli/page', import.meta.url)) } : {}),
  // Examples import the package by its name, as an app would; in this repo that is the source.
  resolve: mode === 'lib' ? {} : { alias: PACKAGE_ALIASES },
  // No SPA fallback: a missing model must be a 404, not index.html parsed as OBJ.
  appType: 'mpa',
  // Pre-bundle the CommonJS/UMD dependencies up front, so the first page load never triggers a
  // dependency re-optimisation and reload in the middle of a browser test.
  optimizeDeps: { include: [...dependencies, ...demoOnly, ...devOnly] },
  build:
    mode === 'lib'
      ? {
          outDir: 'dist',
          emptyOutDir: false,
          // The demo's models are not part of the package.
          copyPublicDir: false,
          sourcemap: true,
          lib: { entry: { index: ENTRIES['alchemy-ao'], scene: ENTRIES['alchemy-ao/scene'], internals: ENTRIES['alchemy-ao/internals'], three: ENTRIES['alchemy-ao/three'], 'three-postprocessing': ENTRIES['alchemy-ao/three/postprocessing'], 'three-react': ENTRIES['alchemy-ao/three/react'], raytraced: ENTRIES['alchemy-ao/raytraced'], 'raytraced-worker': ENTRIES['alchemy-ao/raytraced/worker'] }, formats: ['es'], fileName: (_format, name) => `${name}.js` },
          // Chunks without a hash, named for what they hold. dist/ is not emptied here (the CLI's
          // build lands there too): `npm run build:lib` clears all of it but dist/cli first, so a
          // chunk an earlier build named otherwise never ships beside the new one.
          rollupOptions: { external: (id: string) => external.some((d) => id === d || id.startsWith(`${d}/`)), output: { chunkFileNames: '[name]-shared.js' } },
        }
      : mode === 'render-page'
        ? { outDir: fileURLToPath(new URL('./dist/cli/render', import.meta.url)), emptyOutDir: true }
        : // The demo links to the three.js example, so it is built beside it.
          { outDir: 'dist-demo', sourcemap: true, rollupOptions: { input: { main: fileURLToPath(new URL('./index.html', import.meta.url)), three: fileURLToPath(new URL('./examples/three/index.html', import.meta.url)) } } },
  test: {
    projects: [
      {
        extends: true,
        test: { name: 'unit', include: ['tests/unit/**/*.test.ts'], environment: 'node' },
      },
      {
        extends: true,
        test: {
          name: 'browser',
          include: ['tests/browser/**/*.test.ts'],
          environment: 'node',
          globalSetup: ['tests/browser/setup.ts'],
          // SwiftShader renders on the CPU: one page at a time, generous timeouts.
          fileParallelism: false,
          testTimeout: 180_000,
          hookTimeout: 300_000,
        },
      },
    ],
  },
}));
