/**
 * Every GL object a module creates goes through a tracker, and the module's dispose() is one
 * call to the tracker's dispose(): nothing is listed twice by hand, so nothing is forgotten.
 */
import { assertContext } from './lifecycle.js';

/** Any object a context creates and deletes. */
export type GlObject = WebGLTexture | WebGLFramebuffer | WebGLBuffer | WebGLVertexArrayObject | WebGLProgram | WebGLQuery;

/** A record of the GL objects one module created, so its dispose() deletes them all. */
export interface Resources {
  /** Creates and records a texture. */
  texture(): WebGLTexture;
  /** Creates and records a framebuffer. */
  framebuffer(): WebGLFramebuffer;
  /** Creates and records a buffer. */
  buffer(): WebGLBuffer;
  /** Creates and records a vertex array. */
  vertexArray(): WebGLVertexArrayObject;
  /** Creates and records a query. */
  query(): WebGLQuery;
  /** Adopts a program created elsewhere (e.g. by twgl) so it is deleted with the rest. */
  program(program: WebGLProgram): WebGLProgram;
  /** Deletes one tracked object now (a resize replacing a texture). */
  release(object: GlObject): void;
  /** Deletes every object still tracked. Safe to call twice. */
  dispose(): void;
}

type Kind = 'texture' | 'framebuffer' | 'buffer' | 'vertexArray' | 'program' | 'query';

function must<T>(object: T | null, what: string): T {
  if (object === null) throw new Error(`alchemy-ao: gl.create${what}() returned null (context lost?)`);
  return object;
}

/**
 * Creates an empty record of GL objects for `gl`; everything made through it goes in its
 * dispose(). Every create of the package starts here, so on a lost context every create throws
 * ContextLostError before it makes anything.
 */
export function createResources(gl: WebGL2RenderingContext): Resources {
  assertContext(gl, 'create');
  const alive = new Map<GlObject, Kind>();
  const track = <T extends GlObject>(object: T, kind: Kind): T => {
    alive.set(object, kind);
    return object;
  };
  const destroy = (object: GlObject, kind: Kind) => {
    switch (kind) {
      case 'texture':
        gl.deleteTexture(object as WebGLTexture);
        break;
      case 'framebuffer':
        gl.deleteFramebuffer(object as WebGLFramebuffer);
        break;
      case 'buffer':
        gl.deleteBuffer(object as WebGLBuffer);
        break;
      case 'vertexArray':
        gl.deleteVertexArray(object as WebGLVertexArrayObject);
        break;
      case 'program':
        gl.deleteProgram(object as WebGLProgram);
        break;
      case 'query':
        gl.deleteQuery(object as WebGLQuery);
        break;
    }
  };
  return {
    texture: () => track(must(gl.createTexture(), 'Texture'), 'texture'),
    framebuffer: () => track(must(gl.createFramebuffer(), 'Framebuffer'), 'framebuffer'),
    buffer: () => track(must(gl.createBuffer(), 'Buffer'), 'buffer'),
    vertexArray: () => track(must(gl.createVertexArray(), 'VertexArray'), 'vertexArray'),
    query: () => track(must(gl.createQuery(), 'Query'), 'query'),
    program: (program) => track(program, 'program'),
    release(object) {
      const kind = alive.get(object);
      if (kind === undefined) return;
      alive.delete(object);
      destroy(object, kind);
    },
    dispose() {
      for (const [object, kind] of alive) destroy(object, kind);
      alive.clear();
    },
  };
}
