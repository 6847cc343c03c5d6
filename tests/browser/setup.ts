/**
 * Global setup of the browser project: one Vite server and one Chromium for every browser test
 * file. Test files connect to the browser over its WebSocket endpoint.
 *
 * The demo the tests open is built once here and served from that server under /__built/: a page
 * then loads a few bundled chunks, where the dev server would answer some 160 module requests in
 * a waterfall for every page a test opens. What the built page fetches by absolute path (the
 * shared models under /@fs/, tests/fixtures/) still comes from the dev server beside it, and the
 * dev server's own path to the demo keeps its test (dev-server.test.ts).
 */
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { build } from 'vite';
import type { TestProject } from 'vitest/node';
import { launchBrowser, repoRoot, startDemoServer, type DemoServer, type LaunchedBrowser } from '../../harness/browser.js';
import { sharedModelsDir } from '../../harness/paths.js';

declare module 'vitest' {
  export interface ProvidedContext {
    /** The dev server: the repository's files, the shared models under /@fs/, the test pages. */
    baseUrl: string;
    /** Where the built demo is served (a URL without a trailing slash, as baseUrl). */
    demoUrl: string;
    wsEndpoint: string;
    sharedModels: string;
  }
}

let server: DemoServer | undefined;
let browser: LaunchedBrowser | undefined;
let built: string | undefined;

export async function setup(project: TestProject) {
  const shared = sharedModelsDir();
  built = mkdtempSync(join(tmpdir(), 'alchemy-ao-demo-'));
  await build({ root: repoRoot, configFile: join(repoRoot, 'vite.config.ts'), logLevel: 'error', build: { outDir: built, emptyOutDir: true, sourcemap: false } });
  server = await startDemoServer(shared ? [shared] : [], { mount: { path: '/__built', folder: built } });
  browser = await launchBrowser();
  project.provide('baseUrl', server.url);
  project.provide('demoUrl', `${server.url}/__built`);
  project.provide('wsEndpoint', browser.browser.wsEndpoint());
  project.provide('sharedModels', shared ?? '');
}

export async function teardown() {
  await browser?.close();
  await server?.close();
  if (built) rmSync(built, { recursive: true, force: true });
}
