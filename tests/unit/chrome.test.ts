/** Finding a Chrome: the system's first, puppeteer's own download where there is none, a clear error where neither is. */
import { mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { afterEach, beforeEach, describe, expect, it } from 'vitest';
import { findChrome } from '../../harness/chrome.js';

describe('findChrome', () => {
  const saved = { ...process.env };
  let dir: string;
  beforeEach(() => {
    for (const name of ['ALCHEMY_CHROME', 'PUPPETEER_EXECUTABLE_PATH', 'CHROME_PATH']) delete process.env[name];
    dir = mkdtempSync(join(tmpdir(), 'alchemy-ao-chrome-test-'));
  });
  afterEach(() => {
    process.env = { ...saved };
    rmSync(dir, { recursive: true, force: true });
  });
  it('takes a system Chrome first, then the one puppeteer downloaded', () => {
    const system = join(dir, 'chromium');
    const bundled = join(dir, 'chrome-puppeteer');
    writeFileSync(system, '');
    writeFileSync(bundled, '');
    expect(findChrome(undefined, bundled, [system])).toBe(system);
    expect(findChrome(undefined, bundled, [join(dir, 'absent')])).toBe(bundled);
  });
  it('names every place it looked when there is none', () => {
    expect(() => findChrome(undefined, undefined, [join(dir, 'absent')])).toThrow(/no Chrome found \(looked in .*absent, puppeteer's own download \(none\)\)/);
  });
  it('takes an explicit path or the environment before looking, and `puppeteer` for its own browser', () => {
    process.env.ALCHEMY_CHROME = '/opt/chrome';
    expect(findChrome(undefined, undefined, [])).toBe('/opt/chrome');
    expect(findChrome('/x/chrome', undefined, [])).toBe('/x/chrome');
    process.env.ALCHEMY_CHROME = 'puppeteer';
    expect(findChrome(undefined, undefined, [])).toBeUndefined();
  });
});
