/**
 * alchemy-ao/three in three.js apps (tests/browser/pages/three-pass.ts): AlchemyAOPass in
 * three's EffectComposer and AlchemyAOPostPass in pmndrs postprocessing's, on the installed
 * three and on the oldest three of the supported range (served by a second Vite server that
 * resolves 'three' to it). Each check is a property of AO or of a well-behaved pass, read from
 * the canvas in linear output:
 * - an open floor keeps its light; the room's inside corner is darker than the floor beside it;
 * - indirect-only: a surface lit by a directional light alone is the same with AO on and off, one
 *   lit by ambient light alone darkens in the corner;
 * - perspective and orthographic cameras, logarithmic and reversed depth buffers;
 * - three's state comes back (a plain render after the pass is unchanged), no GL error, the
 *   composer's next pass still runs, resize, and dispose leaves no GL object behind;
 * - transparent objects neither cast nor receive AO unless asked;
 * - the configuration refuses bad values and keeps the last good one.
 */
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import type { Page } from 'puppeteer';
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import { openPage, startDemoServer, type DemoServer } from '../../harness/browser.js';
import { installGlCounter, type GlLive } from '../../harness/in-page/gl-counter.js';
import { repoRoot } from '../../harness/paths.js';
import { THREE_RANGE } from '../../src/three/webgl-texture.js';
import type { Setup } from './pages/three-pass.js';
import { useBrowser } from './demo.js';

const session = useBrowser();

type Probes = { corner: number; openFloor: number };
interface Api {
  revision: string;
  setup(options: Setup): Promise<void>;
  useComposer(composer: NonNullable<Setup['composer']>): void;
  configure(patch: Record<string, unknown>): string | null;
  probes(patch?: Record<string, unknown>): Probes;
  plain(): number;
  checksum(): number;
  frame(): void;
  glError(): number;
  rayTrace(drop?: boolean): Promise<void>;
  countedFrames(moving: boolean, frames: number): number;
  careless(): string;
  loseAndRestoreContext(): Promise<void>;
  disposeAfterRestore(): void;
  resize(width: number, height: number): void;
  live(): GlLive;
  capabilities(): { logarithmicDepthBuffer: boolean; reversedDepthBuffer: boolean };
  current(name: string): unknown;
  disposePass(): void;
  disposeMaterials(): void;
  warnings(): string[];
  runSnippet(code: string): Promise<{ error?: string; configuration?: Record<string, unknown>; glError?: number }>;
  setDisplayMode(mode: string): void;
  read(probe: string): number;
  sceneHooked(): boolean;
  indirectLifecycle(): Promise<{ diffs: Record<string, number | number[]>; glError: number; baseline: GlLive; after: GlLive }>;
}

/** One page per file: opening it costs more than a setup. */
async function openThreePage(baseUrl: string): Promise<{ page: Page; problems: { errors: string[] }; call: <T>(fn: (api: Api, arg: never) => T | Promise<T>, arg?: unknown) => Promise<T> }> {
  const { page, problems } = await openPage(session.browser, `${baseUrl}/tests/browser/pages/three-pass.html`, { width: 256, height: 256 }, (p) => p.evaluateOnNewDocument(installGlCounter).then(() => undefined));
  await page.waitForFunction(() => 'threePassReady' in window, { timeout: 0 });
  const call = <T>(fn: (api: Api, arg: never) => T | Promise<T>, arg?: unknown) =>
    page.evaluate(
      // The function travels as text and runs against the page's API.
      (source, a) => new Function('api', 'arg', `return (${source})(api, arg);`)((window as unknown as { threePass: Api }).threePass, a) as T,
      fn.toString(),
      arg as never,
    ) as Promise<T>;
  return { page, problems, call };
}

/** The AO a probe shows: its light with AO over its light without (the pass's 'off' display). */
async function aoAt(call: Awaited<ReturnType<typeof openThreePage>>['call'], patch: Record<string, unknown> = {}): Promise<Probes & { on: Probes; off: Probes }> {
  const { on, off } = await call((api, p: Record<string, unknown>) => ({ on: api.probes({ ...p, displayMode: 'combined' }), off: api.probes({ displayMode: 'off' }) }), patch);
  return { corner: on.corner / off.corner, openFloor: on.openFloor / off.openFloor, on, off };
}

