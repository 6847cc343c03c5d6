import { readdirSync, readFileSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { injectDefines, numberLines, resolveIncludes, unrollLoops, UNROLL_LIMIT } from '../../src/gl/include.js';
import { chunks } from '../../src/gl/shaders.js';
import { assembleSource, sameDefines } from '../../src/gl/program.js';
import { debugViewDefines } from '../../src/uniforms.js';
import { DEBUG_VIEWS } from '../../src/params.js';
import { repoRoot } from '../../harness/paths.js';

const shaderDir = join(repoRoot, 'shaders');
const stages = readdirSync(shaderDir).filter((f) => f.endsWith('.glsl'));

describe('the #include resolver', () => {
  it('replaces includes recursively', () => {
    const out = resolveIncludes('a\n#include <x>\nb', { x: 'x1\n#include <y>', y: 'y1' });
    expect(out).toBe('a\nx1\ny1\nb');
  });
  it('throws on an unknown chunk, naming it and the file', () => {
    expect(() => resolveIncludes('#include <nope>', { x: '' }, 'alchemy.frag')).toThrow(/#include <nope> in alchemy\.frag: no such chunk \(known: x\)/);
  });
  it('throws on a cycle', () => {
    expect(() => resolveIncludes('#include <a>', { a: '#include <b>', b: '#include <a>' })).toThrow(/cycle a -> b -> a/);
  });
  it('injects defines right after #version, and only there', () => {
    expect(injectDefines('#version 300 es\nvoid main() {}', { N: 16, ON: true })).toBe('#version 300 es\n#define N 16\n#define ON 1\nvoid main() {}');
    expect(() => injectDefines('precision highp float;\n', { N: 1 })).toThrow(/line 1 must be '#version 300 es'/);
    expect(() => injectDefines('#version 300 es\n', { 'bad-name': 1 })).toThrow(/UPPER_SNAKE_CASE/);
  });
  it('numbers lines for error messages', () => {
    expect(numberLines('a\nb')).toBe('1: a\n2: b');
  });
});

describe('the program slot\'s define check', () => {
  it('rebuilds for a changed, added or removed define, and not for an equal set in another order', () => {
    expect(sameDefines({ A: 1, B: true, C: 'x' }, { C: 'x', A: 1, B: true })).toBe(true);
    expect(sameDefines({}, {})).toBe(true);
    expect(sameDefines({ A: 1 }, { A: 2 })).toBe(false);
    expect(sameDefines({ A: true }, { A: 1 })).toBe(false);
    expect(sameDefines({ A: 1 }, { A: 1, B: 0 })).toBe(false);
    expect(sameDefines({ A: 1, B: 0 }, { A: 1 })).toBe(false);
    expect(sameDefines({ A: 1, B: 0 }, { A: 1, C: 0 })).toBe(false);
  });
});

describe('#pragma unroll', () => {
  const loop = (count: string, body = ' sum += w[i]; ') => `float f() {\n  #pragma unroll\n  for (int i = 0; i < ${count}; i++) {${body}}\n  return sum;\n}`;
  it('writes the loop out once per iteration, with the index a constant', () => {
    const out = unrollLoops(loop('N'), { N: 3 });
    expect(out).not.toMatch(/for|pragma/);
    expect(out.match(/const int i = \d;/g)).toEqual(['const int i = 0;', 'const int i = 1;', 'const int i = 2;']);
    expect(out.match(/sum \+= w\[i\];/g)).toHaveLength(3);
    expect(out.endsWith('\n  return sum;\n}')).toBe(true);
  });
  it('keeps nested braces inside each copy', () => {
    const out = unrollLoops(loop('2', ' if (a) { b(); } '), {});
    expect(out.match(/\{ b\(\); \}/g)).toHaveLength(2);
  });
  it('leaves loops past the limit and loops without the pragma alone', () => {
    expect(unrollLoops(loop('N'), { N: UNROLL_LIMIT + 1 })).toBe(loop('N'));
    const plain = 'for (int i = 0; i < N; i++) { x(); }';
    expect(unrollLoops(plain, { N: 4 })).toBe(plain);
  });
  it('refuses a bound it cannot read and a body that breaks or continues', () => {
    expect(() => unrollLoops(loop('M'), { N: 3 }, 'blur.frag')).toThrow(/blur\.frag: #pragma unroll loop bound 'M'/);
    expect(() => unrollLoops(loop('2', ' if (a) continue; '), {})).toThrow(/must not break or continue/);
  });
});

describe('every shader file', () => {
  it('exists as a chunk or a stage', () => {
    expect(stages.length).toBeGreaterThanOrEqual(6);
    expect(Object.keys(chunks).sort()).toEqual(readdirSync(join(shaderDir, 'chunks')).map((f) => f.replace('.glsl', '')).sort());
  });
  for (const file of stages) {
    it(`${file}: #version on line 1, SHADER_NAME on line 2, a header that says what it implements`, () => {
      const lines = readFileSync(join(shaderDir, file), 'utf8').split('\n');
      expect(lines[0]).toBe('#version 300 es');
      expect(lines[1]).toMatch(/^#define SHADER_NAME [a-z0-9-]+$/);
      expect(lines[2]).toMatch(/^\/\/ \S/);
      // Resolves with real chunks and a define set: no unknown include, version still first.
      const assembled = assembleSource(lines.join('\n'), { SAMPLE_COUNT: 8, TAP_COUNT: 2 }, file);
      expect(assembled.startsWith('#version 300 es\n#define SAMPLE_COUNT 8\n')).toBe(true);
      expect(assembled).not.toMatch(/#include/);
    });
  }
  it('chunks prefix their functions with the chunk name', () => {
    for (const [name, source] of Object.entries(chunks)) {
      const functions = [...source.matchAll(/^\w+\s+(\w+)\s*\(/gm)].map((m) => m[1]);
      expect(functions.length, name).toBeGreaterThan(0);
      for (const fn of functions) expect(fn, name).toMatch(new RegExp(`^${name}_`));
    }
  });
  it("the ray tracer's occluder chunk (shaders/raytraced/occluders.glsl) defines what GTAO's chunk gtao_occluders does, and GTAO includes that chunk once", () => {
    const signatures = (source: string) => [...source.matchAll(/^(\w+\s+\w+\s*\([^)]*\))/gm)].map((m) => m[1]!.replace(/\s+/g, ' ')).sort();
    const replacement = readFileSync(join(shaderDir, 'raytraced/occluders.glsl'), 'utf8');
    expect(signatures(replacement)).toEqual(signatures(chunks.gtao_occluders!));
    expect(readFileSync(join(shaderDir, 'gtao.frag.glsl'), 'utf8').match(/^#include <gtao_occluders>$/gm)).toHaveLength(1);
  });
  it('the shading shader and the schema share one list of debug views', () => {
    const defines = debugViewDefines();
    expect(Object.values(defines)).toEqual(DEBUG_VIEWS.map((_, i) => i));
    const source = readFileSync(join(shaderDir, 'shading.frag.glsl'), 'utf8');
    const used = new Set([...source.matchAll(/\bVIEW_[A-Z_]+\b/g)].map((m) => m[0]));
    expect([...used].sort()).toEqual(Object.keys(defines).sort());
  });
});

describe('the library build strips shader comments', async () => {
  const { stripGlslComments } = await import('../../vite.config.js');
  it('keeps #version first and every line of code, drops every comment', () => {
    for (const file of stages) {
      const source = readFileSync(join(shaderDir, file), 'utf8');
      const stripped = stripGlslComments(source);
      expect(stripped.split('\n')[0]).toBe('#version 300 es');
      expect(stripped).not.toMatch(/\/\/|\/\*/);
      const code = (text: string) => text.split('\n').map((l) => l.replace(/\/\/.*$/, '').trim()).filter(Boolean);
      expect(stripped.split('\n')).toEqual(code(source));
    }
  });
});

describe('the shaders three compiles (shaders/three/)', () => {
  const dir = join(shaderDir, 'three');
  const files = readdirSync(dir).filter((f) => f.endsWith('.glsl'));
  it('are the pre-pass and the composite, each stage', () => {
    expect(files.sort()).toEqual(['composite.frag.glsl', 'composite.vert.glsl', 'prepass.frag.glsl', 'prepass.vert.glsl']);
  });
  for (const file of files) {
    it(`${file}: opens with a header that says what it does, and leaves #version to three`, () => {
      const text = readFileSync(join(dir, file), 'utf8');
      expect(text.split('\n')[0]).toMatch(/^\/\/ alchemy-ao\/three, .+: /);
      expect(text).not.toMatch(/^\s*#version/m);
      expect(text).toMatch(/void main\(\)/);
    });
  }
});
