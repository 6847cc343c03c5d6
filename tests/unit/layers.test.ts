/**
 * The layering, read from the imports themselves: the library imports nothing outside src/ and
 * shaders/ but its runtime dependencies; the three.js entries (src/three/) sit on the core's
 * public entry and three's packages, and the core never imports them; pages that run in a browser reach the library through its public entry only; the
 * instruments (tests/, study/, bench/, cli/) share code through harness/ and never import each
 * other; nothing but tests imports tests/. A type-only import is erased at build and counts for
 * nothing here.
 */
import { readdirSync, readFileSync, statSync } from 'node:fs';
import { dirname, join, relative, resolve } from 'node:path';
import { describe, expect, it } from 'vitest';
import { repoRoot } from '../../harness/paths.js';

interface Import {
  file: string;
  specifier: string;
  dynamic: boolean;
  /** `import type`: erased at build, so it counts only where even a type must not run back up. */
  typeOnly?: boolean;
}

const ROOTS = ['src', 'demo', 'harness', 'tests', 'study', 'bench', 'cli', 'scripts', 'examples'];

function sourceFiles(dir: string): string[] {
  return readdirSync(dir).flatMap((name) => {
    const path = join(dir, name);
    if (statSync(path).isDirectory()) return name === 'node_modules' ? [] : sourceFiles(path);
    return /\.(ts|mts|mjs)$/.test(name) ? [path] : [];
  });
}

