#!/usr/bin/env node
/**
 * alchemy-ao render: renders an OBJ or PLY headless with any setting of the schema, and compares the
 * result with a reference image, for screenshot regression in a user's CI.
 *
 *   alchemy-ao render scene.obj|scene.ply --out ao.png [--width 512] [--height 512]
 *       [--camera tx,ty,tz,distance,azimuth,elevation,fov] [--<setting> <value> ...]
 *       [--compare ref.png [--tolerance 0.01] [--diff diff.png]] [--chrome PATH]
 *
 * Exit status: 0 rendered (and within tolerance), 1 the render drifted from the reference past
 * --tolerance (RMSE over RGB in [0, 1]; a difference image is written), 2 bad input or no Chrome.
 */
import { existsSync, readFileSync, realpathSync, writeFileSync } from 'node:fs';
import { createServer, type Server } from 'node:http';
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { dirname, extname, join, normalize, resolve, sep } from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromeFlags, findChrome } from '../harness/chrome.js';

const USAGE = `usage: alchemy-ao render <scene.obj|scene.ply> --out <file.png> [--width N] [--height N]
         [--camera tx,ty,tz,distance,azimuth,elevation,fov] [--<setting> <value> ...]
         [--compare <ref.png> [--tolerance T] [--diff <diff.png>]] [--chrome <path>]
Settings are the parameter schema's names (README "Parameters"), e.g. --technique crytek
--radius 0.5 --debugView aoRaw. Exit 0: ok; 1: drifted past --tolerance; 2: bad input.`;

const CLI_OPTIONS = new Set(['out', 'width', 'height', 'compare', 'tolerance', 'diff', 'chrome']);

class UsageError extends Error {}

export interface RenderArgs {
  obj: string;
  out: string;
  width: number;
  height: number;
  compare?: string;
  tolerance: number;
  diff?: string;
  chrome?: string;
  /** Everything else, passed to the page as URL state (the page validates it against the schema). */
  state: Record<string, string>;
}

export function parseArgs(argv: readonly string[]): RenderArgs {
  const [command, ...rest] = argv;
  if (command !== 'render') throw new UsageError(command ? `unknown command '${command}'` : 'no command');
  const positionals: string[] = [];
  const named: Record<string, string> = {};
  for (let i = 0; i < rest.length; i++) {
    const arg = rest[i]!;
    if (!arg.startsWith('--')) {
      positionals.push(arg);
      continue;
    }
    const [key, inline] = arg.slice(2).split(/=(.*)/s) as [string, string | undefined];
    const value = inline ?? rest[++i];
    if (value === undefined) throw new UsageError(`--${key} needs a value`);
    named[key] = value;
  }
  if (positionals.length !== 1) throw new UsageError(`expected one OBJ or PLY file, got ${positionals.length}`);
  if (!named.out) throw new UsageError('--out is required');
  const number = (key: string, fallback: number, integer: boolean) => {
    if (named[key] === undefined) return fallback;
    const value = Number(named[key]);
    if (!Number.isFinite(value) || value <= 0 || (integer && !Number.isInteger(value))) throw new UsageError(`--${key} must be a positive ${integer ? 'integer' : 'number'}, got '${named[key]}'`);
    return value;
  };
  const state = Object.fromEntries(Object.entries(named).filter(([key]) => !CLI_OPTIONS.has(key)));
  return {
    obj: resolve(positionals[0]!),
    out: resolve(named.out),
    width: number('width', 512, true),
    height: number('height', 512, true),
    ...(named.compare ? { compare: resolve(named.compare) } : {}),
    tolerance: number('tolerance', 0.01, false),
    ...(named.diff ? { diff: resolve(named.diff) } : {}),
    ...(named.chrome ? { chrome: named.chrome } : {}),
    state,
  };
}

const TYPES: Record<string, string> = { '.html': 'text/html', '.js': 'text/javascript', '.png': 'image/png', '.jpg': 'image/jpeg', '.obj': 'text/plain', '.mtl': 'text/plain', '.ply': 'application/octet-stream' };

