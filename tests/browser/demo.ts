/**
 * What the browser tests share: connecting to the browser the global setup launched, opening the
 * demo, and reading AO values out of the buffers it returns.
 */
import puppeteer, { type Browser, type Page } from 'puppeteer';
import { inject } from 'vitest';
import { openDemo, type DemoPage, type FloatImage } from '../../tools/demo-page.js';

export async function connect(): Promise<Browser> {
  return puppeteer.connect({ browserWSEndpoint: inject('wsEndpoint'), protocolTimeout: 600_000 });
}

export function open(
  browser: Browser,
  query: Record<string, string | number> = {},
  size = { width: 256, height: 256 },
  beforeLoad?: (page: Page) => Promise<void>,
): Promise<DemoPage> {
  return openDemo(browser, inject('baseUrl'), query, size, beforeLoad);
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
