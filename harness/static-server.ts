/**
 * A plain static file server, as any static host is: files by path under one folder, nothing
 * else (no SPA fallback, no transforms, no folder listing, nothing outside the folder). Tests use
 * it to serve what a build wrote, so a page that only works under Vite's dev server fails them.
 */
import { readFileSync, realpathSync, statSync } from 'node:fs';
import { createServer, type ServerResponse } from 'node:http';
import { extname, join, sep } from 'node:path';

const TYPES: Record<string, string> = {
  '.html': 'text/html',
  '.js': 'text/javascript',
  '.css': 'text/css',
  '.json': 'application/json',
  '.svg': 'image/svg+xml',
  '.png': 'image/png',
  '.jpg': 'image/jpeg',
  '.map': 'application/json',
  '.obj': 'text/plain',
  '.mtl': 'text/plain',
};

/**
 * Answers a request for `path` (a URL path, `/` being index.html) with the file it names under
 * `root` (a real path), or a 404: nothing outside the folder, no listing, no fallback.
 */
export function serveFile(root: string, path: string, res: ServerResponse): void {
  try {
    const decoded = decodeURIComponent(path);
    const file = realpathSync(join(root, decoded === '/' || decoded === '' ? 'index.html' : decoded));
    if ((file !== root && !file.startsWith(root + sep)) || !statSync(file).isFile()) throw new Error('not a file in the folder');
    res.writeHead(200, { 'content-type': TYPES[extname(file)] ?? 'application/octet-stream' }).end(readFileSync(file));
  } catch {
    res.writeHead(404).end();
  }
}

/** Serves `folder` on 127.0.0.1 at a free port; `/` is index.html. */
export async function serveFolder(folder: string): Promise<{ url: string; close(): Promise<void> }> {
  const root = realpathSync(folder);
  const server = createServer((req, res) => serveFile(root, new URL(req.url ?? '/', 'http://x').pathname, res));
  await new Promise<void>((resolve) => server.listen(0, '127.0.0.1', resolve));
  const { port } = server.address() as { port: number };
  // Chromium keeps its sockets to a host open (and may hold one preconnected with no request on it)
  // after the page that used them has closed; close() alone waits for every one of them to end.
  const close = () =>
    new Promise<void>((resolve) => {
      server.close(() => resolve());
      server.closeAllConnections();
    });
  return { url: `http://127.0.0.1:${port}`, close };
}
