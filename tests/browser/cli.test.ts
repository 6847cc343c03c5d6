/**
 * The command-line renderer users put in their CI (`alchemy-ao render`): it renders the default
 * scene, matches itself, reports drift with exit 1 and a difference image, and rejects a bad
 * setting with exit 2 and a message that names it.
 */
import { execFile, execFileSync } from 'node:child_process';
import { existsSync, mkdirSync, mkdtempSync, readdirSync, readFileSync, rmSync, symlinkSync, writeFileSync } from 'node:fs';
import { createServer } from 'node:http';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { decodePng } from '../../harness/png.js';
import { repoRoot } from '../../harness/paths.js';
import { budget } from '../../harness/work-budget.js';

const cli = join(repoRoot, 'dist/cli/alchemy-ao.js');
const room = join(repoRoot, 'public/models/room/room.obj');
let work: string;

function run(...args: string[]): Promise<{ code: number; output: string }> {
  return new Promise((resolve) => {
    execFile(process.execPath, [cli, ...args], { timeout: 240_000 }, (error, stdout, stderr) => {
      resolve({ code: error ? ((error as { code?: number }).code ?? 1) : 0, output: `${stdout}${stderr}` });
    });
  });
}

beforeAll(() => {
  execFileSync('npm', ['run', 'build:cli'], { cwd: repoRoot, stdio: 'pipe' });
  work = mkdtempSync(join(tmpdir(), 'alchemy-ao-cli-'));
}, 300_000);
afterAll(() => rmSync(work, { recursive: true, force: true }));

