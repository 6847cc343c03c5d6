/**
 * Headless Chromium for WebGL2: the flags that make it render on SwiftShader (or the GPU it
 * finds) without background traffic, and where to find a Chrome. Shared by the command-line
 * renderer and the test harness (tools/harness.ts), so they live in one place.
 */
import { existsSync } from 'node:fs';

/** Flags for WebGL2 on SwiftShader, without the background traffic a closed network refuses. */
export const chromeFlags: readonly string[] = [
  '--headless=new',
  '--no-sandbox',
  '--use-angle=swiftshader',
  '--enable-unsafe-swiftshader',
  '--ignore-gpu-blocklist',
  '--disable-quic',
  '--no-first-run',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
  '--disable-default-apps',
  '--disable-extensions',
  '--mute-audio',
];

const CANDIDATES = [
  '/usr/bin/chromium',
  '/usr/bin/chromium-browser',
  '/usr/bin/google-chrome',
  '/usr/bin/google-chrome-stable',
  '/Applications/Google Chrome.app/Contents/MacOS/Google Chrome',
  'C:\\Program Files\\Google\\Chrome\\Application\\chrome.exe',
];

/**
 * The Chrome to launch: `explicit`, then ALCHEMY_CHROME, PUPPETEER_EXECUTABLE_PATH, CHROME_PATH,
 * then the usual install places. `puppeteer` (from any of those) means the browser puppeteer
 * downloads itself (undefined executable path).
 */
export function findChrome(explicit?: string): string | undefined {
  const named = explicit ?? process.env.ALCHEMY_CHROME ?? process.env.PUPPETEER_EXECUTABLE_PATH ?? process.env.CHROME_PATH;
  if (named === 'puppeteer') return undefined;
  if (named) return named;
  const found = CANDIDATES.find((path) => existsSync(path));
  if (!found) throw new Error(`no Chrome found (looked in ${CANDIDATES.join(', ')}); pass --chrome PATH or set ALCHEMY_CHROME`);
  return found;
}