function suite(label: string, composers: NonNullable<Setup['composer']>[], serve: () => { url: string }, full: boolean, revision?: string) {
  describe(label, () => {
    let opened: Awaited<ReturnType<typeof openThreePage>>;
    beforeAll(async () => {
      opened = await openThreePage(serve().url);
      if (revision) expect(await opened.call((api) => api.revision), 'the three the page runs on').toBe(revision);
    });
    afterAll(async () => {
      await opened?.page.close();
      expect(opened?.problems.errors ?? [], 'page errors').toEqual([]);
    });

    for (const composer of composers) {
      describe(`${composer === 'three' ? "three's EffectComposer (AlchemyAOPass)" : "pmndrs postprocessing's EffectComposer (AlchemyAOPostPass)"}`, () => {
        // Every setup below builds this composer unless it names one.
        beforeAll(() => opened.call((api, c: NonNullable<Setup['composer']>) => api.useComposer(c), composer));
        it('multiply: an open floor stays within 0.02 of unoccluded; the inside corner is darker than the floor beside it', async () => {
          await opened.call((api, c: Setup['composer']) => api.setup({ composer: c }), composer);
          const ao = await aoAt(opened.call);
          expect(ao.off.openFloor, 'lit enough to read').toBeGreaterThan(0.3);
          expect(ao.openFloor, JSON.stringify(ao)).toBeGreaterThan(0.98);
          expect(ao.corner, JSON.stringify(ao)).toBeLessThan(ao.openFloor - 0.2);
          expect(await opened.call((api) => api.glError())).toBe(0);
        });

        it('indirect-only: direct light alone is the same with AO on and off; ambient light alone darkens the corner', async () => {
          await opened.call((api, c: Setup['composer']) => api.setup({ composer: c, lights: 'directional', configuration: { mode: 'indirect' } }), composer);
          const direct = await aoAt(opened.call, { mode: 'indirect' });
          expect(direct.off.corner, 'the sun reaches the corner').toBeGreaterThan(0.1);
          expect(Math.abs(direct.on.corner - direct.off.corner), JSON.stringify(direct)).toBeLessThanOrEqual(1 / 255);
          expect(Math.abs(direct.on.openFloor - direct.off.openFloor), JSON.stringify(direct)).toBeLessThanOrEqual(1 / 255);
          // The post-process darkens the same sunlit corner: the difference the mode makes.
          const multiplied = await aoAt(opened.call, { mode: 'multiply' });
          expect(multiplied.corner, JSON.stringify(multiplied)).toBeLessThan(0.8);
          await opened.call((api, c: Setup['composer']) => api.setup({ composer: c, lights: 'ambient', configuration: { mode: 'indirect' } }), composer);
          const ambient = await aoAt(opened.call, { mode: 'indirect' });
          expect(ambient.corner, JSON.stringify(ambient)).toBeLessThan(0.8);
          expect(ambient.openFloor, JSON.stringify(ambient)).toBeGreaterThan(0.98);
          // Where ambient light is all the light there is, darkening it alone is the post-process.
          const ambientMultiplied = await aoAt(opened.call, { mode: 'multiply' });
          expect(Math.abs(ambient.corner - ambientMultiplied.corner), JSON.stringify({ ambient, ambientMultiplied })).toBeLessThan(0.02);
        });

        it('temporal: a still camera settles (the corner changes while the history fills, then holds), floor and corner as without', async () => {
          await opened.call((api, c: Setup['composer']) => api.setup({ composer: c, configuration: { temporal: true } }), composer);
          const corners = await opened.call((api) => Array.from({ length: 24 }, () => api.probes({ temporal: true, displayMode: 'combined' }).corner));
          expect(Math.max(...corners.slice(0, 4)) - Math.min(...corners.slice(0, 4)), JSON.stringify(corners)).toBeGreaterThan(0);
          expect(Math.abs(corners[23]! - corners[22]!), JSON.stringify(corners)).toBeLessThanOrEqual(2 / 255);
          const ao = await aoAt(opened.call, { temporal: true });
          expect(ao.openFloor, JSON.stringify(ao)).toBeGreaterThan(0.98);
          expect(ao.corner, JSON.stringify(ao)).toBeLessThan(ao.openFloor - 0.2);
          expect(await opened.call((api) => api.glError())).toBe(0);
        });

        it('draws a mesh whose userData is null and one whose material list holds a null, as three does, in both modes', async () => {
          await opened.call((api, c: Setup['composer']) => api.setup({ composer: c }), composer);
          expect(await opened.call((api) => api.careless())).toBe('no error');
          expect(await opened.call((api) => api.glError())).toBe(0);
        });

        it("raytraced, given the BVH of the scene's meshes (objectGeometry): an open floor stays lit, the corner is darker, and dropping the ray scene leaves none of its GL objects", async () => {
          await opened.call((api, c: Setup['composer']) => api.setup({ composer: c }), composer);
          const baseline = await opened.call((api) => (api.frame(), api.live()));
          await opened.call((api) => api.rayTrace());
          const ao = await aoAt(opened.call, { technique: 'raytraced' });
          expect(ao.openFloor, JSON.stringify(ao)).toBeGreaterThan(0.95);
          expect(ao.corner, JSON.stringify(ao)).toBeLessThan(ao.openFloor - 0.2);
          expect(await opened.call((api) => api.glError())).toBe(0);
          // Back to GTAO and the ray scene dropped: its textures and its pass's program are gone.
          expect(await opened.call((api) => (api.configure({ technique: 'gtao' }), api.rayTrace(true), api.frame(), api.live()))).toEqual(baseline);
        });

        it.runIf(composer === 'three')('raytraced with temporal: a still scene is averaged without limit (the history counts every frame), a moving one at 1 / alpha', async () => {
          await opened.call((api, c: Setup['composer']) => api.setup({ composer: c }), composer);
          await opened.call((api) => api.rayTrace());
          const still = await opened.call((api) => api.countedFrames(false, 20));
          const moving = await opened.call((api) => api.countedFrames(true, 20));
          await opened.call((api) => api.rayTrace(true));
          // temporalBlend 0.1: motion caps the count at 10; the first frame after the reset is not yet still.
          expect(moving).toBe(10);
          expect(still).toBeGreaterThanOrEqual(19);
        });

        it('the composer runs its next pass on our output (an inverting pass after ours)', async () => {
          await opened.call((api, c: Setup['composer']) => api.setup({ composer: c, invertAfter: true }), composer);
          const inverted = await opened.call((api) => api.probes({ displayMode: 'combined' }));
          await opened.call((api, c: Setup['composer']) => api.setup({ composer: c }), composer);
          const direct = await opened.call((api) => api.probes({ displayMode: 'combined' }));
          expect(Math.abs(inverted.corner - (1 - direct.corner)), JSON.stringify({ inverted, direct })).toBeLessThanOrEqual(2 / 255);
          expect(Math.abs(inverted.openFloor - (1 - direct.openFloor)), JSON.stringify({ inverted, direct })).toBeLessThanOrEqual(2 / 255);
        });
        it("hands three its state back: three's own render of the scene after the pass equals the one before", async () => {
          const { before, after, glError } = await opened.call(async (api) => {
            await api.setup({ lights: 'both', textured: true });
            const before = api.plain();
            api.probes({ mode: 'multiply', displayMode: 'combined' });
            api.probes({ mode: 'indirect', displayMode: 'split' });
            api.probes({ mode: 'multiply', displayMode: 'ao' });
            return { before, after: api.plain(), glError: api.glError() };
          });
          expect(glError).toBe(0);
          expect(after).toBe(before);
          // Inside the pass too: its frame after the AO samples the app's texture, not one of ours.
          const ao = await aoAt(opened.call);
          expect(ao.openFloor, JSON.stringify(ao)).toBeGreaterThan(0.98);
        });

        it('orthographic camera: the same floor and corner', async () => {
          await opened.call((api) => api.setup({ camera: 'orthographic' }));
          const ao = await aoAt(opened.call);
          expect(ao.openFloor, JSON.stringify(ao)).toBeGreaterThan(0.98);
          expect(ao.corner, JSON.stringify(ao)).toBeLessThan(ao.openFloor - 0.2);
        });

        if (!full) return;

        for (const depth of ['logarithmicDepthBuffer', 'reversedDepthBuffer'] as const) {
          it(`${depth}: the same AO as a standard depth buffer`, async () => {
            await opened.call((api) => api.setup({}));
            const standard = await aoAt(opened.call);
            await opened.call((api, d: string) => api.setup({ [d]: true }), depth);
            const capabilities = await opened.call((api) => api.capabilities());
            // three turns a reversed depth buffer on only where EXT_clip_control exists: SwiftShader has it.
            expect(capabilities[depth], 'three has it on').toBe(true);
            const ao = await aoAt(opened.call);
            expect(Math.abs(ao.corner - standard.corner), JSON.stringify({ ao, standard })).toBeLessThan(0.02);
            expect(ao.openFloor, JSON.stringify(ao)).toBeGreaterThan(0.98);
          });
        }

        it('skinned, instanced and morphed meshes occlude where three draws them (the pre-pass uses their transforms)', async () => {
          const floor: Record<string, number> = {};
          for (const kind of ['mesh', 'instanced', 'morphed', 'skinned'] as const) {
            await opened.call((api, k: Setup['neighbour']) => api.setup({ neighbour: k }), kind);
            floor[kind] = (await aoAt(opened.call)).openFloor;
          }
          expect(floor.mesh, JSON.stringify(floor)).toBeLessThan(0.9);
          for (const kind of ['instanced', 'morphed', 'skinned']) expect(Math.abs(floor[kind]! - floor.mesh!), `${kind}: ${JSON.stringify(floor)}`).toBeLessThan(0.02);
        });

        it('resize: AO at the new size, corner and floor as before, no GL error', async () => {
          await opened.call((api) => api.setup({}));
          const before = await aoAt(opened.call);
          await opened.call((api) => api.resize(200, 150));
          const after = await aoAt(opened.call);
          expect(after.openFloor, JSON.stringify(after)).toBeGreaterThan(0.98);
          expect(after.corner, JSON.stringify({ before, after })).toBeLessThan(after.openFloor - 0.2);
          expect(await opened.call((api) => api.glError())).toBe(0);
        });

        it('a lost and restored context: nothing drawn while lost, the same AO after, no GL error', async () => {
          await opened.call((api) => api.setup({}));
          const before = await aoAt(opened.call);
          await opened.call((api) => api.loseAndRestoreContext());
          const after = await aoAt(opened.call);
          expect(Math.abs(after.corner - before.corner), JSON.stringify({ before, after })).toBeLessThan(0.01);
          expect(after.openFloor).toBeGreaterThan(0.98);
          expect(await opened.call((api) => api.glError())).toBe(0);
          await opened.call((api) => api.disposeAfterRestore());
        });

        it('transparent objects neither cast nor receive AO unless asked (configuration.transparent)', async () => {
          // A fully transparent upright panel behind the open-floor probe: drawn, it changes nothing.
          await opened.call((api) => api.setup({}));
          const without = await aoAt(opened.call);
          await opened.call((api) => api.setup({ transparentSlab: true }));
          const ignored = await aoAt(opened.call);
          expect(Math.abs(ignored.on.openFloor - without.on.openFloor), JSON.stringify({ ignored, without })).toBeLessThanOrEqual(1 / 255);
          const asOpaque = await aoAt(opened.call, { transparent: true });
          expect(asOpaque.openFloor, JSON.stringify(asOpaque)).toBeLessThan(ignored.openFloor - 0.05);
        });

        it('warns once on the console when a RenderPass sits in front of the pass, never without one, and gives the scene its onBeforeRender back', async () => {
          const run = (first: boolean) =>
            opened.call(async (api, f: boolean) => {
              await api.setup({ renderPassFirst: f });
              api.warnings();
              for (let i = 0; i < 6; i++) api.frame();
              return { warnings: api.warnings(), hooked: api.sceneHooked() };
            }, first);
          const withRenderPass = await run(true);
          expect(withRenderPass.warnings.filter((w) => /RenderPass/.test(w)), JSON.stringify(withRenderPass)).toHaveLength(1);
          expect(withRenderPass.hooked).toBe(false);
          const without = await run(false);
          expect(without.warnings, JSON.stringify(without)).toEqual([]);
          expect(without.hooked).toBe(false);
        });

        it('strength and color act under every technique: A^2 at strength 2, white with a white colour', async () => {
          await opened.call((api) => api.setup({}));
          const ao = await opened.call((api) => ({ one: api.probes({ displayMode: 'ao' }), two: api.probes({ strength: 2 }), white: api.probes({ strength: 1, color: [1, 1, 1] }) }));
          expect(Math.abs(ao.two.corner - ao.one.corner ** 2), JSON.stringify(ao)).toBeLessThan(0.02);
          expect(ao.one.corner, JSON.stringify(ao)).toBeLessThan(0.8);
          expect(ao.white.corner, JSON.stringify(ao)).toBeGreaterThan(0.99);
          // Indirect mode raises the term three's materials read to the same power.
          await opened.call((api) => api.setup({ configuration: { mode: 'indirect' } }));
          const one = await aoAt(opened.call, { mode: 'indirect' });
          const two = await aoAt(opened.call, { mode: 'indirect', strength: 2 });
          expect(Math.abs(two.corner - one.corner ** 2), JSON.stringify({ one, two })).toBeLessThan(0.03);
        });

        it('alpha-tested cut-outs occlude only where they are solid', async () => {
          const floor: Record<string, number> = {};
          for (const kind of [undefined, 'cutoutClear', 'cutoutSolid', 'mesh'] as const) {
            await opened.call((api, k: Setup['neighbour']) => api.setup({ ...(k ? { neighbour: k } : {}) }), kind);
            floor[kind ?? 'none'] = (await aoAt(opened.call)).openFloor;
          }
          expect(Math.abs(floor.cutoutClear! - floor.none!), JSON.stringify(floor)).toBeLessThan(0.02);
          expect(Math.abs(floor.cutoutSolid! - floor.mesh!), JSON.stringify(floor)).toBeLessThan(0.02);
          expect(floor.cutoutSolid!, JSON.stringify(floor)).toBeLessThan(0.9);
        });

        it('per object (userData): cannotCastAO occludes nothing, cannotReceiveAO occludes but takes none, treatAsOpaque makes a transparent object cast', async () => {
          const floorWith = async (setup: Setup, patch: Record<string, unknown> = {}) => {
            await opened.call((api, o: Setup) => api.setup(o), setup);
            return aoAt(opened.call, patch);
          };
          const none = await floorWith({});
          const block = await floorWith({ neighbour: 'mesh' });
          const notCasting = await floorWith({ neighbour: 'mesh', neighbourUserData: { cannotCastAO: true } });
          const notReceiving = await floorWith({ neighbour: 'mesh', neighbourUserData: { cannotReceiveAO: true } });
          const report = JSON.stringify({ none, block, notCasting, notReceiving });
          expect(Math.abs(notCasting.openFloor - none.openFloor), report).toBeLessThan(0.02);
          expect(Math.abs(notReceiving.openFloor - block.openFloor), report).toBeLessThan(0.02);
          for (const mode of ['multiply', 'indirect'] as const) {
            const room = await floorWith({ configuration: { mode }, roomUserData: { cannotReceiveAO: true } }, { mode });
            expect(room.corner, `${mode}: ${JSON.stringify(room)}`).toBeGreaterThan(0.99);
          }
          const ignored = await floorWith({ transparentSlab: true });
          const opaque = await floorWith({ transparentSlab: true, slabUserData: { treatAsOpaque: true } });
          expect(opaque.openFloor, JSON.stringify({ ignored, opaque })).toBeLessThan(ignored.openFloor - 0.05);
          expect(await opened.call((api) => api.glError())).toBe(0);
        });

        it('indirect survives the lifecycle: mode switched back 5 times, the pass disposed and made again 5 times, two passes over one scene, a material replaced and recompiled: each frame a fresh pass\'s, no GL error, no GL object left over', async () => {
          await opened.call((api) => api.setup({ lights: 'both', configuration: { mode: 'indirect' } }));
          const { diffs, glError, baseline, after } = await opened.call((api) => api.indirectLifecycle());
          for (const [what, values] of Object.entries(diffs)) for (const d of [values].flat()) expect(d, `${what}: ${JSON.stringify(diffs)}`).toBeLessThanOrEqual(1);
          expect(glError).toBe(0);
          expect(after).toEqual(baseline);
        });

        for (const mode of ['multiply', 'indirect'] as const) {
          it(`dispose (${mode}) deletes every GL object the pass created`, async () => {
            const { baseline, alive, after } = await opened.call(async (api, m: string) => {
              await api.setup({ lights: 'both' });
              api.plain();
              const baseline = api.live();
              api.probes({ mode: m, displayMode: 'combined' });
              api.probes({ mode: m, displayMode: 'split' });
              const alive = api.live();
              api.disposePass();
              // A patched material keeps the program three compiled for it until the material goes:
              // release the app's materials and draw again, so each has only its own program back.
              api.disposeMaterials();
              api.plain();
              return { baseline, alive, after: api.live() };
            }, mode);
            expect(Object.values(alive).reduce((a, b) => a + b, 0)).toBeGreaterThan(Object.values(baseline).reduce((a, b) => a + b, 0) + 5);
            expect(after).toEqual(baseline);
          });
        }
      });
    }

    it("the README's diff from N8AO: N8AO's example runs with N8AO, and with the diff applied runs here, each setting where N8AO put it", async () => {
      const readme = readFileSync(join(repoRoot, 'README.md'), 'utf8');
      const diff = /```diff\n([\s\S]*?)```/.exec(readme)![1]!;
      // One side of the diff, as code an app runs (its imports are the page's).
      const side = (keep: string) => diff.split('\n').filter((l) => l[0] === ' ' || l[0] === keep).map((l) => l.slice(1)).filter((l) => !/^import /.test(l)).join('\n');
      await opened.call((api) => api.setup({ composer: 'three' }));
      const n8ao = await opened.call((api, code: string) => api.runSnippet(code), side('-'));
      expect(n8ao.error, side('-')).toBeUndefined();
      const ours = await opened.call((api, code: string) => api.runSnippet(code), side('+'));
      expect(ours.error, side('+')).toBeUndefined();
      expect(ours.glError).toBe(0);
      expect(ours.configuration).toMatchObject({ radius: 2, range: 1, strength: 5, color: [0, 0, 0], samples: 16, displayMode: 'split' });
    });

    it('setDisplayMode takes N8AO\'s names: No AO is the frame without AO, AO the obscurance', async () => {
      await opened.call((api) => api.setup({ composer: 'three' }));
      const result = await opened.call((api) => {
        api.setDisplayMode('No AO');
        api.frame();
        const noAO = api.read('corner');
        const off = api.probes({ displayMode: 'off' }).corner;
        api.setDisplayMode('AO');
        api.frame();
        const ao = api.read('corner');
        const expected = api.probes({ displayMode: 'ao' }).corner;
        return { noAO, off, ao, expected };
      });
      expect(result.noAO).toBe(result.off);
      expect(result.ao).toBe(result.expected);
    });

    it('refuses a bad setting with an error that names it, and keeps the last good value', async () => {
      await opened.call((api) => api.setup({ composer: 'three' }));
      const result = await opened.call((api) => ({
        radius: api.configure({ radius: -1 }),
        after: api.current('radius'),
        n8ao: api.configure({ aoRadius: 2 }),
        mode: api.configure({ mode: 'indirectt' }),
        technique: api.configure({ technique: 'hbao' }),
        good: api.configure({ radius: 0.5, technique: 'alchemy' }),
        now: [api.current('radius'), api.current('technique')],
      }));
      expect(result.radius).toMatch(/'radius' = -1 is outside \(0, inf\)/);
      expect(result.after).toBe(1);
      expect(result.n8ao).toMatch(/no setting 'aoRadius' \(N8AO's name; here: radius/);
      expect(result.mode).toMatch(/configuration\.mode = "indirectt" is not one of 'multiply', 'indirect'/);
      expect(result.technique).toMatch(/technique/);
      expect(result.good).toBeNull();
      expect(result.now).toEqual([0.5, 'alchemy']);
    });
  });
}

let oldest: DemoServer | undefined;
const OLDEST = 'three-r180';

suite('alchemy-ao/three on the installed three', ['three', 'pmndrs'], () => ({ url: inject('baseUrl') }), true);

describe(`the oldest three of the range (${THREE_RANGE})`, () => {
  beforeAll(async () => {
    oldest = await startDemoServer([], { alias: [{ find: /^three(\/.*)?$/, replacement: `${OLDEST}$1` }] });
  });
  afterAll(async () => {
    await oldest?.close();
  });
  it(`is what ${OLDEST} in package.json installs`, async () => {
    const { readFileSync } = await import('node:fs');
    const manifest = JSON.parse(readFileSync(new URL('../../package.json', import.meta.url), 'utf8')) as { devDependencies: Record<string, string>; peerDependencies: Record<string, string> };
    const version = /npm:three@(\d+\.\d+\.\d+)$/.exec(manifest.devDependencies[OLDEST] ?? '')?.[1];
    expect(THREE_RANGE.startsWith(`>=${version}`)).toBe(true);
    expect(manifest.peerDependencies.three).toBe(THREE_RANGE);
  });
  suite(`on ${OLDEST}`, ['three', 'pmndrs'], () => ({ url: oldest!.url }), false, '180');
});
