/**
 * The package as npm delivers it: `npm pack` gives an ESM package with types, an exports map,
 * sideEffects false and no test or demo files; installed into a fresh project and bundled there
 * with Vite, it renders AO in headless Chromium; and it stays within its size budget.
 */
import { execFileSync } from 'node:child_process';
import { mkdtempSync, mkdirSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { createServer } from 'node:http';
import { tmpdir } from 'node:os';
import { extname, join } from 'node:path';
import { build } from 'vite';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { BUDGET, measure } from '../../scripts/size.js';
import { openPage } from '../../harness/browser.js';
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
    expect(files).toContain('dist/index.js');
    expect(files).toContain('dist/index.d.ts');
    expect(files.some((f) => /^dist\/assets\/parse-worker-.*\.js$/.test(f))).toBe(true);
    for (const f of files) expect(f, f).not.toMatch(/^(tests|demo|examples|tools|scripts|public|\.ci)\//);
    expect(files).not.toContain('index.html');
  });

  it('declares as runtime dependencies exactly the packages dist/ imports (no GUI, nothing only the demo uses)', () => {
    const manifest = JSON.parse(readFileSync(join(repoRoot, 'package.json'), 'utf8')) as { dependencies: Record<string, string> };
    const bundled = files.filter((f) => /^dist\/.*\.js$/.test(f) && !f.startsWith('dist/cli/'));
    const imported = new Set<string>();
    for (const file of bundled) {
      const text = readFileSync(join(repoRoot, file), 'utf8');
      for (const m of text.matchAll(/(?:\bfrom\s*|\bimport\s*\(?\s*)["']([^"'./][^"']*)["']/g)) imported.add(m[1]!.startsWith('@') ? m[1]!.split('/').slice(0, 2).join('/') : m[1]!.split('/')[0]!);
    }
    expect(imported.size).toBeGreaterThan(0);
    expect([...imported].sort()).toEqual(Object.keys(manifest.dependencies).sort());
    expect(manifest.dependencies).not.toHaveProperty('lil-gui');
  });

  it(`stays within its size budget (minified + gzip: index ${BUDGET.index / 1024} KiB, worker ${BUDGET.worker / 1024} KiB)`, async () => {
    const sizes = await measure();
    const index = sizes.find((s) => s.file === 'index.js')!;
    const worker = sizes.find((s) => s.file.startsWith('assets/parse-worker'))!;
    expect(index.minGzip, JSON.stringify(sizes)).toBeLessThanOrEqual(BUDGET.index);
    expect(worker.minGzip, JSON.stringify(sizes)).toBeLessThanOrEqual(BUDGET.worker);
  });

  it('installs into a fresh project, bundles with Vite there, and renders AO in Chromium', async () => {
    const app = join(work, 'app');
    mkdirSync(app);
    writeFileSync(join(app, 'package.json'), JSON.stringify({ name: 'consumer', private: true, type: 'module', dependencies: { 'alchemy-ao': `file:${tarball}` } }));
    execFileSync('npm', ['install', '--no-audit', '--no-fund', '--prefer-offline', '--ignore-scripts'], { cwd: app, stdio: 'pipe' });
    // The command-line renderer is installed as a bin with its page beside it.
    expect(execFileSync(join(app, 'node_modules/.bin/alchemy-ao'), ['--help'], { encoding: 'utf8' })).toMatch(/^usage: alchemy-ao render/);
    expect(files).toContain('dist/cli/render/index.html');
    writeFileSync(join(app, 'index.html'), '<!doctype html><link rel="icon" href="data:,"><canvas id="c" width="128" height="128"></canvas><script type="module" src="./main.js"></script>');
    writeFileSync(
      join(app, 'main.js'),
      `import { createPipeline, createGpuScene, buildRoom, orbitCamera, ROOM, defaultParams, loadObj } from 'alchemy-ao';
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
    await build({ root: app, configFile: false, logLevel: 'error', build: { outDir: join(app, 'dist') } });
    const types: Record<string, string> = { '.html': 'text/html', '.js': 'text/javascript' };
    const server = createServer((req, res) => {
      const path = join(app, 'dist', (req.url ?? '/').split('?')[0] === '/' ? 'index.html' : req.url!.split('?')[0]!);
      let body: Buffer;
      try {
        body = readFileSync(path);
      } catch {
        res.writeHead(404).end();
        return;
      }
      res.writeHead(200, { 'content-type': types[extname(path)] ?? 'application/octet-stream' }).end(body);
    });
    await new Promise<void>((resolve) => server.listen(0, '127.0.0.1', resolve));
    const port = (server.address() as { port: number }).port;
    const { page, problems } = await openPage(session.browser, `http://127.0.0.1:${port}/`, { width: 128, height: 128 });
    try {
      await page.waitForFunction(() => 'result' in window, { timeout: 120_000 });
      const result = await page.evaluate(() => (window as unknown as { result: { min: number; error: number; triangles: number | string } }).result);
      expect(result.error).toBe(0);
      expect(result.min).toBeLessThan(0.7);
      expect(result.triangles).toBe(1);
      expect(problems.errors, JSON.stringify(problems.errors)).toEqual([]);
    } finally {
      await page.close();
      server.close();
    }
  }, 300_000);
});
