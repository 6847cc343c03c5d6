#!/usr/bin/env node
/**
 * alchemy-ao render: renders an OBJ or PLY headless with any setting of the schema, and compares the
 * result with a reference image, for screenshot regression in a user's CI.
 *
 *   alchemy-ao render scene.obj|scene.ply|scene.gltf|scene.glb --out ao.png [--width 512] [--height 512]
 *       [--camera tx,ty,tz,distance,azimuth,elevation,fov] [--<setting> <value> ...]
 *       [--compare ref.png [--tolerance 0.01] [--diff diff.png]] [--chrome PATH]
 *
 * Exit status: 0 rendered (and within tolerance), 1 the render drifted from the reference past
 * --tolerance (RMSE over RGB in [0, 1]; a difference image is written), 2 bad input or no Chrome.
 */
import { existsSync, readFileSync, realpathSync, statSync, writeFileSync } from 'node:fs';
import { createServer, type Server } from 'node:http';
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { dirname, extname, isAbsolute, join, relative, resolve, sep } from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromeFlags, findChrome } from '../harness/chrome.js';
import { paramNames } from '../src/params.js';

const USAGE = `usage: alchemy-ao render <scene.obj|scene.ply|scene.gltf|scene.glb> --out <file.png> [--width N] [--height N]
         [--camera tx,ty,tz,distance,azimuth,elevation,fov] [--<setting> <value> ...]
         [--compare <ref.png> [--tolerance T] [--diff <diff.png>]] [--chrome <path>]
Settings are the parameter schema's names (README "Parameters"), e.g. --technique crytek
--radius 0.5 --debugView aoRaw. Exit 0: ok; 1: drifted past --tolerance; 2: bad input.`;

const CLI_OPTIONS = new Set(['out', 'width', 'height', 'compare', 'tolerance', 'diff', 'chrome']);
/** Everything else a flag may name: the schema's settings and the camera (the page's URL state). */
const STATE_OPTIONS = new Set<string>([...paramNames, 'camera']);
/** The largest frame the CLI asks for; the page refuses what its GPU cannot hold with a message. */
const MAX_SIZE = 16384;
/** How long the page may take to load the model and render before the CLI gives up. */
const PAGE_TIMEOUT_MS = 120_000;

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
    if (!CLI_OPTIONS.has(key) && !STATE_OPTIONS.has(key)) throw new UsageError(`unknown option --${key} (options: ${[...CLI_OPTIONS].map((o) => `--${o}`).join(', ')}, --camera, or a setting of the schema such as --radius)`);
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
    if (integer && value > MAX_SIZE) throw new UsageError(`--${key} ${value} is larger than ${MAX_SIZE}`);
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

const TYPES: Record<string, string> = { '.html': 'text/html', '.js': 'text/javascript', '.png': 'image/png', '.jpg': 'image/jpeg', '.obj': 'text/plain', '.mtl': 'text/plain', '.ply': 'application/octet-stream', '.gltf': 'model/gltf+json', '.glb': 'model/gltf-binary', '.bin': 'application/octet-stream' };

/** `path` inside `root` (both real paths), or the same. */
const inside = (root: string, path: string) => {
  const rel = relative(root, path);
  return rel === '' || (!rel.startsWith('..') && !isAbsolute(rel));
};

/**
 * The real path of a regular file `name` names under `root`, or undefined: a folder, a missing
 * file, a name that leaves the root, and a symbolic link that points out of it (the test is on
 * the real path, not the text) are all "not found".
 */
function fileUnder(root: string, name: string): string | undefined {
  try {
    const real = realpathSync(resolve(root, name));
    return inside(root, real) && statSync(real).isFile() ? real : undefined;
  } catch {
    return undefined;
  }
}

/**
 * Serves the render page at /page/, the model's folder at /model/ and the reference at /ref.png;
 * everything else, folders and links out of those folders included, is a 404. No request can
 * crash it.
 */
