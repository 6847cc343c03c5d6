/**
 * Launching the headless browser and the dev server: it starts the demo's Vite server and a headless
 * Chromium on SwiftShader, and opens pages that fail on any page error.
 *
 * Browser tests, the study and the bench all render through this module, so the flags that
 * make WebGL2 work headless (and keep Chromium quiet on a closed network) live in one place.
 */
import { mkdtempSync, realpathSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import puppeteer, { type Browser, type Page } from 'puppeteer';
import { createServer, type Plugin, type ViteDevServer } from 'vite';

import { chromeFlags, findChrome } from './chrome.js';
import { repoRoot } from './paths.js';
import { serveFile } from './static-server.js';
export { repoRoot };

export { chromeFlags };

export interface LaunchedBrowser {
  browser: Browser;
  close(): Promise<void>;
}

/** The browser puppeteer downloaded for itself, when it did (not with PUPPETEER_SKIP_DOWNLOAD). */
function puppeteersOwnChrome(): string | undefined {
  try {
    return puppeteer.executablePath();
  } catch {
    return undefined;
  }
}

/** Launches Chromium with a fresh profile that is removed again on close. */
export async function launchBrowser(): Promise<LaunchedBrowser> {
  const userDataDir = mkdtempSync(join(tmpdir(), 'alchemy-ao-chrome-'));
  const browser = await puppeteer.launch({
    executablePath: findChrome(undefined, puppeteersOwnChrome()),
    headless: true,
    args: [...chromeFlags, `--user-data-dir=${userDataDir}`],
    protocolTimeout: 600_000,
  });
  return {
    browser,
    async close() {
      await browser.close();
      rmSync(userDataDir, { recursive: true, force: true });
    },
  };
}

export interface DemoServer {
  url: string;
  close(): Promise<void>;
}

/**
 * Serves the demo with Vite on a free loopback port. `fsAllow` adds folders the page may fetch
 * through `/@fs/` (the shared test models live beside the checkout, not in it).
 */
export async function startDemoServer(fsAllow: string[] = [], options: { alias?: { find: RegExp; replacement: string }[]; mount?: { path: string; folder: string } } = {}): Promise<DemoServer> {
  const mount = options.mount;
  const server: ViteDevServer = await createServer({
    root: repoRoot,
    configFile: join(repoRoot, 'vite.config.ts'),
    logLevel: 'error',
    // Extra aliases go before the config's own (the first that matches wins): the three.js
    // pass's test serves the same page on another three this way.
    ...(options.alias ? { resolve: { alias: options.alias } } : {}),
    server: { host: '127.0.0.1', port: 0, strictPort: false, hmr: false, fs: { allow: [repoRoot, ...fsAllow] } },
    optimizeDeps: { noDiscovery: true, include: [] },
    // A built folder served as it is under `mount.path`, ahead of Vite's own handlers.
    ...(mount ? { plugins: [mountFolder(mount.path, realpathSync(mount.folder))] } : {}),
  });
  await server.listen();
  const address = server.httpServer?.address();
  if (!address || typeof address === 'string') throw new Error('harness: Vite did not report a port');
  return { url: `http://127.0.0.1:${address.port}`, close: () => server.close() };
}

/** A dev-server plugin that answers every request under `path` with the file it names in `root`. */
function mountFolder(path: string, root: string): Plugin {
  return {
    name: 'alchemy-ao:mount-folder',
    configureServer(server) {
      server.middlewares.use(path, (req, res) => serveFile(root, new URL(req.url ?? '/', 'http://x').pathname, res));
    },
  };
}

/** What went wrong on a page: uncaught errors, console errors, failed requests. */
export interface PageProblems {
  errors: string[];
}

/**
 * Opens a page that records every page error and console error. Tests assert the list is
 * empty, so a GL error or a shader that fails to compile is a failed test, never a silent one.
 */
export async function openPage(
  browser: Browser,
  url: string,
  size = { width: 256, height: 256 },
  beforeLoad?: (page: Page) => Promise<void>,
): Promise<{ page: Page; problems: PageProblems }> {
  const page = await browser.newPage();
  await beforeLoad?.(page);
  await page.setViewport({ ...size, deviceScaleFactor: 1 });
  const problems: PageProblems = { errors: [] };
  page.on('pageerror', (error) => problems.errors.push(`pageerror: ${String(error)}`));
  page.on('console', (message) => {
    if (message.type() === 'error') problems.errors.push(`console.error: ${message.text()}`);
  });
  page.on('requestfailed', (request) => problems.errors.push(`requestfailed: ${request.url()}`));
  await page.goto(url, { waitUntil: 'load', timeout: 300_000 });
  return { page, problems };
}

/**
 * Page errors less the one a shared scene causes by design: Sibenik's OBJ names an MTL that does
 * not exist (untitled.mtl); the loader falls back to sibenik.mtl with a warning, and the browser
 * logs the 404 on the way.
 */
export function withoutKnownSceneNoise(errors: readonly string[]): string[] {
  // The console's 404 line does not name its URL: drop one such line per untitled.mtl request
  // that failed, and no more, so any other 404 still fails the caller.
  let excused = errors.filter((e) => /^requestfailed: .*\/untitled\.mtl$/.test(e)).length;
  return errors.filter((e) => {
    if (/^requestfailed: .*\/untitled\.mtl$/.test(e)) return false;
    if (excused > 0 && /status of 404/.test(e)) {
      excused--;
      return false;
    }
    return true;
  });
}