/** Serves the render page at /page/, the model's folder at /model/ and the reference at /ref.png. */
function serve(pageDir: string, modelDir: string, reference?: string): Promise<{ server: Server; url: string }> {
  const server = createServer((req, res) => {
    const path = decodeURIComponent((req.url ?? '/').split('?')[0]!);
    let file: string | undefined;
    if (path === '/ref.png' && reference) file = reference;
    for (const [prefix, root] of [['/page/', pageDir], ['/model/', modelDir]] as const) {
      if (!path.startsWith(prefix)) continue;
      const candidate = normalize(join(root, path.slice(prefix.length) || 'index.html'));
      if (candidate.startsWith(root + sep) || candidate === root) file = candidate;
    }
    if (!file || !existsSync(file)) return void res.writeHead(404).end();
    res.writeHead(200, { 'content-type': TYPES[extname(file).toLowerCase()] ?? 'application/octet-stream' }).end(readFileSync(file));
  });
  return new Promise((resolveServer) => server.listen(0, '127.0.0.1', () => resolveServer({ server, url: `http://127.0.0.1:${(server.address() as { port: number }).port}` })));
}

interface PageResult {
  error?: string;
  png?: string;
  rmse?: number;
  diffPng?: string;
  warnings?: string[];
}

export async function render(args: RenderArgs, log: (line: string) => void = console.error): Promise<number> {
  if (!existsSync(args.obj)) throw new UsageError(`${args.obj}: no such file`);
  if (args.compare && !existsSync(args.compare)) throw new UsageError(`${args.compare}: no such file`);
  const pageDir = resolve(dirname(fileURLToPath(import.meta.url)), 'render');
  if (!existsSync(join(pageDir, 'index.html'))) throw new Error(`the render page is missing from ${pageDir} (run npm run build:cli)`);
  let puppeteer: typeof import('puppeteer-core');
  try {
    puppeteer = await import('puppeteer-core');
  } catch {
    throw new UsageError("alchemy-ao render needs puppeteer-core: npm install --save-dev puppeteer-core");
  }
  const { server, url } = await serve(pageDir, dirname(args.obj), args.compare);
  const profile = mkdtempSync(join(tmpdir(), 'alchemy-ao-render-'));
  const browser = await puppeteer.default.launch({ executablePath: findChrome(args.chrome), headless: true, args: [...chromeFlags, `--user-data-dir=${profile}`] });
  try {
    const page = await browser.newPage();
    const pageErrors: string[] = [];
    page.on('pageerror', (error) => pageErrors.push(String(error)));
    const query = new URLSearchParams({ ...args.state, obj: `${url}/model/${encodeURIComponent(args.obj.split(sep).pop()!)}`, w: String(args.width), h: String(args.height), ...(args.compare ? { compare: `${url}/ref.png` } : {}) });
    await page.goto(`${url}/page/index.html?${query}`);
    await page.waitForFunction(() => 'alchemyRender' in window, { timeout: 300_000 });
    const result = await page.evaluate(() => (window as unknown as { alchemyRender: PageResult }).alchemyRender);
    if (result.error || pageErrors.length) throw new UsageError([result.error, ...pageErrors].filter(Boolean).join('; '));
    for (const warning of result.warnings ?? []) log(`warning: ${warning}`);
    writeFileSync(args.out, Buffer.from(result.png!, 'base64'));
    log(`wrote ${args.out} (${args.width} x ${args.height})`);
    if (args.compare) {
      const diff = args.diff ?? args.out.replace(/(\.png)?$/i, '.diff.png');
      const drifted = result.rmse! > args.tolerance;
      log(`RMSE against ${args.compare}: ${result.rmse!.toFixed(5)} (tolerance ${args.tolerance})${drifted ? ' DRIFTED' : ''}`);
      if (drifted) {
        writeFileSync(diff, Buffer.from(result.diffPng!, 'base64'));
        log(`wrote ${diff} (|render - reference| x 4)`);
        return 1;
      }
    }
    return 0;
  } finally {
    await browser.close();
    server.close();
    rmSync(profile, { recursive: true, force: true });
  }
}

export async function main(argv: readonly string[]): Promise<number> {
  if (argv.length === 0 || argv.includes('--help') || argv.includes('-h')) {
    console.log(USAGE);
    return argv.length === 0 ? 2 : 0;
  }
  try {
    return await render(parseArgs(argv));
  } catch (error) {
    console.error(`alchemy-ao: ${(error as Error).message}`);
    if (error instanceof UsageError) console.error(USAGE);
    return 2;
  }
}

// Run when executed (directly or through node_modules/.bin's symlink), not when imported.
if (process.argv[1] && realpathSync(process.argv[1]) === realpathSync(fileURLToPath(import.meta.url))) {
  main(process.argv.slice(2)).then((code) => process.exit(code));
}