function serve(pageDir: string, modelDir: string, reference?: string): Promise<{ server: Server; url: string }> {
  const roots = [['/page/', realpathSync(pageDir)], ['/model/', realpathSync(modelDir)]] as const;
  const server = createServer((req, res) => {
    try {
      const path = decodeURIComponent((req.url ?? '/').split('?')[0]!);
      let file: string | undefined;
      if (path === '/ref.png' && reference) file = reference;
      for (const [prefix, root] of roots) if (path.startsWith(prefix)) file = fileUnder(root, path.slice(prefix.length) || 'index.html');
      if (!file) return void res.writeHead(404).end();
      res.writeHead(200, { 'content-type': TYPES[extname(file).toLowerCase()] ?? 'application/octet-stream' }).end(readFileSync(file));
    } catch {
      if (!res.headersSent) res.writeHead(404);
      res.end();
    }
  });
  return new Promise((resolveServer, reject) => {
    server.once('error', reject);
    server.listen(0, '127.0.0.1', () => resolveServer({ server, url: `http://127.0.0.1:${(server.address() as { port: number }).port}` }));
  });
}

/**
 * The model's own references, checked on disk before a browser starts: an `mtllib` (or an MTL's
 * `map_Kd`) that names a folder, or a file whose real path lies outside the model's folder (by
 * '..' or by a symbolic link), stops the render with the file and line. Names that are URLs, and
 * files that are simply missing, are the page's to report: it refuses the one and warns of the
 * other.
 */
