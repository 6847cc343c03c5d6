/**
 * npm run bench -- --quick: the benchmark runs end to end at a tiny size and writes its JSON with
 * every row (the floor at each N, alchemy-ao at each N with each filter). Nothing here is timed:
 * the numbers belong to `npm run bench`, not to a pass/fail test.
 */
import { execFile } from 'node:child_process';
import { existsSync, mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { afterAll, describe, expect, it } from 'vitest';
import { FILTERS } from '../../src/params.js';
import { repoRoot } from '../../harness/paths.js';

const out = mkdtempSync(join(tmpdir(), 'alchemy-ao-bench-'));
afterAll(() => rmSync(out, { recursive: true, force: true }));

describe('npm run bench -- --quick', () => {
  it('writes bench.json with every row, each with per-pass statistics and its AO image', async () => {
    const output = await new Promise<string>((resolve, reject) =>
      execFile('npx', ['tsx', 'bench/run.ts', '--quick', '--out', out], { cwd: repoRoot, timeout: 300_000 }, (error, stdout, stderr) => (error ? reject(new Error(`${error.message}\n${stderr}`)) : resolve(stdout))),
    );
    expect(output).toMatch(/\| room \| 64x36 \| alchemy N=16 bilateral \|/);
    const report = JSON.parse(readFileSync(join(out, 'bench.json'), 'utf8'));
    const configs = report.rows.map((r: { config: string }) => r.config);
    for (const peer of ['plain render', 'three GTAOPass', 'three SAOPass', 'three SSAOPass', 'N8AO default', 'N8AO 8 samples', 'alchemy-ao/three multiply', 'alchemy-ao/three indirect', 'alchemy-ao/three half resolution', 'alchemy-ao/three N=8', 'alchemy-ao/three bitmask', 'alchemy-ao/three raytraced 1 ray', 'alchemy-ao/three raytraced 4 rays']) expect(configs).toContain(peer);
    for (const n of [8, 16, 32]) {
      expect(configs).toContain(`floor: ${n} depth fetches`);
      expect(configs).toContain(`floor: ${n} depth fetches, unrolled`);
      for (const filter of FILTERS) expect(configs).toContain(`alchemy N=${n} ${filter}`);
      expect(configs).toContain(`alchemy N=${n} bilateral, half resolution`);
    }
    // Every AO image has its RMSE against the ray-traced reference, a number in [0, 1].
    for (const row of report.rows.filter((r: { config: string }) => r.config.startsWith('alchemy') || r.config.startsWith('gtao') || r.config.startsWith('N8AO'))) {
      expect(row.rmse, row.config).toBeGreaterThanOrEqual(0);
      expect(row.rmse, row.config).toBeLessThanOrEqual(1);
    }
    expect(report.references['room 64x36'].points).toBeGreaterThan(100);
    // The targets, each with a value (met or not is the real run's business, not a test's).
    expect(report.targets.map((t: { name: string }) => t.name)).toEqual(expect.arrayContaining(['obscurance stage, half / full resolution', 'bilateral / AO pass (gtao N=16 bilateral)']));
    for (const row of report.rows) {
      expect(row.wallFrame.median, row.config).toBeGreaterThan(0);
      expect(row.wallFrame.min).toBeLessThanOrEqual(row.wallFrame.median);
      expect(row.wallFrame.max).toBeGreaterThanOrEqual(row.wallFrame.median);
      if (report.timerQueries) expect(Object.keys(row.passes).length, row.config).toBeGreaterThan(0);
      if (row.image) expect(existsSync(join(out, row.image)), row.image).toBe(true);
    }
    expect(report.renderer).toMatch(/\S/);
  }, 300_000);
});
