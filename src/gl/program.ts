/**
 * Program creation: includes and defines resolved (src/gl/include.ts), compile and link errors
 * thrown with numbered source, and a uniform record that must match the GLSL exactly (a setter
 * table, like twgl's createUniformSetters, silently skips a name the program does not have).
 *
 * Uniforms are uploaded only when they change: a program keeps its uniform values between draws,
 * so each one remembers what it last sent (numbers as is, vectors and matrices as a copy) and
 * calls gl.uniform* only for a value that differs. Samplers get a fixed texture unit each when
 * the program is made; a draw only binds their textures, since texture units are shared by every
 * program (and the app) and cannot be assumed to hold what this program left there.
 */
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
  /**
   * Chunks that take the place of the shared ones of the same name (shaders/chunks) for this
   * program alone: how a variant of a shader swaps one piece (alchemy-ao/raytraced's GTAO over the
   * objects its BVH lacks replaces gtao_occluders).
   */
  chunks?: Readonly<Record<string, string>>;
}

export interface Program {
  readonly name: string;
  readonly program: WebGLProgram;
  /** Active uniform names, arrays by their base name. */
  readonly uniforms: ReadonlySet<string>;
  /**
   * Binds the program, uploads the values of `values` that changed since the last call and binds
   * its textures. On the first call the keys must equal the program's active uniforms: a missing
   * or extra name throws instead of rendering wrong.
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
export function assembleSource(source: string, defines: Defines, label: string, replaced?: Readonly<Record<string, string>>): string {
  return injectDefines(unrollLoops(resolveIncludes(source, replaced ? { ...chunks, ...replaced } : chunks, label), defines, label), defines, label);
}

/** The texture target each sampler type binds to. */
const SAMPLER_TARGETS: Readonly<Record<number, number>> = {
  0x8b5e /* SAMPLER_2D */: 0x0de1 /* TEXTURE_2D */,
  0x8dca /* INT_SAMPLER_2D */: 0x0de1,
  0x8dd2 /* UNSIGNED_INT_SAMPLER_2D */: 0x0de1,
  0x8b5f /* SAMPLER_3D */: 0x806f /* TEXTURE_3D */,
  0x8b60 /* SAMPLER_CUBE */: 0x8513 /* TEXTURE_CUBE_MAP */,
  0x8dc1 /* SAMPLER_2D_ARRAY */: 0x8c1a /* TEXTURE_2D_ARRAY */,
};

type Setter = (value: unknown) => void;

/**
 * The upload of one non-sampler uniform, by its GLSL type: a scalar as a number (or boolean), a
 * vector, matrix or array as a flat array of numbers. The types the package's shaders use;
 * another is a ShaderError when the program is made, not a silent skip at draw time.
 */
function setterFor(gl: WebGL2RenderingContext, type: number, location: WebGLUniformLocation, name: string): Setter {
  type Flat = Float32List & Int32List & Uint32List;
  const flat = (value: unknown) => value as Flat;
  switch (type) {
    case gl.FLOAT:
      return (v) => (typeof v === 'number' ? gl.uniform1f(location, v) : gl.uniform1fv(location, flat(v)));
    case gl.FLOAT_VEC2:
      return (v) => gl.uniform2fv(location, flat(v));
    case gl.FLOAT_VEC3:
      return (v) => gl.uniform3fv(location, flat(v));
    case gl.FLOAT_VEC4:
      return (v) => gl.uniform4fv(location, flat(v));
    case gl.INT:
    case gl.BOOL:
      return (v) => (typeof v === 'number' || typeof v === 'boolean' ? gl.uniform1i(location, Number(v)) : gl.uniform1iv(location, flat(v)));
    case gl.INT_VEC2:
    case gl.BOOL_VEC2:
      return (v) => gl.uniform2iv(location, flat(v));
    case gl.INT_VEC3:
    case gl.BOOL_VEC3:
      return (v) => gl.uniform3iv(location, flat(v));
    case gl.INT_VEC4:
    case gl.BOOL_VEC4:
      return (v) => gl.uniform4iv(location, flat(v));
    case gl.UNSIGNED_INT:
      return (v) => (typeof v === 'number' ? gl.uniform1ui(location, v) : gl.uniform1uiv(location, flat(v)));
    case gl.UNSIGNED_INT_VEC2:
      return (v) => gl.uniform2uiv(location, flat(v));
    case gl.FLOAT_MAT2:
      return (v) => gl.uniformMatrix2fv(location, false, flat(v));
    case gl.FLOAT_MAT3:
      return (v) => gl.uniformMatrix3fv(location, false, flat(v));
    case gl.FLOAT_MAT4:
      return (v) => gl.uniformMatrix4fv(location, false, flat(v));
    default:
      throw new ShaderError(`uniform ${name}: GLSL type 0x${type.toString(16)} has no setter here`);
  }
}

/** Active uniform names (arrays by their base name), the texture target of each sampler, and a setter for each other uniform. */
function activeUniforms(
  gl: WebGL2RenderingContext,
  program: WebGLProgram,
): { names: Set<string>; samplers: Map<string, number>; setters: Map<string, Setter> } {
  const names = new Set<string>();
  const samplers = new Map<string, number>();
  const setters = new Map<string, Setter>();
  const count = gl.getProgramParameter(program, gl.ACTIVE_UNIFORMS) as number;
  for (let i = 0; i < count; i++) {
    const info = gl.getActiveUniform(program, i);
    if (!info || info.name.startsWith('gl_')) continue;
    const name = info.name.replace(/\[0\]$/, '');
    names.add(name);
    const target = SAMPLER_TARGETS[info.type];
    if (target !== undefined) {
      if (info.size > 1) throw new ShaderError(`uniform ${name}: arrays of samplers are not supported`);
      samplers.set(name, target);
      continue;
    }
    const location = gl.getUniformLocation(program, info.name);
    if (location) setters.set(name, setterFor(gl, info.type, location, name));
  }
  return { names, samplers, setters };
}

/**
 * Whether `value` equals what `last` holds (a number, or a copy of a vector), so it need not be
 * uploaded. Copies are Float64Array: a plain number[] compares exactly, not after float32 rounding.
 */
function unchanged(value: unknown, last: unknown): boolean {
  if (typeof value === 'number' || typeof value === 'boolean') return value === last;
  if (!(last instanceof Float64Array) || !value || typeof value !== 'object' || !('length' in value)) return false;
  const array = value as ArrayLike<number>;
  if (array.length !== last.length) return false;
  for (let i = 0; i < array.length; i++) if (array[i] !== last[i]) return false;
  return true;
}

/** What to remember of an uploaded value: the number, or a copy of the vector (reusing `last`'s storage). */
function remembered(value: unknown, last: unknown): unknown {
  if (typeof value === 'number' || typeof value === 'boolean') return value;
  if (value && typeof value === 'object' && 'length' in value) {
    const array = value as ArrayLike<number>;
    const copy = last instanceof Float64Array && last.length === array.length ? last : new Float64Array(array.length);
    for (let i = 0; i < array.length; i++) copy[i] = array[i]!;
    return copy;
  }
  return undefined;
}

/** Compiles and links `source`; the program is tracked by `resources`. */
export function createProgram(gl: WebGL2RenderingContext, resources: Resources, source: ProgramSource): Program {
  const defines = source.defines ?? {};
  const vs = compile(gl, gl.VERTEX_SHADER, assembleSource(source.vertex, defines, `${source.name}.vert`, source.chunks), `${source.name} vertex shader`);
  const fs = compile(gl, gl.FRAGMENT_SHADER, assembleSource(source.fragment, defines, `${source.name}.frag`, source.chunks), `${source.name} fragment shader`);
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
  const { names: uniforms, samplers, setters } = activeUniforms(gl, program);
  // One texture unit per sampler, set once: the program keeps it.
  const units = new Map<string, { unit: number; target: number }>();
  gl.useProgram(program);
  for (const [name, target] of samplers) {
    const unit = units.size;
    units.set(name, { unit, target });
    gl.uniform1i(gl.getUniformLocation(program, name), unit);
  }
  const last = new Map<string, unknown>();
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
      for (const name in values) {
        const value = values[name];
        const sampler = units.get(name);
        if (sampler) {
          gl.activeTexture(gl.TEXTURE0 + sampler.unit);
          gl.bindTexture(sampler.target, value as WebGLTexture | null);
          continue;
        }
        const previous = last.get(name);
        if (unchanged(value, previous)) continue;
        setters.get(name)!(value);
        last.set(name, remembered(value, previous));
      }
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

/** Whether two define sets have the same names and values (checked every draw: no allocation). */
export function sameDefines(a: Defines, b: Defines): boolean {
  let count = 0;
  for (const name in a) {
    if (a[name] !== b[name]) return false;
    count++;
  }
  for (const _name in b) count--;
  return count === 0;
}

export function createProgramSlot(gl: WebGL2RenderingContext, resources: Resources, source: Omit<ProgramSource, 'defines'>): ProgramSlot {
  let built: Defines = {};
  let current: Program | undefined;
  return {
    get(defines) {
      if (current && sameDefines(defines, built)) return current;
      // Build first: a failed compile keeps the last good program.
      const next = createProgram(gl, resources, { ...source, defines });
      if (current) resources.release(current.program);
      current = next;
      // A copy: the caller may reuse (and change) the object it passed.
      built = { ...defines };
      return current;
    },
  };
}
