/**
 * One folder per technique (src/techniques/names.ts): every technique has its folder with each
 * of its parts and its shader, every folder is a technique or a family, and the settings each
 * technique's folder declares are the ones the schema says that technique reads.
 */
import { existsSync, readdirSync, readFileSync, statSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { repoRoot } from '../../harness/paths.js';
import { defaultParams, schema, techniqueReads, withParams, type ParamName, type Params } from '../../src/params.js';
import { alchemyUniforms } from '../../src/techniques/alchemy/uniforms.js';
import { bitmaskUniforms } from '../../src/techniques/bitmask/uniforms.js';
import { crytekUniforms } from '../../src/techniques/crytek/uniforms.js';
import { gtaoUniforms } from '../../src/techniques/gtao/uniforms.js';
import { raytracedUniforms } from '../../src/techniques/raytraced/uniforms.js';
import { sliceLayout } from '../../src/techniques/slice/layout.js';
import { SCREEN_TECHNIQUES, TECHNIQUE_INFO, TECHNIQUES, type Technique } from '../../src/techniques/names.js';
import { TECHNIQUE_REFERENCES } from '../../src/techniques/references.js';
import { TECHNIQUE_TUNING } from '../../src/techniques/tuning.js';
import { ALCHEMY_SETTINGS } from '../../src/techniques/alchemy/settings.js';
import { CRYTEK_SETTINGS } from '../../src/techniques/crytek/settings.js';
import { GTAO_SETTINGS } from '../../src/techniques/gtao/settings.js';
import { BITMASK_SETTINGS } from '../../src/techniques/bitmask/settings.js';
import { RAYTRACED_SETTINGS } from '../../src/techniques/raytraced/settings.js';

const root = join(repoRoot, 'src/techniques');
const PARTS = ['settings.ts', 'docs.ts', 'uniforms.ts', 'pass.ts', 'reference.ts', 'tuning.ts'];

describe('one folder per technique', () => {
  it('gives every technique its folder with each part, and its shader', () => {
    for (const technique of TECHNIQUES) {
      for (const part of PARTS) expect(existsSync(join(root, technique, part)), `${technique}/${part}`).toBe(true);
      expect(existsSync(join(repoRoot, 'shaders', `${technique}.frag.glsl`)), technique).toBe(true);
    }
  });

  it('has no folder that is neither a technique nor a family', () => {
    const families = new Set(Object.values(TECHNIQUE_INFO).map((info) => info.family as string));
    const folders = readdirSync(root).filter((name) => statSync(join(root, name)).isDirectory());
    for (const folder of folders) expect((TECHNIQUES as readonly string[]).includes(folder) || families.has(folder), folder).toBe(true);
  });

  it("declares in each technique's folder exactly the settings only that technique reads", () => {
    const own = { alchemy: ALCHEMY_SETTINGS, crytek: CRYTEK_SETTINGS, gtao: GTAO_SETTINGS, bitmask: BITMASK_SETTINGS, raytraced: RAYTRACED_SETTINGS };
    for (const technique of TECHNIQUES) {
      const readOnlyByIt = Object.entries(schema).filter(([, spec]) => {
        const readers = (spec as { techniques?: readonly string[] }).techniques;
        return readers?.length === 1 && readers[0] === technique;
      });
      expect(Object.keys(own[technique]).sort(), technique).toEqual(readOnlyByIt.map(([name]) => name).sort());
    }
  });

  it('gives every screen-space technique a reference with formula changes to catch, and a tuning with a variant, axes and its row in the study', () => {
    for (const technique of SCREEN_TECHNIQUES) {
      const tuning = TECHNIQUE_TUNING[technique];
      expect(tuning.variants.length, technique).toBeGreaterThan(0);
      for (const variant of tuning.variants) expect(variant.patch.technique).toBe(technique);
      expect(tuning.axes(false).length, technique).toBeGreaterThan(0);
      expect(tuning.studies(true).some((s) => s.study === 'techniques' && s.label === technique), technique).toBe(true);
      expect(TECHNIQUE_REFERENCES[technique].mutations({ ...Object.fromEntries(Object.entries(schema).map(([k, v]) => [k, v.value])), technique } as never).length, technique).toBeGreaterThanOrEqual(2);
    }
  });

  it("keeps a technique's own render targets, and the temporal stage's, in its folder: no other file of the library, demo or instruments names them", () => {
    const files = (dir: string): string[] =>
      readdirSync(dir).flatMap((name) => {
        const path = join(dir, name);
        return statSync(path).isDirectory() ? files(path) : path.endsWith('.ts') ? [path] : [];
      });
    // A target spec is a name given a format (gl/targets.ts TargetSpec).
    // Each technique's folder, and the temporal stage's (its history), own what they declare.
    const owners = [...TECHNIQUES.map((technique) => ({ technique: technique as string, folder: join(root, technique) })), { technique: 'temporal', folder: join(repoRoot, 'src/temporal') }];
    const owned = owners.flatMap(({ technique, folder }) =>
      files(folder).flatMap((file) => [...readFileSync(file, 'utf8').matchAll(/(\w+): \{\s*format: '/g)].map((m) => ({ technique, folder, name: m[1]! }))),
    );
    // The bitmask's sector masks and the temporal history are their own (the check is not empty).
    expect(owned.map((o) => o.name)).toEqual(expect.arrayContaining(['masks0', 'masks1', 'history0', 'history1']));
    // The tests and the test harness may name one, to see it refused where it is not.
    const outside = ['src', 'demo', 'study', 'bench', 'scripts'].flatMap((dir) => files(join(repoRoot, dir)));
    for (const { technique, folder, name } of owned) {
      const word = new RegExp(`\\b${name}\\b`);
      const naming = outside.filter((file) => !file.startsWith(folder + '/') && word.test(readFileSync(file, 'utf8')));
      expect(naming, `${technique}'s target ${name}`).toEqual([]);
    }
  });

  it("reads, in each estimator's uniforms and layout, only settings the schema says that technique reads (what the panel greys out is unread)", () => {
    const read = (technique: Technique, use: (params: Params) => unknown): string[] => {
      const names = new Set<string>();
      const params = new Proxy(withParams(defaultParams(), { technique }), {
        get(target, key, receiver) {
          if (typeof key === 'string') names.add(key);
          return Reflect.get(target, key, receiver) as unknown;
        },
      });
      use(params);
      return [...names];
    };
    const uses: Record<Technique, (params: Params) => unknown> = {
      alchemy: (p) => alchemyUniforms(p, [0, 0]),
      crytek: (p) => crytekUniforms(p, [0, 0]),
      gtao: (p) => (gtaoUniforms(p, [0, 0], 3, [0, 0]), sliceLayout(p)),
      bitmask: (p) => (bitmaskUniforms(p, 3, [0, 0]), sliceLayout(p)),
      raytraced: (p) => raytracedUniforms(p, 3),
    };
    for (const technique of TECHNIQUES) {
      const names = read(technique, uses[technique]);
      expect(names.length, technique).toBeGreaterThan(0);
      for (const name of names) expect(techniqueReads(name as ParamName, technique), `${technique} reads ${name}`).toBe(true);
    }
    // The check sees a read outside the slice: GTAO's uniforms given to Alchemy would read GTAO's own.
    expect(read('alchemy', (p) => gtaoUniforms(p, [0, 0])).some((name) => !techniqueReads(name as ParamName, 'alchemy'))).toBe(true);
  });

  it('gives the ray tracer its row in the study and nothing to auto-tune (more rays are always closer to the truth)', () => {
    expect(TECHNIQUE_TUNING.raytraced.variants).toEqual([]);
    expect(TECHNIQUE_TUNING.raytraced.studies(true).some((s) => s.study === 'techniques' && s.label === 'raytraced')).toBe(true);
    expect(TECHNIQUES.filter((t) => !(SCREEN_TECHNIQUES as readonly string[]).includes(t))).toEqual(['raytraced']);
  });
});