/** Every import of a source text: static imports and re-exports (type-only ones marked), and dynamic import(). */
export function importsOf(file: string, text: string): Import[] {
  const out: Import[] = [];
  const code = text.replace(/\/\*[\s\S]*?\*\//g, '').replace(/^\s*\/\/.*$/gm, '');
  for (const m of code.matchAll(/^\s*(import|export)\s+(type\s+)?([^'";]*?\s+from\s+)?['"]([^'"]+)['"]/gm)) {
    // `import { type A, type B } from` is type-only too.
    const typeOnly = Boolean(m[2]) || Boolean(m[3] && /^\s*\{[^}]*\}\s+from\s+$/.test(m[3]) && m[3].replace(/\s+from\s+$/, '').replace(/[{}\s]/g, '').split(',').filter(Boolean).every((name) => name.startsWith('type')));
    out.push({ file, specifier: m[4]!, dynamic: false, ...(typeOnly ? { typeOnly } : {}) });
  }
  for (const m of code.matchAll(/\bimport\(\s*['"]([^'"]+)['"]\s*\)/g)) out.push({ file, specifier: m[1]!, dynamic: true });
  return out;
}

/** The top-level folder an import lands in ('pkg:name' for a package, 'alchemy-ao' for the public entry). */
function target(imp: Import): string {
  const s = imp.specifier;
  if (s === 'alchemy-ao' || s.startsWith('alchemy-ao/')) return 'alchemy-ao';
  if (!s.startsWith('.')) return `pkg:${s.startsWith('@') ? s.split('/').slice(0, 2).join('/') : s.split('/')[0]!}`;
  const path = relative(repoRoot, resolve(dirname(imp.file), s.replace(/\?raw$/, '')));
  return path.split(/[\\/]/)[0]!;
}

/** Files that run in a page: they reach the library through 'alchemy-ao' only. */
const inPage = (file: string) => /^(demo|examples|harness[\\/]in-page|cli[\\/]page)[\\/]/.test(file) || /^bench[\\/](main|peers)\.ts$/.test(file);

const packageJson = JSON.parse(readFileSync(join(repoRoot, 'package.json'), 'utf8')) as { dependencies: Record<string, string> };

/** The rule an import breaks, or undefined. `file` is relative to the repository root. */
export function violation(file: string, imp: Import): string | undefined {
  const from = file.split(/[\\/]/)[0]!;
  const to = target({ ...imp, file: join(repoRoot, file) });
  const where = `${file} imports '${imp.specifier}'`;
  // The harness is below the demo: not even the demo's types may reach into it from there.
  if (imp.typeOnly) return from === 'harness' && to === 'demo' ? `${where}: the harness imports nothing of the demo, types included (declare what it needs below both)` : undefined;
  // scripts/ generate docs and assets from the instruments' output: nothing below them imports them.
  if (to === 'scripts' && !['scripts', 'tests'].includes(from)) return `${where}: scripts/ are generators at the top; share code through harness/ instead`;
  if (from === 'src') {
    const intoThree = to === 'src' && /^src[\\/]three[\\/]/.test(relative(repoRoot, resolve(dirname(join(repoRoot, file)), imp.specifier)));
    if (/^src[\\/]three[\\/]/.test(file)) {
      // The three.js entries sit on the core's public entry, as an app does, and on three's packages.
      if (to === 'alchemy-ao' || to === 'shaders' || intoThree) return undefined;
      if (to.startsWith('pkg:') && ['three', 'postprocessing'].includes(to.slice(4))) return undefined;
      // The react-three-fiber component, alone, imports react and @react-three's packages.
      if (/^src[\\/]three[\\/]react\.ts$/.test(file) && to.startsWith('pkg:') && ['react', '@react-three/postprocessing', '@react-three/fiber'].includes(to.slice(4))) return undefined;
      return `${where}: the three.js entries import 'alchemy-ao', three, postprocessing and their own files only (and src/three/react.ts react and @react-three's)`;
    }
    if (intoThree) return `${where}: the core never imports the three.js entries`;
    // The ray tracer's entry: its BVH build alone imports three and three-mesh-bvh, and nothing
    // outside its folder imports the build, the upload or the pass (the core's bundle stays without them).
    const landing = relative(repoRoot, resolve(dirname(join(repoRoot, file)), imp.specifier.replace(/\?raw$/, '')));
    const raytraced = /^src[\\/]techniques[\\/]raytraced[\\/]/;
    if (/^src[\\/]techniques[\\/]raytraced[\\/]bvh\.ts$/.test(file) && to.startsWith('pkg:') && ['three', 'three-mesh-bvh'].includes(to.slice(4))) return undefined;
    if (!raytraced.test(file) && raytraced.test(landing) && /(bvh|scene|pass|index)\.js$/.test(landing)) return `${where}: only alchemy-ao/raytraced reaches the ray tracer's build, upload and pass`;
    if (to === 'src' || to === 'shaders') return undefined;
    if (to.startsWith('pkg:') && to.slice(4) in packageJson.dependencies) return undefined;
    return `${where}: the library imports only src/, shaders/ and its runtime dependencies`;
  }
  if (to === 'tests' && from !== 'tests') return `${where}: only tests import tests/`;
  if (inPage(file) && to === 'src') return `${where}: a page reaches the library through 'alchemy-ao', its public entry`;
  if (from === 'demo') {
    if (to === 'harness' && imp.dynamic && /harness\/in-page\/test-api\.js$/.test(imp.specifier)) return undefined;
    // The truth the page traces is the study's own: its ray tracer, points, metric and auto-tune
    // grid, which run in a page as they run in Node.
    if (to === 'harness' && /^\.\.\/harness\/(truth\/(raytrace|points)|metrics|tuning)\.js$/.test(imp.specifier)) return undefined;
    if (to === 'alchemy-ao' || to === 'demo' || to.startsWith('pkg:')) return undefined;
    return `${where}: the demo imports the package's public entry and its own files (the study's truth and metric from harness/, and the test API, dynamically, in test mode)`;
  }
  if (from === 'harness' && ['tests', 'study', 'bench', 'cli', 'scripts', 'demo'].includes(to)) return `${where}: the harness serves the instruments and imports none of them`;
  const instruments = ['tests', 'study', 'bench', 'cli'];
  if (instruments.includes(from) && instruments.includes(to) && to !== from) return `${where}: ${from}/ and ${to}/ share code through harness/, never directly`;
  return undefined;
}

const allImports = () => ROOTS.flatMap((root) => sourceFiles(join(repoRoot, root))).flatMap((path) => importsOf(path, readFileSync(path, 'utf8')));

describe('the layering', () => {
  it('holds in every source file', () => {
    const imports = allImports();
    // The reader sees the imports (a broken pattern would see none and pass everything).
    expect(imports.length).toBeGreaterThan(300);
    expect(imports.some((imp) => imp.dynamic)).toBe(true);
    expect(imports.map((imp) => violation(relative(repoRoot, imp.file), imp)).filter(Boolean)).toEqual([]);
  });

  it('would catch the library importing the demo or the harness, and instruments importing each other', () => {
    const check = (file: string, text: string) => importsOf(join(repoRoot, file), text).map((imp) => violation(file, imp)).filter(Boolean);
    expect(check('src/pipeline.ts', "import { App } from '../demo/app.js';")).toHaveLength(1);
    expect(check('src/pipeline.ts', "import { rmse } from '../harness/metrics.js';")).toHaveLength(1);
    expect(check('src/pipeline.ts', "import GUI from 'lil-gui';")).toHaveLength(1);
    expect(check('src/pipeline.ts', "import * as THREE from 'three';")).toHaveLength(1);
    expect(check('src/pipeline.ts', "import { ThreeAO } from './three/three-ao.js';")).toHaveLength(1);
    expect(check('src/three/three-ao.ts', "import { createAOOnly } from '../ao-only.js';")).toHaveLength(1);
    expect(check('src/three/three-ao.ts', "import { createAOOnly } from 'alchemy-ao';")).toHaveLength(0);
    expect(check('src/three/react.ts', "import { useMemo } from 'react';")).toHaveLength(0);
    expect(check('src/three/three-ao.ts', "import { useMemo } from 'react';")).toHaveLength(1);
    expect(check('src/pipeline.ts', "import { useMemo } from 'react';")).toHaveLength(1);
    expect(check('demo/main.ts', "import { createPipeline } from '../src/pipeline.js';")).toHaveLength(1);
    expect(check('demo/main.ts', "import { exposeTestApi } from '../harness/in-page/test-api.js';")).toHaveLength(1);
    expect(check('bench/run.ts', "import { groundTruth } from '../study/view.js';")).toHaveLength(1);
    expect(check('harness/browser.ts', "import { render } from '../cli/render.js';")).toHaveLength(1);
    // What is allowed: a type-only import, the test API loaded dynamically, a pure library module in Node.
    // The two arrows that once ran back up: the bench importing a generator, the harness the demo's type.
    expect(check('bench/run.ts', "import { ratioTable } from '../scripts/comparison.js';")).toHaveLength(1);
    expect(check('harness/in-page/test-api.ts', "import type { App } from '../../demo/app.js';")).toHaveLength(1);
    expect(check('demo/app.ts', "import type { App } from '../harness/in-page/demo-app.js';")).toHaveLength(0);
    expect(check('tests/unit/docs.test.ts', "import { generated } from '../../scripts/docs.js';")).toHaveLength(0);
    expect(check('demo/main.ts', "const m = await import('../harness/in-page/test-api.js');")).toHaveLength(0);
    expect(check('study/run.ts', "import { boundingSphere } from '../src/scene/mesh.js';")).toHaveLength(0);
  });
});
