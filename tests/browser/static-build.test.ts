/**
 * The demo as a static site: `npm run build:demo` writes dist-demo/, and a plain file server
 * (no Vite, no fallback) serves it as is. Built here into a folder of the test's own, opened as a
 * user opens it: the room renders (its model and the parse worker come from the build), the
 * overlay runs, the three.js example beside it loads, and no request fails.
 */
import { mkdtempSync, readdirSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { build } from 'vite';
import { afterAll, describe, expect, it } from 'vitest';
import { openPage } from '../../harness/browser.js';
import { repoRoot } from '../../harness/paths.js';
import { serveFolder } from '../../harness/static-server.js';
import { useBrowser } from './demo.js';

const session = useBrowser();
const out = mkdtempSync(join(tmpdir(), 'alchemy-ao-static-'));
afterAll(() => rmSync(out, { recursive: true, force: true }));

describe('the static build (npm run build:demo)', () => {
  it('is served as is by a plain file server: the room renders from the built files, with its worker and model, and so does the three.js example', async () => {
    await build({ root: repoRoot, configFile: join(repoRoot, 'vite.config.ts'), logLevel: 'error', build: { outDir: out, emptyOutDir: true, sourcemap: false } });
    expect(readdirSync(out)).toEqual(expect.arrayContaining(['index.html', 'assets', 'models', 'examples']));
    const server = await serveFolder(out);
    try {
      for (const [path, ready] of [['/index.html?scene=room', () => (document.getElementById('hud')?.textContent ?? '').includes(' fps')], ['/examples/three/index.html', () => 'example' in window]] as const) {
        const { page, problems } = await openPage(session.browser, `${server.url}${path}`, { width: 320, height: 240 });
        try {
          await page.waitForFunction(ready, { timeout: 0 });
          if (path.startsWith('/index.html')) {
            const label = await page.evaluate(() => document.getElementById('hud')!.textContent!.split('\n')[0]);
            expect(label).toMatch(/room/);
          }
          expect(problems.errors, path).toEqual([]);
        } finally {
          await page.close();
        }
      }
    } finally {
      await server.close();
    }
  });
});