export function checkReferences(model: string): void {
  if (/\.gltf$/i.test(model)) return checkGltfReferences(model);
  if (!/\.obj$/i.test(model)) return;
  const root = realpathSync(dirname(model));
  const check = (text: string, file: string, directive: RegExp, onFile?: (path: string) => void) => {
    text.split('\n').forEach((line, i) => {
      const m = directive.exec(line);
      if (!m) return;
      const names = /^[ \t]*mtllib/.test(line) ? m[1]!.trim().split(/[ \t]+/) : [m[1]!.trim().replace(/\\/g, '/').split(/[ \t]+/).pop()!];
      for (const name of names) {
        if (/^[a-z][a-z0-9+.-]*:|^\/\//i.test(name) && !/^[a-z]:\//i.test(name)) continue;
        let real: string;
        try {
          real = realpathSync(resolve(root, name));
        } catch {
          continue;
        }
        if (!inside(root, real)) throw new UsageError(`${file}:${i + 1}: '${name}' is ${real}, outside the model's folder ${root}; refused`);
        if (statSync(real).isDirectory()) throw new UsageError(`${file}:${i + 1}: '${name}' is a folder, not a file`);
        onFile?.(real);
      }
    });
  };
  check(readFileSync(model, 'utf8'), model.split(sep).pop()!, /^[ \t]*mtllib[ \t]+([^\r]+)/, (mtl) => check(readFileSync(mtl, 'utf8'), mtl.split(sep).pop()!, /^[ \t]*map_Kd[ \t]+([^\r]+)/));
}

/** A .gltf's buffers and images, checked as an OBJ's references are (a GLB carries its own; the page reads what it names). */
function checkGltfReferences(model: string): void {
  const root = realpathSync(dirname(model));
  const file = model.split(sep).pop()!;
  let json: { buffers?: { uri?: unknown }[]; images?: { uri?: unknown }[] };
  try {
    json = JSON.parse(readFileSync(model, 'utf8')) as typeof json;
  } catch (error) {
    throw new UsageError(`${file}: is not glTF JSON (${(error as Error).message})`);
  }
  for (const [kind, list] of [['buffer', json.buffers], ['image', json.images]] as const) {
    (Array.isArray(list) ? list : []).forEach((entry, i) => {
      const uri = entry?.uri;
      if (typeof uri !== 'string' || /^[a-z][a-z0-9+.-]*:|^\/\//i.test(uri)) return;
      let real: string;
      try {
        real = realpathSync(resolve(root, decodeURIComponent(uri)));
      } catch {
        return;
      }
      if (!inside(root, real)) throw new UsageError(`${file}: ${kind} ${i} '${uri}' is ${real}, outside the model's folder ${root}; refused`);
      if (statSync(real).isDirectory()) throw new UsageError(`${file}: ${kind} ${i} '${uri}' is a folder, not a file`);
    });
  }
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
  if (!statSync(args.obj).isFile()) throw new UsageError(`${args.obj}: is a folder, not a model file`);
  if (args.compare && !existsSync(args.compare)) throw new UsageError(`${args.compare}: no such file`);
  checkReferences(args.obj);
  const pageDir = resolve(dirname(fileURLToPath(import.meta.url)), 'render');
  if (!existsSync(join(pageDir, 'index.html'))) throw new Error(`the render page is missing from ${pageDir} (run npm run build:cli)`);
  let puppeteer: typeof import('puppeteer-core');
  try {
    puppeteer = await import('puppeteer-core');
  } catch {
    throw new UsageError("alchemy-ao render needs puppeteer-core: npm install --save-dev puppeteer-core");
  }
  // Everything made from here on is undone on every way out: a return, a throw, or a signal.
  const cleanups: (() => unknown)[] = [];
  const cleanUp = async () => {
    for (const undo of cleanups.splice(0).reverse()) {
      try {
        await undo();
      } catch {
        // Undoing the rest matters more than why one undo failed.
      }
    }
  };
  const onSignal = (signal: NodeJS.Signals) => void cleanUp().then(() => process.exit(signal === 'SIGINT' ? 130 : 143));
  process.once('SIGINT', onSignal);
  process.once('SIGTERM', onSignal);
  cleanups.push(() => {
    process.off('SIGINT', onSignal);
    process.off('SIGTERM', onSignal);
  });
  try {
    const { server, url } = await serve(pageDir, dirname(args.obj), args.compare);
    cleanups.push(() => {
      server.close();
      server.closeAllConnections();
    });
    const profile = mkdtempSync(join(tmpdir(), 'alchemy-ao-render-'));
    cleanups.push(() => rmSync(profile, { recursive: true, force: true }));
    const browser = await puppeteer.default.launch({ executablePath: findChrome(args.chrome), headless: true, args: [...chromeFlags, `--user-data-dir=${profile}`] });
    cleanups.push(() => browser.close());
    const page = await browser.newPage();
    const pageErrors: string[] = [];
    page.on('pageerror', (error) => pageErrors.push(String(error)));
    const query = new URLSearchParams({ ...args.state, obj: `${url}/model/${encodeURIComponent(args.obj.split(sep).pop()!)}`, w: String(args.width), h: String(args.height), ...(args.compare ? { compare: `${url}/ref.png` } : {}) });
    await page.goto(`${url}/page/index.html?${query}`);
    try {
      await page.waitForFunction(() => 'alchemyRender' in window, { timeout: PAGE_TIMEOUT_MS });
    } catch {
      throw new UsageError(`the page did not finish loading ${args.obj.split(sep).pop()} and rendering within ${PAGE_TIMEOUT_MS / 1000} s${pageErrors.length ? `: ${pageErrors.join('; ')}` : ''}`);
    }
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
    await cleanUp();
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
    // Library errors carry the prefix already: say it once.
    console.error(`alchemy-ao: ${(error as Error).message.replace(/^(alchemy-ao: )+/, '')}`);
    if (error instanceof UsageError) console.error(USAGE);
    return 2;
  }
}

// Run when executed (directly or through node_modules/.bin's symlink), not when imported.
if (process.argv[1] && realpathSync(process.argv[1]) === realpathSync(fileURLToPath(import.meta.url))) {
  main(process.argv.slice(2)).then((code) => process.exit(code));
}
