/**
 * The demo as `npm run dev` serves it: the repository's own Vite configuration with dependency
 * discovery on and a fresh dependency cache (the other browser tests turn discovery off). The
 * room shows, then a GLB and a .gltf load: their parse worker's imports are declared to Vite
 * (optimizeDeps), so none is discovered late, which answers a 504 "Outdated Optimize Dep" and
 * reloads the page in the middle of the load.
 */
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { createServer } from 'vite';
import { describe, expect, it } from 'vitest';
import { openDemo } from '../../harness/demo-page.js';
import { repoRoot } from '../../harness/paths.js';
import { useBrowser } from './demo.js';

const session = useBrowser();

describe("npm run dev's configuration", () => {
  it('with dependency discovery on and a fresh cache, shows the room and then loads a GLB and a .gltf', async () => {
    const cacheDir = mkdtempSync(join(tmpdir(), 'alchemy-ao-vite-cache-'));
    const server = await createServer({ root: repoRoot, configFile: join(repoRoot, 'vite.config.ts'), cacheDir, logLevel: 'error', server: { host: '127.0.0.1', port: 0, hmr: false, open: false } });
    try {
      await server.listen();
      const address = server.httpServer!.address() as { port: number };
      const demo = await openDemo(session.browser, `http://127.0.0.1:${address.port}`, {}, { width: 128, height: 128 });
      try {
        expect(await demo.call('sceneLabel')).toBe('room');
        for (const file of ['boxes.glb', 'boxes.gltf']) {
          expect(await demo.call('loadUrl', `/tests/fixtures/gltf/${file}`), file).toBe(true);
          expect(await demo.call('sceneLabel'), file).toBe('boxes');
        }
        expect(demo.problems.errors).toEqual([]);
      } finally {
        await demo.close();
      }
    } finally {
      await server.close();
      rmSync(cacheDir, { recursive: true, force: true });
    }
  }, 300_000);
});
