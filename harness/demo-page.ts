/**
 * Driving the demo page headless: open it in test mode, wait until it is ready, and read its
 * canvas and pipeline targets back as typed arrays. Shared by the browser tests, the study and
 * the bench (through harness/browser.ts).
 */
import type { Browser, Page } from 'puppeteer';
import { openPage, type PageProblems } from './browser.js';
import { flipRows, type Image } from './png.js';

export type { Image } from './png.js';

export interface FloatImage {
  width: number;
  height: number;
  /** 4 floats per pixel, rows bottom-up (GL order). */
  data: Float32Array;
}

export interface DemoPage {
  page: Page;
  problems: PageProblems;
  /** Calls a window.alchemyTest method in the page. */
  call<T = unknown>(method: string, ...args: unknown[]): Promise<T>;
  canvas(): Promise<Image>;
  target(name: string): Promise<FloatImage>;
  /** Renders and reads the obscurance the frame shades with, whichever target holds it. */
  obscurance(): Promise<FloatImage>;
  close(): Promise<void>;
}

/** A float buffer the test API sent back (base64 of 4 floats per pixel). */
async function floats(answer: Promise<unknown>): Promise<FloatImage> {
  const { width, height, data } = (await answer) as { width: number; height: number; data: string };
  const bytes = decode(data);
  return { width, height, data: new Float32Array(bytes.buffer, bytes.byteOffset, bytes.byteLength / 4) };
}

function decode(base64: string): Buffer {
  return Buffer.from(base64, 'base64');
}

/**
 * Opens `${baseUrl}/?test&...query` and waits for the demo to report ready (its first frames
 * rendered). Throws with the page's own errors if it reports any instead.
 */
export async function openDemo(
  browser: Browser,
  baseUrl: string,
  query: Record<string, string | number> = {},
  size = { width: 256, height: 256 },
  beforeLoad?: (page: Page) => Promise<void>,
): Promise<DemoPage> {
  const search = new URLSearchParams({ test: '', w: String(size.width), h: String(size.height), ...Object.fromEntries(Object.entries(query).map(([k, v]) => [k, String(v)])) });
  const { page, problems } = await openPage(browser, `${baseUrl}/?${search.toString()}`, size, beforeLoad);
  try {
    await page.waitForFunction(
      () => (window as unknown as { alchemyReady?: boolean }).alchemyReady === true || document.querySelector('#messages .error') !== null,
      // No limit of its own: the test's timeout guards a hang, and a loaded machine is only slower.
      { timeout: 0, polling: 100 },
    );
  } catch (error) {
    await page.close();
    throw new Error(`demo did not become ready: ${(error as Error).message}\n${problems.errors.join('\n')}`);
  }
  const ready = await page.evaluate(() => (window as unknown as { alchemyReady?: boolean }).alchemyReady === true);
  if (!ready) {
    const text = await page.evaluate(() => document.getElementById('messages')?.textContent ?? '');
    await page.close();
    throw new Error(`demo reported an error before it was ready: ${text}\n${problems.errors.join('\n')}`);
  }
  const call = <T>(method: string, ...args: unknown[]) =>
    page.evaluate(
      (m, a) => (window as unknown as { alchemyTest: Record<string, (...x: unknown[]) => unknown> }).alchemyTest[m]!(...a),
      method,
      args,
    ) as Promise<T>;
  return {
    page,
    problems,
    call,
    async canvas() {
      const { width, height, data } = await call<{ width: number; height: number; data: string }>('renderAndReadCanvas');
      return { width, height, data: flipRows(new Uint8Array(decode(data)), width, height) };
    },
    target: (name) => floats(call('renderAndReadTarget', name)),
    obscurance: () => floats(call('renderAndReadObscurance')),
    close: () => page.close(),
  };
}
