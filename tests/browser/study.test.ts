/**
 * The study's references and metrics on frames the demo renders headless (small, few rays):
 * the ray-traced ground truth of the open plane is 1 everywhere; in the room it is darker at the
 * inside corner than on the open floor; RMSE of a configuration against itself is 0 and against
 * another above 0; SSIM of an image with itself is 1. The study, the peers study and the temporal
 * study run end to end in their quick forms.
 */
import { execFile } from 'node:child_process';
import { existsSync, mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { repoRoot } from '../../harness/paths.js';
import { buildPlane, buildRoom } from '../../src/scene/builtin.js';
import { groundTruth } from '../../harness/truth/reference.js';
import { differenceImage, rmse } from '../../harness/metrics.js';
import { structuralSimilarity } from '../../harness/ssim.js';
import { sample, useBrowser } from './demo.js';
import { TUNED_PRESETS } from '../../src/tuned-presets.js';

const session = useBrowser();
const SIZE = { width: 96, height: 96 };

async function frame(query: Record<string, string | number>) {
  const demo = await session.open(query, SIZE);
  const camera = await demo.call<{ view: number[]; projection: number[] }>('camera');
  return { demo, buffers: { depth: await demo.target('depth'), normal: await demo.target('normal'), view: camera.view, projection: camera.projection } };
}

/** Runs a study script in its quick form, writing to `out`; rejects with its stderr. */
const runQuick = (script: string, out: string) =>
  new Promise<void>((resolve, reject) =>
    execFile('npx', ['tsx', script, '--quick', '--out', out], { cwd: repoRoot, timeout: 300_000 }, (error, _stdout, stderr) => (error ? reject(new Error(`${error.message}\n${stderr}`)) : resolve())),
  );

const channel0 = (data: Float32Array) => Float32Array.from({ length: data.length / 4 }, (_, i) => data[i * 4]!);

describe('the study: references and metrics', () => {
  it('ray-traces the open plane to exactly 1 everywhere', async () => {
    const { buffers } = await frame({ scene: 'plane' });
    const { ao, standardError } = await groundTruth(buffers, buildPlane(), { radius: 1, rays: 64, seed: 1 }, undefined, 0);
    const foreground = Array.from(ao).filter((v) => !Number.isNaN(v));
    expect(foreground.length).toBeGreaterThan(2000);
    expect(Math.min(...foreground)).toBe(1);
    expect(standardError).toBe(0);
  });

  it('ray-traces the room darker in its corner than on its open floor, and scores AO against it', async () => {
    const { demo, buffers } = await frame({ technique: 'alchemy' });
    const truth = await groundTruth(buffers, buildRoom(), { radius: 1, rays: 64, seed: 1 });
    const probes = await demo.call<Record<string, [number, number, number]>>('probes');
    const image = { width: SIZE.width, height: SIZE.height, data: Float32Array.from({ length: truth.ao.length * 4 }, (_, i) => (i % 4 === 0 ? truth.ao[i / 4]! : 0)) };
    const corner = await demo.call<[number, number]>('project', probes.corner);
    const floor = await demo.call<[number, number]>('project', probes.openFloor);
    expect(sample(image, floor[0], floor[1], 0)).toBeGreaterThan(0.95);
    expect(sample(image, corner[0], corner[1], 0)).toBeLessThan(0.75);

    const alchemy = channel0((await demo.target('ao')).data);
    await demo.call('setParams', { technique: 'crytek' });
    const crytek = channel0((await demo.target('ao')).data);
    expect(rmse(truth.ao, alchemy)).toBeGreaterThan(0);
    expect(rmse(alchemy, alchemy)).toBe(0);
    expect(rmse(truth.ao, crytek)).not.toBe(rmse(truth.ao, alchemy));
    // The auto-tune scores its grid in the page: the same numbers as here, and the page's
    // settings are left as they were.
    const base64 = Buffer.from(truth.ao.buffer, truth.ao.byteOffset, truth.ao.byteLength).toString('base64');
    const [inPageAlchemy, inPageCrytek] = await demo.call<number[]>('rmseBatch', base64, [{ technique: 'alchemy' }, { technique: 'crytek' }]);
    expect(inPageAlchemy).toBeCloseTo(rmse(truth.ao, alchemy), 6);
    expect(inPageCrytek).toBeCloseTo(rmse(truth.ao, crytek), 6);
    expect((await demo.call<{ technique: string }>('params')).technique).toBe('crytek');
    // The obscurance the frame shades with: the filtered target, or the raw one without a filter.
    expect(channel0((await demo.obscurance()).data)).toEqual(crytek);
    await demo.call('setParams', { filter: 'none' });
    expect(channel0((await demo.obscurance()).data)).toEqual(channel0((await demo.target('aoRaw')).data));
    expect(structuralSimilarity(truth.ao, truth.ao, SIZE.width, SIZE.height)).toBeCloseTo(1, 6);
    expect(structuralSimilarity(truth.ao, alchemy, SIZE.width, SIZE.height)).toBeLessThan(1);
    expect(Math.max(...differenceImage(truth.ao, alchemy))).toBeGreaterThan(0);
  });
});

describe('npm run study -- --quick', () => {
  it('writes study.json, study.csv, every image and report.html for the quick subset', async () => {
    const out = mkdtempSync(join(tmpdir(), 'alchemy-ao-study-'));
    try {
      await runQuick('study/run.ts', out);
      const study = JSON.parse(readFileSync(join(out, 'study.json'), 'utf8')) as {
        cells: { study: string; rmseTruth: number; rmseSampled: number; ssimTruth: number; ssimShaded: number; image: string; diff: string; truth: string }[];
        tuned: Record<string, { technique: string; sampler: string; trainingRmse: number; defaultTrainingRmse: number; trainingByClass: Record<string, number>; defaultTrainingByClass: Record<string, number> }>;
        heldOut: { rmseDefault: number; rmseTuned: number; image: string; truth: string }[];
      };
      expect(new Set(study.cells.map((c) => c.study))).toEqual(new Set(['A: samplers', 'B: kernel size', 'filters', 'techniques', 'resolution', 'range', 'quality modes', 'gtao samples', 'bitmask thickness', 'bitmask samples', 'depth MIP chain', 'slice layout', 'defaults', 'blur normal power', 'gtao power', 'gtao thickness', 'march reach', 'gtao thin compensation', 'guard band', 'raytraced rays']));
      // The auto-tune chose per technique and sampler from its grid, which holds the defaults,
      // so its worst scene class is never worse than theirs on the training views; and it
      // scored each choice on the held-out camera, keeping the tuned image there.
      expect(Object.keys(study.tuned).sort()).toEqual(['alchemy, hemisphere/random', 'alchemy/random', 'bitmask/random', 'crytek/random', 'gtao/random']);
      const worst = (byClass: Record<string, number>) => Math.max(...Object.values(byClass));
      for (const t of Object.values(study.tuned)) {
        expect(t.trainingRmse).toBeGreaterThan(0);
        expect(worst(t.trainingByClass)).toBeLessThanOrEqual(worst(t.defaultTrainingByClass));
      }
      expect(study.heldOut.length).toBe(5);
      for (const h of study.heldOut) {
        expect(h.rmseTuned).toBeGreaterThan(0);
        expect(existsSync(join(out, h.image)) && existsSync(join(out, h.truth))).toBe(true);
      }
      for (const cell of study.cells) {
        expect(cell.rmseTruth).toBeGreaterThan(0);
        expect(cell.ssimTruth).toBeLessThan(1);
        expect(cell.ssimShaded).toBeGreaterThan(0);
        expect(cell.ssimShaded).toBeLessThanOrEqual(1);
        for (const image of [cell.image, cell.diff, cell.truth]) expect(existsSync(join(out, image)), image).toBe(true);
      }
      expect(readFileSync(join(out, 'study.csv'), 'utf8').split('\n').length).toBe(study.cells.length + 2);
      const report = readFileSync(join(out, 'report.html'), 'utf8');
      expect(report).toContain('<h2>A: samplers</h2>');
      expect(report).toContain('<h2>Auto-tune against the ray-traced truth</h2>');
      expect(report).toContain('new Chart(');
      expect(existsSync(join(out, 'chart.umd.js'))).toBe(true);
    } finally {
      rmSync(out, { recursive: true, force: true });
    }
  }, 300_000);
});

describe('npm run study:peers -- --quick', () => {
  it('tunes every peer on the training views, scores it and alchemy-ao on the held-out view, and keeps the images', async () => {
    const out = mkdtempSync(join(tmpdir(), 'alchemy-ao-peers-'));
    try {
      await runQuick('study/peers.ts', out);
      const run = JSON.parse(readFileSync(join(out, 'peers.json'), 'utf8')) as {
        peers: { name: string; gridSize: number; trainingByClass: Record<string, number>; defaultTrainingByClass: Record<string, number>; heldOut: { rmseDefault: number; rmseTuned: number; image: string; truth: string }[] }[];
        ours: { name: string; rmse: number; image?: string }[];
      };
      expect(run.peers.map((p) => p.name)).toEqual(['N8AO', 'N8AO (8 samples)', 'pmndrs SSAOEffect', 'three GTAOPass', 'three SSAOPass', 'three SAOPass']);
      const worst = (byClass: Record<string, number>) => Math.max(...Object.values(byClass));
      for (const p of run.peers) {
        expect(p.gridSize, p.name).toBeGreaterThanOrEqual(2);
        expect(worst(p.trainingByClass), p.name).toBeGreaterThan(0);
        expect(p.heldOut).toHaveLength(1);
        for (const h of p.heldOut) {
          for (const v of [h.rmseDefault, h.rmseTuned]) expect(v > 0 && v < 1, `${p.name} ${v}`).toBe(true);
          expect(existsSync(join(out, h.image)) && existsSync(join(out, h.truth))).toBe(true);
        }
      }
      const tuned = 'tuned: gtao' in TUNED_PRESETS ? ['alchemy-ao (tuned: gtao)'] : [];
      expect(run.ours.map((o) => o.name)).toEqual(['alchemy-ao (defaults: GTAO)', 'alchemy-ao (half resolution)', 'alchemy-ao (N = 8)', ...tuned, 'alchemy-ao (Alchemy at the defaults)', 'alchemy-ao (bitmask at the defaults)', 'alchemy-ao (ray-traced, 1 ray)', 'alchemy-ao (ray-traced, 4 rays)']);
      for (const o of run.ours) expect(o.rmse > 0 && o.rmse < 1, o.name).toBe(true);
      expect(existsSync(join(out, run.ours[0]!.image!))).toBe(true);
    } finally {
      rmSync(out, { recursive: true, force: true });
    }
  }, 300_000);
});

describe('npm run study:temporal -- --quick', () => {
  it('measures flicker on every path for every configuration, convergence, the moving object and the cost', async () => {
    const out = mkdtempSync(join(tmpdir(), 'alchemy-ao-temporal-'));
    try {
      await runQuick('study/temporal.ts', out);
      const run = JSON.parse(readFileSync(join(out, 'temporal.json'), 'utf8')) as {
        configs: { label: string }[];
        flicker: { path: string; label: string; rms: number; coverage: number; rmsCreases: number; rmsFaces: number }[];
        still: { technique: string; label: string; rmseReference: number; rmseTruth: number }[];
        moving: { label: string; rmse: number; trailPixels: number }[];
        cost: { label: string; ms: number; passes: Record<string, number> }[];
      };
      expect(run.flicker).toHaveLength(3 * run.configs.length);
      for (const f of run.flicker) {
        expect(f.rms, `${f.path} ${f.label}`).toBeGreaterThan(0);
        expect(f.coverage, `${f.path} ${f.label}`).toBeGreaterThan(0.2);
        // The creases-kept readings count more points, the same frames.
        for (const v of [f.rmsCreases, f.rmsFaces]) expect(v, `${f.path} ${f.label}`).toBeGreaterThan(0);
      }
      // The one property that must hold even on the quick run's tiny frames: accumulation steadies the frame.
      const mean = (label: string) => run.flicker.filter((f) => f.label === label).reduce((a, f) => a + f.rms, 0) / 3;
      expect(mean('temporal')).toBeLessThan(mean('defaults'));
      expect(run.still.map((s) => s.label)).toContain('N = 16, temporal, 8 frames');
      for (const s of run.still) expect(s.rmseTruth > 0 && s.rmseTruth < 1 && s.rmseReference >= 0, JSON.stringify(s)).toBe(true);
      expect(run.moving.map((m) => m.label)).toEqual(['defaults', 'temporal', 'half resolution', 'half resolution, temporal', 'bitmask', 'bitmask, temporal']);
      expect(new Set(run.still.map((s) => s.technique))).toEqual(new Set(['gtao', 'bitmask', 'alchemy', 'raytraced']));
      // The ray tracer's still view averages without limit: 32 frames of 4 rays are closer to the truth than one.
      const traced = (label: string) => run.still.filter((s) => s.technique === 'raytraced' && s.label === label).reduce((a, s) => a + s.rmseTruth, 0);
      expect(traced('4 rays, temporal, 32 frames')).toBeLessThan(traced('4 rays, one frame'));
      for (const m of run.moving) expect(m.rmse > 0 && m.rmse < 1 && m.trailPixels > 0, JSON.stringify(m)).toBe(true);
      expect(run.cost.find((c) => c.label === 'temporal')!.passes).toHaveProperty('temporal');
    } finally {
      rmSync(out, { recursive: true, force: true });
    }
  }, 300_000);
});

describe('npm run study:raytraced -- --quick', () => {
  it('scores the ray tracer and GTAO on the held-out view, one frame and accumulated, and a still view of 32 frames beats one', async () => {
    const out = mkdtempSync(join(tmpdir(), 'alchemy-ao-raytraced-'));
    try {
      await runQuick('study/raytraced.ts', out);
      const run = JSON.parse(readFileSync(join(out, 'raytraced.json'), 'utf8')) as { entries: { label: string }[]; rows: { label: string; rmseTruth: number; truthError: number }[] };
      expect(run.rows.map((r) => r.label)).toEqual(run.entries.map((e) => e.label));
      for (const r of run.rows) expect(r.rmseTruth > 0 && r.rmseTruth < 1 && r.truthError > 0, JSON.stringify(r)).toBe(true);
      const of = (label: string) => run.rows.find((r) => r.label === label)!.rmseTruth;
      expect(of('raytraced, 4 rays, 32 still frames')).toBeLessThan(of('raytraced, 4 rays, one frame'));
      expect(of('raytraced, 4 rays, one frame')).toBeLessThan(of('raytraced, 1 ray, one frame'));
    } finally {
      rmSync(out, { recursive: true, force: true });
    }
  }, 300_000);
});
