/**
 * The package as another app uses it: the AO-only mode in a plain twgl app and AlchemyAOPass in a
 * three.js app (perspective and orthographic), every GL object deleted by dispose, 800 frames of changing settings without a
 * GL error or a growing object count, and nothing user-supplied reaching the page as HTML.
 */
import { describe, expect, inject, it } from 'vitest';
import { installGlCounter, totalLive, type GlLive } from '../../harness/in-page/gl-counter.js';
import { MAX_PENDING_FRAMES } from '../../src/gl/timer.js';
import { openPage } from '../../harness/browser.js';
import { budget } from '../../harness/work-budget.js';
import { useBrowser } from './demo.js';

const session = useBrowser();

async function openExample(example: string, query: string) {
  const { page, problems } = await openPage(session.browser, `${inject('baseUrl')}/examples/${example}/index.html${query}`, { width: 256, height: 256 }, (p) => p.evaluateOnNewDocument(installGlCounter).then(() => undefined));
  await page.waitForFunction(() => 'example' in window, { timeout: 0 });
  return { page, problems };
}

describe('the examples: the AO-only mode in a plain WebGL2 + twgl app (examples/twgl), AlchemyAOPass in a three.js app (examples/three, showing the obscurance)', () => {
  for (const [example, label, query] of [['twgl', 'perspective', ''], ['twgl', 'orthographic', '?ortho'], ['three', 'perspective', '?test&display=ao'], ['three', 'orthographic', '?test&display=ao&ortho']] as const) {
    it(`${example}, ${label}: darkens the room's corner and leaves open floor lit`, async () => {
      const { page, problems } = await openExample(example, query);
      try {
        const result = await page.evaluate(() => {
          const example = (window as unknown as { example: { project(p: number[]): [number, number]; probes: Record<string, number[]>; glError: number } }).example;
          const gl = (document.getElementById('canvas') as HTMLCanvasElement).getContext('webgl2')!;
          const read = (point: number[]) => {
            const [x, y] = example.project(point);
            const pixel = new Uint8Array(4 * 9);
            gl.readPixels(Math.floor(x) - 1, Math.floor(y) - 1, 3, 3, gl.RGBA, gl.UNSIGNED_BYTE, pixel);
            let sum = 0;
            for (let i = 0; i < 9; i++) sum += pixel[i * 4]!;
            return sum / 9 / 255;
          };
          return { corner: read(example.probes.corner!), floor: read(example.probes.openFloor!), glError: example.glError };
        });
        expect(result.glError).toBe(0);
        // The twgl example shows 0.8 * AO, the three example A itself, sRGB-encoded by its output
        // pass (which only raises it): open floor reads at least 0.8 * AO with AO above 0.95 (the pipeline
        // test's bound: the probe lies 1.6 r in front of the back wall, and the screen-space disk of
        // radius r, facing a camera 30 degrees above the floor, reaches 2 r along the floor and
        // so sees the wall's foot), the corner at least 0.8 * 0.15 less.
        expect(result.floor, JSON.stringify(result)).toBeGreaterThan(0.8 * 0.95);
        expect(result.floor - result.corner, JSON.stringify(result)).toBeGreaterThan(0.12);
        // Its dispose deletes everything the package created (the app's own objects remain).
        const before = await page.evaluate(() => (window as unknown as { __glLive(): GlLive }).__glLive());
        await page.evaluate(() => (window as unknown as { example: { dispose(): void } }).example.dispose());
        const after = await page.evaluate(() => (window as unknown as { __glLive(): GlLive }).__glLive());
        expect(totalLive(after)).toBeLessThan(totalLive(before));
        expect(problems.errors).toEqual([]);
      } finally {
        await page.close();
      }
    });
  }
});

