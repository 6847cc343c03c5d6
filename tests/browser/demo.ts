/**
 * What the browser tests share: connecting to the browser the global setup launched, opening the
 * demo, and reading AO values out of the buffers it returns.
 */
import puppeteer, { type Browser, type Page } from 'puppeteer';
import { afterAll, afterEach, beforeAll, expect, inject } from 'vitest';
import { openDemo, type DemoPage, type FloatImage } from '../../harness/demo-page.js';
import type { GBuffer } from '../../harness/estimators.js';

export interface BrowserSession {
  readonly browser: Browser;
  /** Opens the demo in test mode; the page is closed, and its errors asserted empty, after the test. */
  open(query?: Record<string, string | number>, size?: { width: number; height: number }, beforeLoad?: (page: Page) => Promise<void>): Promise<DemoPage>;
}

/**
 * Connects the test file to the browser the global setup launched, and installs the hooks every
 * browser test shares: each demo page a test opens fails the test on any page error, and is
 * closed after it.
 */
export function useBrowser(): BrowserSession {
  let browser: Browser | undefined;
  const opened: DemoPage[] = [];
  beforeAll(async () => {
    browser = await puppeteer.connect({ browserWSEndpoint: inject('wsEndpoint'), protocolTimeout: 600_000 });
  });
  afterAll(async () => {
    await browser?.disconnect();
  });
  afterEach(async () => {
    const pages = opened.splice(0);
    for (const demo of pages) await demo.close();
    for (const demo of pages) expect(demo.problems.errors, 'page errors').toEqual([]);
  });
  return {
    get browser() {
      if (!browser) throw new Error('useBrowser: the browser is connected in beforeAll');
      return browser;
    },
    async open(query = {}, size = { width: 256, height: 256 }, beforeLoad) {
      const demo = await openDemo(this.browser, inject('demoUrl'), query, size, beforeLoad);
      opened.push(demo);
      return demo;
    },
  };
}

/**
 * A `beforeLoad` hook for session.open: the page's WebGL2 contexts report `extension` as
 * missing (getExtension returns null), as a browser without it would.
 */
export function hideExtension(extension: string): (page: Page) => Promise<void> {
  return async (page) => {
    await page.evaluateOnNewDocument((name) => {
      const proto = WebGL2RenderingContext.prototype as unknown as { getExtension: (name: string) => unknown };
      const original = proto.getExtension;
      proto.getExtension = function (this: WebGL2RenderingContext, asked: string) {
        return asked === name ? null : original.call(this, asked);
      };
    }, extension);
  };
}

/** A float image as the test API answers it (base64 of 4 floats per pixel). */
export type FloatAnswer = { width: number; height: number; data: string };

/** Decodes a test-API answer that carries floats (renderAndReadPipelineObscurance, readTarget). */
export function decodeFloats({ width, height, data }: FloatAnswer): FloatImage {
  const bytes = Buffer.from(data, 'base64');
  return { width, height, data: new Float32Array(bytes.buffer, bytes.byteOffset, bytes.byteLength / 4) };
}

/** Channel 0 at GL pixel (x, y), averaged over a (2k+1)^2 window. */
export function sample(image: FloatImage, x: number, y: number, k = 1): number {
  let sum = 0;
  let n = 0;
  for (let dy = -k; dy <= k; dy++) {
    for (let dx = -k; dx <= k; dx++) {
      const px = Math.floor(x) + dx;
      const py = Math.floor(y) + dy;
      if (px < 0 || py < 0 || px >= image.width || py >= image.height) continue;
      sum += image.data[(py * image.width + px) * 4]!;
      n++;
    }
  }
  return sum / n;
}

/** Channel 0 of every pixel where `mask` (same size, e.g. the depth target) says geometry. */
export function foreground(image: FloatImage, depth: FloatImage): number[] {
  const out: number[] = [];
  for (let i = 0; i < image.width * image.height; i++) if (depth.data[i * 4]! < 0) out.push(image.data[i * 4]!);
  return out;
}

export const mean = (values: readonly number[]) => values.reduce((a, b) => a + b, 0) / values.length;
export const variance = (values: readonly number[]) => {
  const m = mean(values);
  return values.reduce((a, b) => a + (b - m) * (b - m), 0) / values.length;
};

/**
 * The frame's G-buffer as the CPU references read it (view z, view-space normals, the viewport's
 * projection) and the raw obscurance beside it, read back from the demo's last frame.
 */
export async function readGBuffer(demo: DemoPage): Promise<{ g: GBuffer; raw: FloatImage }> {
  const depth = await demo.target('depth');
  const normal = await demo.target('normal');
  const raw = await demo.target('aoRaw');
  const { projection } = await demo.call<{ projection: number[] }>('camera');
  const g: GBuffer = {
    width: depth.width,
    height: depth.height,
    depth: Float64Array.from({ length: depth.width * depth.height }, (_, i) => depth.data[i * 4]!),
    normal: Float64Array.from({ length: depth.width * depth.height * 3 }, (_, i) => normal.data[Math.floor(i / 3) * 4 + (i % 3)]!),
    projection,
  };
  return { g, raw };
}
