/**
 * Program creation: includes and defines resolved (src/gl/include.ts), compile and link errors
 * thrown with numbered source, and a uniform record that must match the GLSL exactly, because
 * twgl.setUniforms silently skips a name the program does not have.
 */
import * as twgl from 'twgl.js';
import { injectDefines, numberLines, resolveIncludes, unrollLoops, type Defines } from './include.js';
import type { Resources } from './resources.js';
import { chunks } from './shaders.js';

/** A shader that failed to compile or link, or whose uniform record does not match its GLSL; the message carries the numbered source. */
export class ShaderError extends Error {
  constructor(message: string) {
    super(message);
    this.name = 'ShaderError';
  }
}

export interface ProgramSource {
  /** Used in error messages; the GLSL carries the same name as SHADER_NAME. */
  name: string;
  vertex: string;
  fragment: string;
  defines?: Defines;
}

export interface Program {
  readonly name: string;
  readonly program: WebGLProgram;
  /** Active uniform names, arrays by their base name. */
  readonly uniforms: ReadonlySet<string>;
  /**
   * Binds the program and sets `values`. On the first call the keys must equal the program's
   * active uniforms: a missing or extra name throws instead of rendering wrong.
   */
  use(values: Readonly<Record<string, unknown>>): void;
}

function compile(gl: WebGL2RenderingContext, type: number, source: string, label: string): WebGLShader {
  const shader = gl.createShader(type);
  if (!shader) throw new ShaderError(`${label}: gl.createShader returned null (context lost?)`);
  gl.shaderSource(shader, source);
  gl.compileShader(shader);
  if (!gl.getShaderParameter(shader, gl.COMPILE_STATUS) && !gl.isContextLost()) {
    const log = gl.getShaderInfoLog(shader) ?? '';
    gl.deleteShader(shader);
    throw new ShaderError(`${label} failed to compile:\n${log}\n${numberLines(source)}`);
  }
  return shader;
}

/** Assembles the final GLSL of one stage: includes, `#pragma unroll` loops, then defines after `#version`. */
export function assembleSource(source: string, defines: Defines, label: string): string {
  return injectDefines(unrollLoops(resolveIncludes(source, chunks, label), defines, label), defines, label);
}

function activeUniforms(gl: WebGL2RenderingContext, program: WebGLProgram): Set<string> {
  const names = new Set<string>();
  const count = gl.getProgramParameter(program, gl.ACTIVE_UNIFORMS) as number;
  for (let i = 0; i < count; i++) {
    const info = gl.getActiveUniform(program, i);
    if (info && !info.name.startsWith('gl_')) names.add(info.name.replace(/\[0\]$/, ''));
  }
  return names;
}

/** Compiles and links `source`; the program is tracked by `resources`. */
export function createProgram(gl: WebGL2RenderingContext, resources: Resources, source: ProgramSource): Program {
  const defines = source.defines ?? {};
  const vs = compile(gl, gl.VERTEX_SHADER, assembleSource(source.vertex, defines, `${source.name}.vert`), `${source.name} vertex shader`);
  const fs = compile(gl, gl.FRAGMENT_SHADER, assembleSource(source.fragment, defines, `${source.name}.frag`), `${source.name} fragment shader`);
  const program = gl.createProgram();
  if (!program) throw new ShaderError(`${source.name}: gl.createProgram returned null (context lost?)`);
  gl.attachShader(program, vs);
  gl.attachShader(program, fs);
  gl.linkProgram(program);
  gl.deleteShader(vs);
  gl.deleteShader(fs);
  if (!gl.getProgramParameter(program, gl.LINK_STATUS) && !gl.isContextLost()) {
    const log = gl.getProgramInfoLog(program) ?? '';
    gl.deleteProgram(program);
    throw new ShaderError(`${source.name} failed to link:\n${log}`);
  }
  resources.program(program);
  const info = twgl.createProgramInfoFromProgram(gl, program);
  const uniforms = activeUniforms(gl, program);
  let checked = false;
  return {
    name: source.name,
    program,
    uniforms,
    use(values) {
      if (!checked) {
        const given = Object.keys(values);
        const missing = [...uniforms].filter((name) => !(name in values));
        const extra = given.filter((name) => !uniforms.has(name));
        if (missing.length || extra.length) {
          throw new ShaderError(
            `${source.name}: uniform record does not match the GLSL` +
              (missing.length ? `; not set: ${missing.join(', ')}` : '') +
              (extra.length ? `; not in the program: ${extra.join(', ')}` : ''),
          );
        }
        checked = true;
      }
      gl.useProgram(program);
      twgl.setUniforms(info, values);
    },
  };
}

/**
 * One program whose #defines may change: get() rebuilds only when the define set differs from
 * the last one (XeGTAO's dirty-checked rebuild), deleting the program it replaces.
 */
export interface ProgramSlot {
  get(defines: Defines): Program;
}

export function createProgramSlot(
  gl: WebGL2RenderingContext,
  resources: Resources,
  source: Omit<ProgramSource, 'defines'>,
): ProgramSlot {
  let key = '';
  let current: Program | undefined;
  return {
    get(defines) {
      const nextKey = JSON.stringify(defines);
      if (current && nextKey === key) return current;
      // Build first: a failed compile keeps the last good program.
      const next = createProgram(gl, resources, { ...source, defines });
      if (current) resources.release(current.program);
      current = next;
      key = nextKey;
      return current;
    },
  };
}
