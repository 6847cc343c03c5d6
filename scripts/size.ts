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
 * Minified + gzip bytes allowed for dist/index.js, and for the parse worker. Both hold the PLY
 * reader (ASCII and binary) since models parse in the worker and parsePly is public; the index
 * holds three estimators (GTAO, Alchemy, Crytek) and their shaders, and temporal accumulation
 * (its pass, the G-buffer's motion vectors, the camera paths), which took it past 30 KiB. `three` is every file of the
 * three.js entries together (alchemy-ao/three, alchemy-ao/three/postprocessing and their shared
 * chunk): what a three app adds on top of the core.
 */
export const BUDGET = { index: 35 * 1024, worker: 26 * 1024, three: 8 * 1024 } as const;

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
