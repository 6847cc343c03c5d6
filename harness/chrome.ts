/**
 * Headless Chromium for WebGL2: the flags that make it render on SwiftShader (or the GPU it
 * finds) without background traffic, and where to find a Chrome. Shared by the command-line
 * renderer and the headless harness (harness/browser.ts), so they live in one place.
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
 * then the usual install places, then `bundled` (the browser puppeteer downloaded, where the
 * caller has puppeteer and it did). `puppeteer` (from any of those) means puppeteer's own
 * browser (undefined executable path).
 * @throws Error naming every place it looked, when there is no Chrome at all.
 */
export function findChrome(explicit?: string, bundled?: string, candidates: readonly string[] = CANDIDATES): string | undefined {
  const named = explicit ?? process.env.ALCHEMY_CHROME ?? process.env.PUPPETEER_EXECUTABLE_PATH ?? process.env.CHROME_PATH;
  if (named === 'puppeteer') return undefined;
  if (named) return named;
  const found = candidates.find((path) => existsSync(path)) ?? (bundled && existsSync(bundled) ? bundled : undefined);
  if (!found) throw new Error(`no Chrome found (looked in ${[...candidates, bundled ?? "puppeteer's own download (none)"].join(', ')}); install one, pass --chrome PATH or set ALCHEMY_CHROME`);
  return found;
}