describe('take it home: the demo\'s settings as code', () => {
  it('the AlchemyAOPass snippet, pasted into the three.js example, gives its pass the demo\'s settings', async () => {
    const demo = await session.open();
    const chosen = { technique: 'alchemy', sampleSpace: 'hemisphere', samples: 24, radius: 0.4, intensity: 0.3, contrast: 2, filter: 'box', temporal: true, temporalBlend: 0.2 } as const;
    await demo.call('setParams', chosen);
    const snippet = await demo.call<string>('snippet', 'three');
    const { page, problems } = await openExample('three', '?test&display=ao');
    try {
      const configuration = await page.evaluate((code) => {
        const pass = (window as unknown as { example: { pass: { configuration: Record<string, unknown> } } }).example.pass;
        new Function('ao', code)(pass);
        return { ...pass.configuration };
      }, snippet);
      for (const [name, value] of Object.entries(chosen)) expect(configuration[name], `${name} in\n${snippet}`).toEqual(value);
      // The guard band is the full pipeline's alone, and the pass would refuse it: left out.
      expect(snippet).not.toMatch(/guardBand/);
      expect(problems.errors).toEqual([]);
    } finally {
      await page.close();
    }
  });
});

describe('AO-only settings', () => {
  it('sees a patch object changed in place: the next render uses the new value', async () => {
    const demo = await session.open();
    const { before, after, expected, refused, afterRefusal } = await demo.call<{ before: number; after: number; expected: number; refused: string; afterRefusal: number }>('aoOnlyPatchInPlace');
    // r 1 -> 0.1: much less of the room's corners is occluded.
    expect(after - before, JSON.stringify({ before, after, expected })).toBeGreaterThan(0.01);
    expect(after).toBeCloseTo(expected, 6);
    // The guard band is the full pipeline's: the AO-only mode says so and keeps its settings.
    expect(refused).toMatch(/RangeError: alchemy-ao: AOOnly.render setting .guardBand. = 0.1 is the full pipeline.s/);
    expect(afterRefusal).toBeCloseTo(after, 6);
  });
});

describe('AO-only, told the view is still', () => {
  it('averages the ray tracer without limit, as the pipeline does when it sees nothing move; untold or told otherwise, the count stops at 1 / alpha', async () => {
    const demo = await session.open();
    const { untold, still, moving, refused } = await demo.call<{ untold: number; still: number; moving: number; refused: string }>('aoOnlyStill');
    // temporalBlend 0.1: under motion the running mean counts at most 10 frames.
    expect(untold).toBe(10);
    expect(moving).toBe(10);
    // The first frame after the reset has no history to be still against: 23 of the 24 count on.
    expect(still).toBeGreaterThanOrEqual(23);
    expect(refused).toMatch(/TypeError: alchemy-ao: AOOnly.render input 'still' must be true or false/);
  });
});

describe('AO-only without a filter', () => {
  it('hands out obscurance in [0, 1] though the slice estimators raw quadrature passes 1', async () => {
    const demo = await session.open();
    const r = await demo.call<{ technique: string; raw: number; handedOut: number }[]>('aoOnlyUnfiltered');
    for (const { technique, raw, handedOut } of r) {
      // The raw target must pass 1 somewhere, or this would not test the clamp.
      expect(raw, `${technique}: ${JSON.stringify(r)}`).toBeGreaterThan(1);
      expect(handedOut, `${technique}: ${JSON.stringify(r)}`).toBeLessThanOrEqual(1);
    }
  });
});