describe('alchemy-ao render', () => {
  it('renders the default scene to a PNG of the asked size', async () => {
    const out = join(work, 'room.png');
    const { code, output } = await run('render', room, '--out', out, '--width', '128', '--height', '96', '--debugView', 'aoBlurred');
    expect(code, output).toBe(0);
    const image = decodePng(readFileSync(out));
    expect([image.width, image.height]).toEqual([128, 96]);
    expect(new Set(Array.from(image.data.filter((_, i) => i % 4 === 0))).size).toBeGreaterThan(20);
  });

  it('renders a binary PLY as it renders an OBJ', async () => {
    const out = join(work, 'box.png');
    const { code, output } = await run('render', join(repoRoot, 'tests/fixtures/box-binary.ply'), '--out', out, '--width', '96', '--height', '96', '--debugView', 'aoRaw');
    expect(code, output).toBe(0);
    expect(decodePng(readFileSync(out)).width).toBe(96);
  });

  it('renders a glTF with its .bin and texture, and a GLB, as it renders an OBJ; refuses a glTF buffer outside the model\'s folder', async () => {
    for (const name of ['boxes.gltf', 'boxes.glb']) {
      const out = join(work, `${name}.png`);
      const { code, output } = await run('render', join(repoRoot, 'tests/fixtures/gltf', name), '--out', out, '--width', '96', '--height', '96', '--debugView', 'albedo');
      expect(code, output).toBe(0);
      const image = decodePng(readFileSync(out));
      // The checker's red and blue both reach the image: the texture came with the model.
      let red = 0;
      let blue = 0;
      for (let i = 0; i < image.data.length; i += 4) {
        if (image.data[i]! > 2 * image.data[i + 2]!) red++;
        if (image.data[i + 2]! > 2 * image.data[i]!) blue++;
      }
      expect(red, name).toBeGreaterThan(100);
      expect(blue, name).toBeGreaterThan(100);
    }
    const folder = join(work, 'escape', 'model');
    mkdirSync(folder, { recursive: true });
    const json = JSON.parse(readFileSync(join(repoRoot, 'tests/fixtures/gltf/boxes.gltf'), 'utf8'));
    json.buffers[0].uri = '../boxes.bin';
    writeFileSync(join(work, 'escape', 'boxes.bin'), readFileSync(join(repoRoot, 'tests/fixtures/gltf/boxes.bin')));
    writeFileSync(join(folder, 'escape.gltf'), JSON.stringify(json));
    const refused = await run('render', join(folder, 'escape.gltf'), '--out', join(work, 'escape.png'));
    expect(refused.code).toBe(2);
    expect(refused.output).toMatch(/escape\.gltf: buffer 0 '\.\.\/boxes\.bin' is .*, outside the model's folder .*; refused/);
  });

  it('exits 0 against its own output, and 1 with a difference image when the AO drifts', async () => {
    const reference = join(work, 'ref.png');
    expect((await run('render', room, '--out', reference, '--width', '128', '--height', '128')).code).toBe(0);
    const same = await run('render', room, '--out', join(work, 'same.png'), '--width', '128', '--height', '128', '--compare', reference);
    expect(same.code, same.output).toBe(0);
    expect(same.output).toMatch(/RMSE against .*ref\.png: 0\.00000/);
    const drifted = await run('render', room, '--out', join(work, 'drift.png'), '--width', '128', '--height', '128', '--radius', '0.2', '--compare', reference, '--tolerance', '0.002');
    expect(drifted.code, drifted.output).toBe(1);
    expect(drifted.output).toMatch(/DRIFTED/);
    expect(existsSync(join(work, 'drift.diff.png'))).toBe(true);
  });

  it('exits 2 and names the problem for a bad setting, a missing file or no command', async () => {
    const bad = await run('render', room, '--out', join(work, 'x.png'), '--radius', '-1');
    expect(bad.code).toBe(2);
    expect(bad.output).toMatch(/'radius' = -1 is outside \(0, inf\)/);
    const missing = await run('render', join(work, 'nope.obj'), '--out', join(work, 'x.png'));
    expect(missing.code).toBe(2);
    expect(missing.output).toMatch(/nope\.obj: no such file/);
    expect((await run()).code).toBe(2);
    expect((await run('--help')).code).toBe(0);
  });

  const QUAD = 'v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n';
  const profiles = () => readdirSync(tmpdir()).filter((name) => name.startsWith('alchemy-ao-render-')).length;

  it('refuses what a model names outside its folder, a folder as its MTL, or a folder as the model, with exit 2 and no profile left behind', async () => {
    const folder = join(work, 'refs');
    mkdirSync(join(folder, 'sub'), { recursive: true });
    writeFileSync(join(work, 'secret.mtl'), 'newmtl a\nKd 1 0 0\n');
    symlinkSync(join(work, 'secret.mtl'), join(folder, 'link.mtl'));
    writeFileSync(join(folder, 'folder.obj'), `mtllib sub\n${QUAD}`);
    writeFileSync(join(folder, 'link.obj'), `# a link out of the folder\nmtllib link.mtl\n${QUAD}`);
    writeFileSync(join(folder, 'up.obj'), `mtllib ../secret.mtl\n${QUAD}`);
    const before = profiles();
    const asFolder = await run('render', join(folder, 'folder.obj'), '--out', join(work, 'r.png'));
    expect(asFolder.code, asFolder.output).toBe(2);
    expect(asFolder.output).toMatch(/folder\.obj:1: 'sub' is a folder, not a file/);
    const link = await run('render', join(folder, 'link.obj'), '--out', join(work, 'r.png'));
    expect(link.code, link.output).toBe(2);
    expect(link.output).toMatch(/link\.obj:2: 'link\.mtl' is .*secret\.mtl, outside the model's folder .*; refused/);
    const up = await run('render', join(folder, 'up.obj'), '--out', join(work, 'r.png'));
    expect(up.code, up.output).toBe(2);
    expect(up.output).toMatch(/up\.obj:1: '\.\.\/secret\.mtl' is .*outside the model's folder/);
    const model = await run('render', folder, '--out', join(work, 'r.png'));
    expect(model.code, model.output).toBe(2);
    expect(model.output).toMatch(/refs: is a folder, not a model file/);
    expect(profiles()).toBe(before);
  });

  it('never fetches an MTL a model names on another server, and says so', async () => {
    let requests = 0;
    const other = createServer((_req, res) => {
      requests++;
      res.end('newmtl a\nKd 1 0 0\n');
    });
    await new Promise<void>((resolve) => other.listen(0, '127.0.0.1', resolve));
    try {
      const port = (other.address() as { port: number }).port;
      writeFileSync(join(work, 'remote.obj'), `mtllib http://127.0.0.1:${port}/evil.mtl\nusemtl a\n${QUAD}`);
      const result = await run('render', join(work, 'remote.obj'), '--out', join(work, 'remote.png'), '--width', '64', '--height', '64');
      expect(result.code, result.output).toBe(0);
      expect(result.output).toMatch(/warning: remote\.obj:1: 'http:\/\/127\.0\.0\.1:\d+\/evil\.mtl' resolves to .*outside the model's folder; not fetched/);
      expect(requests).toBe(0);
    } finally {
      other.close();
    }
  });

  it('a PLY element with rows but no properties fails at once with exit 2 and the parser\'s message', async () => {
    // A good PLY's render through the same command sets the bound: Chrome's start, the parse, a frame.
    let started = Date.now();
    const good = await run('render', join(repoRoot, 'tests/fixtures/box-binary.ply'), '--out', join(work, 'good.png'), '--width', '64', '--height', '64');
    expect(good.code, good.output).toBe(0);
    const goodMs = Date.now() - started;
    started = Date.now();
    const before = profiles();
    const result = await run('render', join(repoRoot, 'tests/fixtures/pad-element.ply'), '--out', join(work, 'pad.png'), '--width', '64', '--height', '64');
    expect(result.code, result.output).toBe(2);
    // It failed inside the page, after Chrome started: the profile went with it.
    expect(profiles()).toBe(before);
    expect(result.output).toMatch(/pad-element\.ply:7: element 'pad' has a bad count '1e300'/);
    // A browser's start included, no slower than the good file's render; the parse itself is
    // immediate (the unit and page tests bound it).
    expect(Date.now() - started, `the good file's render took ${goodMs} ms`).toBeLessThan(budget(goodMs, 2, 1000));
  });

  it('refuses flags it does not know and sizes past its limit, naming them once', async () => {
    const unknown = await run('render', room, '--out', join(work, 'x.png'), '--w', '64');
    expect(unknown.code).toBe(2);
    expect(unknown.output).toMatch(/unknown option --w \(options: --out/);
    const huge = await run('render', room, '--out', join(work, 'x.png'), '--width', '100000');
    expect(huge.code).toBe(2);
    expect(huge.output).toMatch(/--width 100000 is larger than 16384/);
    expect(huge.output).not.toMatch(/alchemy-ao: alchemy-ao:/);
  });
});
