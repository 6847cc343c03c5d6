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
