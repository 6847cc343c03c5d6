/**
 * GLSL source assembly: `#include <name>` resolution and #define injection. Pure string work, so
 * it is unit-tested in Node; src/gl/program.ts hands the result to WebGL.
 */

const INCLUDE = /^[ \t]*#include[ \t]+<([\w./-]+)>[ \t]*$/gm;

/**
 * Replaces every `#include <name>` line with `chunks[name]`, recursively.
 * @throws Error naming the chunk and the file that asked for it, for an unknown chunk or a cycle.
 */
export function resolveIncludes(source: string, chunks: Readonly<Record<string, string>>, from = 'shader', stack: string[] = []): string {
  return source.replace(INCLUDE, (_line, name: string) => {
    if (!Object.prototype.hasOwnProperty.call(chunks, name)) {
      throw new Error(`#include <${name}> in ${from}: no such chunk (known: ${Object.keys(chunks).sort().join(', ') || 'none'})`);
    }
    if (stack.includes(name)) throw new Error(`#include <${name}> in ${from}: include cycle ${[...stack, name].join(' -> ')}`);
    return resolveIncludes(chunks[name]!, chunks, name, [...stack, name]);
  });
}

export type Defines = Readonly<Record<string, number | boolean | string>>;

/**
 * Puts `#define NAME value` lines right after the first line, which must be `#version 300 es`
 * (WebGL rejects anything before it). Booleans become 1 / 0.
 */
export function injectDefines(source: string, defines: Defines, from = 'shader'): string {
  const newline = source.indexOf('\n');
  const first = (newline < 0 ? source : source.slice(0, newline)).trim();
  if (first !== '#version 300 es') throw new Error(`${from}: line 1 must be '#version 300 es', found '${first}'`);
  const lines = Object.entries(defines).map(([name, value]) => {
    if (!/^[A-Z_][A-Z0-9_]*$/.test(name)) throw new Error(`${from}: define name '${name}' is not UPPER_SNAKE_CASE`);
    const text = typeof value === 'boolean' ? (value ? '1' : '0') : String(value);
    return `#define ${name} ${text}`;
  });
  if (lines.length === 0) return source;
  return `${first}\n${lines.join('\n')}\n${source.slice(newline + 1)}`;
}

/** Prefixes each line with its number, for compile errors a reader can match to the source. */
export function numberLines(source: string): string {
  const lines = source.split('\n');
  const width = String(lines.length).length;
  return lines.map((line, i) => `${String(i + 1).padStart(width, ' ')}: ${line}`).join('\n');
}

/** Loops longer than this stay loops: unrolled N = 576 reference kernels would take minutes to compile. */
export const UNROLL_LIMIT = 64;

const UNROLL =
  /^[ \t]*#pragma[ \t]+unroll[ \t]*\n[ \t]*for[ \t]*\([ \t]*int[ \t]+(\w+)[ \t]*=[ \t]*0[ \t]*;[ \t]*\1[ \t]*<[ \t]*(\w+)[ \t]*;[ \t]*\1\+\+[ \t]*\)[ \t]*\{/gm;

/**
 * Unrolls every `#pragma unroll` loop of the form `for (int i = 0; i < COUNT; i++) { ... }` whose
 * COUNT is an integer literal or a define, into COUNT blocks that each start with
 * `const int i = k;`. GLSL ES has no portable unroll hint, and SwiftShader (the CPU renderer of
 * headless Chrome) runs loops as loops: on it a loop of taps costs clearly more than the same
 * taps written out. Loop bodies must not `break` or `continue` (there is no loop left to leave).
 * A count above UNROLL_LIMIT leaves the loop as it is.
 * @throws Error for an unknown count, or a body that breaks or continues.
 */
export function unrollLoops(source: string, defines: Defines, from = 'shader'): string {
  let out = '';
  let last = 0;
  for (const match of source.matchAll(UNROLL)) {
    const [header, index, countName] = match as unknown as [string, string, string];
    const start = match.index!;
    // The body: from after the header's `{` to its matching `}`.
    let depth = 1;
    let end = start + header.length;
    for (; end < source.length && depth > 0; end++) {
      if (source[end] === '{') depth++;
      else if (source[end] === '}') depth--;
    }
    if (depth !== 0) throw new Error(`${from}: #pragma unroll loop over ${index} has no closing brace`);
    const body = source.slice(start + header.length, end - 1);
    const value = /^\d+$/.test(countName) ? Number(countName) : defines[countName];
    if (typeof value !== 'number' || !Number.isInteger(value) || value < 0) {
      throw new Error(`${from}: #pragma unroll loop bound '${countName}' is neither an integer nor an integer define`);
    }
    if (/\b(break|continue)\b/.test(body)) throw new Error(`${from}: #pragma unroll loop over ${index} must not break or continue`);
    out += source.slice(last, start);
    if (value > UNROLL_LIMIT) out += source.slice(start, end);
    else for (let k = 0; k < value; k++) out += `{ const int ${index} = ${k};${body}}\n`;
    last = end;
  }
  return out + source.slice(last);
}
