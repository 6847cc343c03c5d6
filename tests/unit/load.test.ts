/**
 * loadObj's confinement: a model names files (mtllib, map_Kd), and those names are data someone
 * else wrote. By default only the model's own folder is fetched; everything else is refused with
 * a warning that names the reference and its line, and the file name alone is looked for beside
 * the model instead.
 */
import { describe, expect, it } from 'vitest';
import { loadObj, referenceAllowed } from '../../src/scene/load.js';

const QUAD = 'v 0 0 0\nv 1 0 0\nv 1 1 0\nusemtl a\nf 1 2 3\n';

/** A fetch over `files` (by absolute URL) that records every URL asked for. */
function fakeFetch(files: Record<string, string>) {
  const asked: string[] = [];
  const fetch = (async (input: RequestInfo | URL) => {
    const url = String(input);
    asked.push(url);
    return url in files ? new Response(files[url]) : new Response(null, { status: 404 });
  }) as typeof globalThis.fetch;
  return { fetch, asked };
}

describe('loadObj confines what a model makes it fetch', () => {
  it('refuses other hosts, protocol-relative names, the metadata address and paths out of the folder, naming each line', async () => {
    const obj = ['mtllib http://evil.test/x.mtl', 'mtllib //evil.test/y.mtl', 'mtllib http://169.254.169.254/latest/meta-data', 'mtllib ../secret.mtl', 'mtllib %2e%2e/z.mtl', QUAD].join('\n');
    const { fetch, asked } = fakeFetch({ 'http://models.test/m/scene.obj': obj });
    const { mesh } = await loadObj('http://models.test/m/scene.obj', { fetch, mainThread: true });
    expect(asked.every((url) => url.startsWith('http://models.test/m/'))).toBe(true);
    const warnings = mesh.warnings.join('\n');
    expect(warnings).toMatch(/scene\.obj:1: 'http:\/\/evil\.test\/x\.mtl' resolves to http:\/\/evil\.test\/x\.mtl, outside the model's folder; not fetched/);
    expect(warnings).toMatch(/scene\.obj:2: '\/\/evil\.test\/y\.mtl' resolves to http:\/\/evil\.test\/y\.mtl/);
    expect(warnings).toMatch(/scene\.obj:3: 'http:\/\/169\.254\.169\.254\/latest\/meta-data'/);
    expect(warnings).toMatch(/scene\.obj:4: '\.\.\/secret\.mtl' resolves to http:\/\/models\.test\/secret\.mtl/);
    // URL parsing reads an escaped '..' as '..' too.
    expect(warnings).toMatch(/scene\.obj:5: '%2e%2e\/z\.mtl' resolves to http:\/\/models\.test\/z\.mtl/);
    // The file names alone, beside the model, were tried instead.
    expect(asked).toContain('http://models.test/m/x.mtl');
    expect(asked).toContain('http://models.test/m/secret.mtl');
  });

  it('refuses a texture named outside the folder, with the MTL line, and finds its file name beside the model', async () => {
    const mtl = 'newmtl a\nKd 1 0 0\nmap_Kd C:\\textures\\wall.png\nnewmtl b\nmap_Kd http://evil.test/t.png\n';
    const obj = `mtllib scene.mtl\n${QUAD}usemtl b\nf 1 3 2\n`;
    const { fetch, asked } = fakeFetch({ 'http://models.test/m/scene.obj': obj, 'http://models.test/m/scene.mtl': mtl });
    const { mesh } = await loadObj('http://models.test/m/scene.obj', { fetch, mainThread: true });
    expect(asked.some((url) => url.includes('evil'))).toBe(false);
    expect(asked).toContain('http://models.test/m/wall.png');
    expect(asked).toContain('http://models.test/m/t.png');
    expect(mesh.warnings.join('\n')).toMatch(/scene\.mtl:5: 'http:\/\/evil\.test\/t\.png' resolves to http:\/\/evil\.test\/t\.png, outside the model's folder/);
    expect(mesh.warnings.join('\n')).toMatch(/scene\.mtl:3: 'C:\/textures\/wall\.png' .*not fetched/);
  });

  it("fetches the model's subfolders by default, its origin with 'origin', and other hosts only with 'any'", async () => {
    const obj = `mtllib mats/scene.mtl ../shared.mtl http://cdn.test/c.mtl\n${QUAD}`;
    for (const [references, fetched] of [['folder', ['mats/scene.mtl']], ['origin', ['mats/scene.mtl', 'shared.mtl']], ['any', ['mats/scene.mtl', 'shared.mtl', 'c.mtl']]] as const) {
      const { fetch, asked } = fakeFetch({ 'http://models.test/m/scene.obj': obj });
      await loadObj('http://models.test/m/scene.obj', { fetch, mainThread: true, references });
      expect(asked.includes('http://models.test/m/mats/scene.mtl')).toBe(true);
      expect(asked.includes('http://models.test/shared.mtl')).toBe(fetched.includes('shared.mtl' as never));
      expect(asked.includes('http://cdn.test/c.mtl')).toBe(fetched.includes('c.mtl' as never));
    }
    await expect(loadObj('http://models.test/m/scene.obj', { references: 'everywhere' as never })).rejects.toThrow(/option 'references' = 'everywhere' is not one of/);
  });

  it('judges URLs by origin and folder after URL parsing, never by their text', () => {
    const model = new URL('http://models.test/m/scene.obj');
    const allowed = (name: string, policy: 'folder' | 'origin' | 'any' = 'folder') => referenceAllowed(new URL(name, model), model, policy);
    expect(allowed('a.mtl')).toBe(true);
    expect(allowed('./sub/../a.mtl')).toBe(true);
    expect(allowed('/m/a.mtl')).toBe(true);
    expect(allowed('/mx/a.mtl')).toBe(false);
    expect(allowed('http://user:pw@models.test/m/a.mtl')).toBe(false);
    expect(allowed('https://models.test/m/a.mtl')).toBe(false);
    expect(allowed('file:///etc/passwd', 'any')).toBe(false);
    expect(allowed('javascript:alert(1)', 'any')).toBe(false);
    expect(allowed('data:text/plain,newmtl%20a', 'any')).toBe(true);
  });

  it('abandons a load when its signal aborts', async () => {
    const controller = new AbortController();
    controller.abort();
    const { fetch } = fakeFetch({ 'http://models.test/m/scene.obj': QUAD });
    await expect(loadObj('http://models.test/m/scene.obj', { fetch, signal: controller.signal })).rejects.toThrow(/abandoned/);
  });
});

describe('loadModel refuses options of the wrong kind, by name, before it fetches', () => {
  it('a timeout that is not a positive number, a signal that is not an AbortSignal, an onProgress that is not a function', async () => {
    const { fetch, asked } = fakeFetch({ 'http://models.test/m/a.obj': QUAD });
    const url = 'http://models.test/m/a.obj';
    for (const parseTimeoutMs of [NaN, 0, -1]) await expect(loadObj(url, { fetch, parseTimeoutMs })).rejects.toThrow(new RegExp(`option 'parseTimeoutMs' = ${parseTimeoutMs} must be a number of milliseconds above 0`));
    await expect(loadObj(url, { fetch, signal: {} as never })).rejects.toThrow(/option 'signal' must be an AbortSignal/);
    await expect(loadObj(url, { fetch, onProgress: 5 as never })).rejects.toThrow(/option 'onProgress' must be a function, got number/);
    expect(asked).toEqual([]);
    // Infinity is no limit, not an instant one.
    const { mesh } = await loadObj(url, { fetch, parseTimeoutMs: Infinity, mainThread: true });
    expect(mesh.groups[0]!.indices.length).toBe(3);
  });
});
