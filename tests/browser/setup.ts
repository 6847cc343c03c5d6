/**
 * Global setup of the browser project: one Vite server and one Chromium for every browser test
 * file. Test files connect to the browser over its WebSocket endpoint.
 */
import type { TestProject } from 'vitest/node';
import { launchBrowser, startDemoServer, type DemoServer, type LaunchedBrowser } from '../../harness/browser.js';
import { sharedModelsDir } from '../../harness/paths.js';

declare module 'vitest' {
  export interface ProvidedContext {
    baseUrl: string;
    wsEndpoint: string;
    sharedModels: string;
  }
}

let server: DemoServer | undefined;
let browser: LaunchedBrowser | undefined;

export async function setup(project: TestProject) {
  const shared = sharedModelsDir();
  server = await startDemoServer(shared ? [shared] : []);
  browser = await launchBrowser();
  project.provide('baseUrl', server.url);
  project.provide('wsEndpoint', browser.browser.wsEndpoint());
  project.provide('sharedModels', shared ?? '');
}

export async function teardown() {
  await browser?.close();
  await server?.close();
}
