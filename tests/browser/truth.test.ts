/**
 * The demo's "trace the truth" (demo/truth.ts): the ray-traced AO of the study, for the view on
 * screen. Its final pass is the study's truth for that view (the same tracer, rays and seed, at
 * the same points); tuning against it never ends further from it; the page keeps drawing while it
 * traces; moving the camera abandons it.
 */
import { describe, expect, inject, it } from 'vitest';
import { openPage } from '../../harness/browser.js';
import { rmse } from '../../harness/metrics.js';
import { groundTruth } from '../../harness/truth/reference.js';
import { buildRoom } from '../../src/scene/builtin.js';
import { base64ToBytes } from '../../harness/in-page/encode.js';
import { useBrowser } from './demo.js';

const session = useBrowser();
const floats = (base64: string) => new Float32Array(base64ToBytes(base64).slice().buffer);

describe('trace the truth', () => {
  it("for the room's default view, its final pass is the study's ray-traced truth for that view (RMSE under 0.005), after a quicker preview, and its RMSE is ours against it", async () => {
    // At 128 x 96: the study's tracer is the same at any size, and a quarter of the points trace in a quarter of the time.
    const demo = await session.open({}, { width: 128, height: 96 });
    const traced = await demo.call<{ width: number; height: number; stride: number; rays: number; rmse: number; truth: string; ours: string; passes: { rays: number; rmse: number; ms: number }[] }>('traceTruth');
    expect([traced.width, traced.height, traced.stride, traced.rays]).toEqual([128, 96, 1, 256]);
    expect(traced.passes.map((p) => p.rays)).toEqual([16, 256]);
    expect(traced.passes[0]!.ms).toBeLessThan(traced.passes[1]!.ms);
    const depth = await demo.target('depth');
    const normal = await demo.target('normal');
    const { view, projection } = await demo.call<{ view: number[]; projection: number[] }>('camera');
    const { radius } = await demo.call<{ radius: number }>('params');
    const study = await groundTruth({ depth, normal, view, projection }, buildRoom(), { radius, rays: 256, seed: 1 });
    const truth = floats(traced.truth);
    expect(rmse(study.ao, truth), 'against the study').toBeLessThan(0.005);
    expect(traced.rmse).toBeCloseTo(rmse(study.ao, floats(traced.ours)), 4);
    // Not vacuous: the room's corners are occluded, and ours is not the truth.
    expect(truth.filter((v) => v < 0.7).length).toBeGreaterThan(100);
    expect(traced.rmse).toBeGreaterThan(0.01);
    // Tune for this view: the study's grid for GTAO, scored against that truth; the frame's own
    // settings are a candidate, so the result is at least as close as the defaults.
    const tuned = await demo.call<{ before: number; rmse: number; scored: number; params: Record<string, unknown> }>('tuneForView');
    expect(tuned.before).toBeCloseTo(traced.rmse, 6);
    expect(tuned.scored).toBeGreaterThan(20);
    expect(tuned.rmse).toBeLessThanOrEqual(tuned.before);
    expect(tuned.params.technique).toBe('gtao');
  });

  it('keeps the page drawing while it reads the frame back and traces (frames as often as when idle, no stall as long as the trace), shows the difference and the RMSE, and abandons the trace when the camera moves', async () => {
    const { page, problems } = await openPage(session.browser, `${inject('baseUrl')}/?scene=room`, { width: 256, height: 256 });
    try {
      await page.waitForFunction(() => (document.getElementById('hud')?.textContent ?? '').includes(' fps'), { timeout: 0 });
      const hud = () => page.evaluate(() => document.getElementById('hud')!.textContent ?? '');
      // A few seconds after the page opened, as a person would press T: the tracer's workers load
      // the ray tracer once the page is idle (a press before that starts them, and waits for them).
      await new Promise((resolve) => setTimeout(resolve, 4000));
      // The page's own frame gaps while idle, then every gap from the key press to the final pass:
      // the readbacks (which do not stall), the workers' tracing (the still view is not redrawn
      // meanwhile), and each pass's overlay. What the code guarantees is held, not a wall-clock
      // budget (a busy machine slows every frame alike): frames keep coming at about the idle
      // rate, and no one stall lasts a good part of the trace, as a trace or a readback on the
      // main thread would. docs/testing.md gives the gaps measured on a quiet machine.
      const { idle, gaps, traceMs } = await page.evaluate(
        () =>
          new Promise<{ idle: number[]; gaps: number[]; traceMs: number }>((resolve) => {
            const idle: number[] = [];
            const gaps: number[] = [];
            let last = performance.now();
            let started = 0;
            const frame = (now: number) => {
              if (!started) {
                idle.push(now - last);
                last = now;
                if (idle.length < 30) return requestAnimationFrame(frame);
                started = now;
                window.dispatchEvent(new KeyboardEvent('keydown', { key: 't' }));
                return requestAnimationFrame(frame);
              }
              gaps.push(now - last);
              last = now;
              if (/truth \(256 rays/.test(document.getElementById('hud')!.textContent ?? '')) resolve({ idle, gaps, traceMs: now - started });
              else requestAnimationFrame(frame);
            };
            requestAnimationFrame(frame);
          }),
      );
      const median = (values: number[]) => [...values].sort((a, b) => a - b)[Math.floor(values.length / 2)]!;
      const longest = Math.max(...gaps);
      const report = `idle median ${median(idle).toFixed(0)} ms; trace ${traceMs.toFixed(0)} ms, ${gaps.length} frames, median ${median(gaps).toFixed(0)} ms, longest ${longest.toFixed(0)} ms`;
      expect(gaps.length, report).toBeGreaterThan(20);
      expect(median(gaps), report).toBeLessThanOrEqual(4 * Math.max(median(idle), 17));
      expect(longest, report).toBeLessThan(traceMs / 4);
      expect(await hud()).toMatch(/truth \(256 rays, [\d.]+ s\): RMSE 0\.\d{4}/);
      expect(await page.evaluate(() => getComputedStyle(document.getElementById('truth')!).display)).toBe('block');
      const rmseShown = await page.evaluate(() => ([...document.querySelectorAll('.lil-gui .lil-controller')].find((c) => c.querySelector('.lil-name')?.textContent === 'RMSE')!.querySelector('input') as HTMLInputElement).value);
      expect(rmseShown).toMatch(/^0\.\d{4}$/);
      // Trace again, then move the camera: the trace is dropped and the frame shows again.
      await page.evaluate(() => window.dispatchEvent(new KeyboardEvent('keydown', { key: 't' })));
      // The wheel on the canvas itself (the panel covers most of a page this small).
      await page.evaluate(() => document.getElementById('canvas')!.dispatchEvent(new WheelEvent('wheel', { deltaY: 200, bubbles: true, cancelable: true })));
      await page.waitForFunction(() => /view changed/.test(document.getElementById('hud')!.textContent ?? ''), { timeout: 0 });
      expect(await page.evaluate(() => getComputedStyle(document.getElementById('truth')!).display)).toBe('none');
      expect(problems.errors).toEqual([]);
    } finally {
      await page.close();
    }
  });
});
