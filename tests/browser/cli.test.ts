/**
 * The command-line renderer users put in their CI (`alchemy-ao render`): it renders the default
 * scene, matches itself, reports drift with exit 1 and a difference image, and rejects a bad
 * setting with exit 2 and a message that names it.
 */
import { execFile, execFileSync } from 'node:child_process';
import { existsSync, mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { decodePng } from '../../harness/png.js';
import { repoRoot } from '../../harness/paths.js';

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
});