describe('AO-only with the estimators an app chose at build time (createAOOnlyWith)', () => {
  it('renders what createAOOnly renders with them, and refuses the others with the frame kept', async () => {
    const demo = await session.open();
    const r = await demo.call<{ difference: number; bitmask: string; temporal: string; history: string; afterRefusals: number }>('aoOnlyWith');
    expect(r.difference, JSON.stringify(r)).toBe(0);
    expect(r.bitmask).toMatch(/RangeError: alchemy-ao: AOOnly.render: technique 'bitmask' is not among this frame's estimators \(gtao\): pass its estimator \(e.g. bitmaskEstimator\)/);
    expect(r.temporal).toMatch(/RangeError: alchemy-ao: AOOnly.render: 'temporal' needs temporal accumulation: pass temporalAccumulation/);
    // Without accumulation the history targets are never allocated.
    expect(r.history).toMatch(/RangeError: alchemy-ao: AOOnly.readTarget\('history0'\): no such target/);
    expect(r.afterRefusals).toBe(0);
  });

  it('refuses by name a mesh with an index past its vertices, a GpuScene from another context and a NaN camera, and keeps the frame', async () => {
    const demo = await session.open();
    const r = await demo.call<{ out: Record<string, string>; kept: boolean; error: number }>('carelessScenes');
    expect(r.out.indexPastVertices).toMatch(/^RangeError: .*createGpuScene: mesh 'room': group 0, index 2 is \d+, past its \d+ vertices/);
    expect(r.out.foreignScene).toMatch(/^Error: .*Pipeline\.render: GpuScene 'room' was made on another WebGL context/);
    expect(r.out.nanCamera).toMatch(/^RangeError: .*camera\.view\[12\] is NaN, not a finite number/);
    expect(r.kept).toBe(true);
    expect(r.error).toBe(0);
  });

  it('refuses by name what is not an estimator or temporal accumulation (null, a name, true, a create that returns null), and leaves no GL object behind', async () => {
    const demo = await session.open({}, undefined, (p) => p.evaluateOnNewDocument(installGlCounter).then(() => undefined));
    const r = await demo.call<{ out: Record<string, string>; before: Record<string, number>; after: Record<string, number>; error: number }>('carelessFeatures');
    expect(r.out.nullEstimator).toMatch(/^TypeError: .*features\.estimators\[0\] is null, not an estimator/);
    expect(r.out.nameForEstimator).toMatch(/^TypeError: .*features\.estimators\[0\] is 'gtao', not an estimator \(gtaoEstimator, alchemyEstimator, \.\.\.: the values, not their names\)/);
    expect(r.out.temporalTrue).toMatch(/^TypeError: .*features\.temporal is true, not temporalAccumulation/);
    expect(r.out.createReturnsNull).toMatch(/^TypeError: .*the 'alchemy' estimator's create\(\) returned null, not a pass/);
    expect(r.after, 'every create that failed freed what it made').toEqual(r.before);
    expect(r.error).toBe(0);
  });
});

describe('settings are pushed to the passes, not polled by them', () => {
  it('configures an estimator once per change of settings (a new patch or one changed in place), never per frame, and refuses a pass drawn before it was configured', async () => {
    const demo = await session.open();
    const r = await demo.call<{ configured: number[]; unconfigured: string }>('pushedSettings');
    expect(r.configured).toEqual([0.5, 0.7, 0.9]);
    expect(r.unconfigured).toMatch(/^Error: alchemy-ao: 'gtao' was asked to draw before it was given its settings \(configure\)/);
  });
});

describe('one AO frame: the full pipeline and the AO-only mode run the same code after their inputs', () => {
  it('given the same depth and normals (and motion vectors), both shade with the same obscurance within 1/255, for every technique, with temporal accumulation off and on, at full and half resolution', async () => {
    const demo = await session.open();
    for (const technique of ['gtao', 'alchemy', 'crytek', 'bitmask'] as const) {
      for (const [temporal, frames] of [[false, 1], [true, 4]] as const) {
        for (const resolution of ['full', 'half'] as const) {
          // The one difference, below: the pipeline ORs the bitmask's still view into its masks.
          if (technique === 'bitmask' && temporal && resolution === 'full') continue;
          const label = `${technique}, temporal ${temporal}, ${resolution}`;
          const { max, mean, pipelineMean } = await demo.call<{ max: number; mean: number; pipelineMean: number }>('sameObscurance', { technique, temporal, resolution }, frames);
          // Not a vacuous match: the room's corners are occluded in both.
          expect(pipelineMean, label).toBeLessThan(0.98);
          expect(max, `${label}: mean difference ${mean}`).toBeLessThanOrEqual(1 / 255);
        }
      }
    }
  });

  it('except that the pipeline, which knows nothing moved, keeps the visibility bitmask of a still view from frame to frame, and the AO-only mode does not', async () => {
    const demo = await session.open();
    const { mean, pipelineMean } = await demo.call<{ max: number; mean: number; pipelineMean: number }>('sameObscurance', { technique: 'bitmask', temporal: true, resolution: 'full' }, 8);
    // The pipeline's union of sector masks has grown over the frames; the AO-only mode's frames each start afresh.
    expect(mean, JSON.stringify({ mean, pipelineMean })).toBeGreaterThan(1 / 255);
  });
});

describe('lifetime', () => {
  it('dispose deletes every GL object the pipeline, a scene and the AO-only mode created, and adds no context listener', async () => {
    const demo = await session.open({}, undefined, (p) => p.evaluateOnNewDocument(installGlCounter).then(() => undefined));
    const { before, alive, after, contextListeners } = await demo.call<{ before: GlLive; alive: GlLive; after: GlLive; contextListeners: number }>('lifecycle');
    expect(totalLive(alive)).toBeGreaterThan(totalLive(before) + 20);
    expect(after).toEqual(before);
    expect(contextListeners).toBe(0);
  });

  it('renders 800 frames while every parameter and the size change: no GL error, a flat GL object count', async () => {
    const demo = await session.open({}, { width: 64, height: 64 }, (p) => p.evaluateOnNewDocument(installGlCounter).then(() => undefined));
    // Past frame 250 the count is flat: the 500 frames after it, read every 100, hold it (eight
    // changes of the compile-time settings among them). Each frame costs the CPU renderer tens of
    // milliseconds, and the suite must stay well under its 15 minutes.
    const counts = await demo.call<{ frame: number; live: GlLive }[]>('soak', 800, 7);
    expect(counts.filter((c) => c.frame >= 250).length).toBeGreaterThanOrEqual(5);
    // After the first frames have built what they need, the count does not move; except the
    // GPU timer's query pool, which grows with the GPU's lag up to its bound: MAX_PENDING_FRAMES
    // + 1 frames of at most 8 timed passes (G-buffer, downsample, depth MIP chain, AO, two blur
    // directions, upsample, shading).
    const settled = counts.filter((c) => c.frame >= 250).map((c) => totalLive({ ...c.live, Query: 0 }));
    expect(Math.max(...settled) - Math.min(...settled), JSON.stringify(counts.map((c) => [c.frame, c.live]))).toBe(0);
    for (const c of counts) expect(c.live.Query!).toBeLessThanOrEqual((MAX_PENDING_FRAMES + 1) * 8);
  }, 600_000);
});

describe('safety', () => {
  it('shows file and material names as text, never as HTML', async () => {
    const demo = await session.open();
    const evil = '<img src=x onerror="window.__pwned=1">';
    await demo.call('loadUrl', `/tests/fixtures/${encodeURIComponent(evil)}.obj`);
    const html = await demo.page.evaluate(() => document.getElementById('messages')!.innerHTML);
    expect(html).not.toContain('<img');
    expect(await demo.page.evaluate(() => document.querySelectorAll('#messages img').length)).toBe(0);
    expect(await demo.page.evaluate(() => (window as unknown as { __pwned?: number }).__pwned)).toBeUndefined();
    expect((await demo.call<string[]>('messages')).join()).toContain('<img src=x');
    demo.problems.errors = demo.problems.errors.filter((e) => !/404|img/.test(e));
  });
});

describe('careless and hostile callers', () => {
  it('every bad input the app hands over throws a named error where it is cheap to check, and a good frame follows', async () => {
    const demo = await session.open({}, undefined, (p) => p.evaluateOnNewDocument(installGlCounter).then(() => undefined));
    const { outcomes: o, glError, failures, before, afterFailures } = await demo.call<{ outcomes: Record<string, string>; glError: number; failures: string[]; before: GlLive; afterFailures: GlLive }>('hostileInputs');
    expect(o.good).toBe('no error');
    expect(o.nanProjection).toMatch(/^RangeError: .*input 'projection': entry 5 is NaN/);
    expect(o.zeroHeightProjection).toMatch(/^RangeError: .*'projection': it is singular/);
    expect(o.zeroProjection).toMatch(/^RangeError: .*'projection': it is singular/);
    expect(o.linearDepth).toMatch(/^TypeError: .*input 'depth': is LINEAR-filtered/);
    expect(o.mipmapFilterDepth).toMatch(/^TypeError: .*'depth': has a mipmap minification filter/);
    expect(o.deletedDepth).toMatch(/^TypeError: .*'depth': is not a live texture of this context/);
    expect(o.foreignDepth).toMatch(/^TypeError: .*'depth': is not a live texture of this context/);
    expect(o.colourAsDepth).toMatch(/^TypeError: .*'depth': not a format .*expected a depth texture/);
    expect(o.noStorageDepth).toMatch(/^TypeError: .*'depth': (not a format|it has no storage)/);
    expect(o.byteMotion).toMatch(/^TypeError: .*'motion': must be a float texture/);
    expect(o.linearMotion).toMatch(/^TypeError: .*'motion': is LINEAR-filtered; motion vectors must be NEAREST/);
    expect(o.otherSizeDepth).toMatch(/^TypeError: .*'depth': its size is not the size the AO was created or resized to/);
    expect(o.integerViewZ).toMatch(/^TypeError: .*'depth': is an integer texture/);
    expect(o.byteViewZ).toMatch(/^TypeError: .*'depth': must be a float texture/);
    expect(o.goodAfterBad).toBe('no error');
    expect(o.pipelineZero).toMatch(/^RangeError: .*createPipeline width = 0 must be a whole number of pixels/);
    expect(o.pipelineResizeZero).toMatch(/^RangeError: .*Pipeline\.resize width = 0/);
    expect(o.aoOnlyTooLarge).toMatch(/^RangeError: .*width = \d+ is larger than this context's largest texture \(\d+ pixels\)/);
    expect(o.aoOnlyResizeTooLarge).toMatch(/^RangeError: .*AOOnly\.resize width = \d+ is larger than/);
    expect(o.sizeAfterRefusedResize).toBe('32 x 32');
    expect(o.techniqueFoo).toMatch(/^RangeError: .*'technique' = 'foo' is not one of/);
    expect(o.samples100000).toMatch(/^RangeError: .*'samples' = 100000 is outside/);
    expect(o.nanRadius).toMatch(/^TypeError: .*'radius' must be a number, got NaN/);
    expect(o.missingSetting).toMatch(/^TypeError: .*'filter'/);
    expect(o.inPlaceChange).toMatch(/^RangeError: .*'samples' = 100000/);
    expect(o.goodParams).toBe('no error');
    expect(o.readTargetNope).toMatch(/^RangeError: .*Pipeline\.readTarget\('nope'\): no such colour target \(targets: depth, normal/);
    // The bitmask's integer masks are its pass's own, not the pipeline's targets: refused by name, never read as floats.
    expect(o.readTargetMasks).toMatch(/^RangeError: .*Pipeline\.readTarget\('masks0'\): no such colour target/);
    expect(o.aoOnlyReadTargetNope).toMatch(/^RangeError: .*AOOnly\.readTarget\('nope'\)/);
    expect(o.withParamsUndefined).toMatch(/^TypeError: .*withParams needs a patch object of settings, got undefined/);
    expect(o.sparseAmbient).toMatch(/^TypeError: .*'ambient' must be an \[r, g, b\] array of numbers.*channel 0 is missing/);
    expect(glError).toBe(0);
    expect(o.disposedScene).toMatch(/^DisposedError: .*GpuScene/);
    for (const key of ['pipelineRenderAfterDispose', 'pipelineResizeAfterDispose', 'pipelineReadAfterDispose', 'aoOnlyRenderAfterDispose', 'aoOnlyResizeAfterDispose']) expect(o[key], key).toMatch(/^DisposedError: alchemy-ao: (Pipeline|AOOnly)\.\w+\(\) after (Pipeline|AOOnly)\.dispose\(\)/);
    expect(o.disposeTwice).toBe('no error');
    // Twenty creates that failed half-way left nothing behind.
    expect(failures.every((f) => /framebuffer \[.*\] is not complete: INCOMPLETE_ATTACHMENT/.test(f)), failures.join('\n')).toBe(true);
    expect(afterFailures).toEqual(before);
  });

  it('while the context is lost every create, render and read throws ContextLostError (a read still on its way rejects), and so do objects made before it, once restored', async () => {
    const demo = await session.open();
    const { whileLost, afterRestore, glError } = await demo.call<{ whileLost: Record<string, string>; afterRestore: Record<string, string>; glError: number }>('acrossContextLoss');
    for (const [key, outcome] of Object.entries(whileLost)) expect(outcome, key).toMatch(/^ContextLostError: alchemy-ao: .*the WebGL context is lost/);
    expect(afterRestore.pipelineRender).toMatch(/^ContextLostError: .*Pipeline\.render: this Pipeline was made before the context was lost and restored/);
    expect(afterRestore.aoOnlyRender).toMatch(/^ContextLostError: .*AOOnly\.render: this AOOnly was made before/);
    expect(afterRestore.freshPipeline).toBe('no error');
    expect(glError).toBe(0);
    demo.problems.errors = demo.problems.errors.filter((e) => !/context/i.test(e));
  });
});

describe('reading back without a stall', () => {
  it('readTargetAsync and readObscuranceAsync answer what readTarget and readObscurance answer, bit for bit, for the frame drawn when they were called', async () => {
    const demo = await session.open({}, { width: 96, height: 64 });
    const { equal, secondDiffers, glError } = await demo.call<{ equal: boolean[]; secondDiffers: boolean; glError: number }>('readAsyncAgainstSync');
    // depth, normal, albedo, aoRaw, the obscurance shaded with: float, packed and 8-bit formats.
    expect(equal).toEqual([true, true, true, true, true]);
    // Not vacuous: the frame drawn before the reads were awaited is another view.
    expect(secondDiffers).toBe(true);
    expect(glError).toBe(0);
  });
});

describe('bad input in the browser', () => {
  it('a PLY element with rows but no properties is a ModelError from the parse worker at once (no slower than a good file\'s load), the scene kept', async () => {
    const demo = await session.open();
    // A good PLY through the same path first: its load (a worker's start, the parse, the upload) sets the bound.
    const good = await demo.call<{ results: boolean[]; ms: number }>('loadAtOnce', ['/tests/fixtures/box-binary.ply']);
    expect(good.results).toEqual([true]);
    const before = await demo.call<string>('sceneLabel');
    const { results, ms, liveWorkers } = await demo.call<{ results: boolean[]; ms: number; liveWorkers: number }>('loadAtOnce', ['/tests/fixtures/pad-element.ply']);
    expect(results).toEqual([false]);
    expect(ms, `the good file's load took ${good.ms.toFixed(0)} ms`).toBeLessThan(budget(good.ms, 3, 250));
    expect(liveWorkers).toBe(0);
    expect((await demo.call<string[]>('messages')).join('\n')).toMatch(/error: pad-element\.ply:7: element 'pad' has a bad count '1e300' \(still showing /);
    expect(await demo.call<string>('sceneLabel')).toBe(before);
  });
  it('a load started while another parses abandons it: one parse worker at a time, the last model shown', async () => {
    const demo = await session.open();
    const { results, mostWorkers, liveWorkers } = await demo.call<{ results: boolean[]; mostWorkers: number; liveWorkers: number }>('loadAtOnce', ['/tests/fixtures/box-binary.ply', '/tests/fixtures/box-binary.ply', '/tests/fixtures/box-binary.ply']);
    expect(results).toEqual([false, false, true]);
    expect(mostWorkers).toBe(1);
    expect(liveWorkers).toBe(0);
    expect((await demo.call<string[]>('messages')).join('\n')).not.toMatch(/abandoned/);
    // The abandoned loads' fetches were cancelled on purpose.
    demo.problems.errors = demo.problems.errors.filter((e) => !/requestfailed: .*box-binary\.ply/.test(e));
  });
  it('a missing texture becomes the material colour, with a warning that names it', async () => {
    const demo = await session.open();
    expect(await demo.call('loadUrl', '/tests/fixtures/missing-texture.obj')).toBe(true);
    expect((await demo.call<string[]>('messages')).join('\n')).toMatch(/warning: no-such-texture\.png: texture could not be loaded \(HTTP 404\); using the material colour/);
    await demo.call('setParams', { debugView: 'albedo' });
    const depth = await demo.target('depth');
    const albedo = await demo.target('albedo');
    // The albedo target stores sRGB: Kd (0.2, 0.6, 0.3) encodes to about (0.48, 0.80, 0.58).
    const i = depth.data.findIndex((z, k) => k % 4 === 0 && z < 0);
    expect(i).toBeGreaterThanOrEqual(0);
    expect(albedo.data[i]!).toBeCloseTo(0.48, 1);
    expect(albedo.data[i + 1]!).toBeCloseTo(0.8, 1);
    demo.problems.errors = demo.problems.errors.filter((e) => !/404|no-such-texture/.test(e));
  });
});
