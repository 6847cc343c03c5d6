/**
 * A full-screen pass from its declarations: its fragment shader, what it takes of the settings
 * when they are pushed (configure: where a pass turns them into #defines and uniform values), the
 * #defines of a draw (the program is rebuilt only when they change) and the uniform record it
 * sets (which must match the GLSL exactly; src/gl/program.ts checks). Every full-screen pass of
 * the pipeline is one of these, so each pass file says only what is particular to it.
 */
import type { Defines } from '../gl/include.js';
import type { Params } from '../params.js';
import { fullscreenVertex, type FullscreenTriangle } from '../gl/fullscreen.js';
import { createProgramSlot } from '../gl/program.js';
import { createResources } from '../gl/resources.js';
import { bindOutput, unconfigured, type Frame, type Output, type Pass } from './types.js';

export interface FullscreenPassSpec<Inputs> {
  name: string;
  fragment: string;
  /** Chunks that replace the shared ones of the same name for this pass's program (ProgramSource.chunks). */
  chunks?: Readonly<Record<string, string>>;
  /**
   * Takes the settings when its owner pushes them (Pass.configure): a pass that reads settings
   * derives here what its defines and uniforms below return. Left out, the pass reads none and
   * needs no configure before it draws.
   */
  configure?(settings: Readonly<Params>): void;
  /** The #defines for this draw; a change rebuilds the program. */
  defines(inputs: Inputs): Defines;
  /** The uniform record for this draw; its keys must be exactly the program's active uniforms. */
  uniforms(inputs: Inputs, frame: Frame): Record<string, unknown>;
}

/** Creates a full-screen pass from its declaration; its program is rebuilt only when its defines change. */
export function createFullscreenPass<Inputs extends { output: Output }>(
  gl: WebGL2RenderingContext,
  triangle: FullscreenTriangle,
  spec: FullscreenPassSpec<Inputs>,
): Pass<Inputs> {
  const resources = createResources(gl);
  const slot = createProgramSlot(gl, resources, {
    name: spec.name,
    vertex: fullscreenVertex,
    fragment: spec.fragment,
    ...(spec.chunks ? { chunks: spec.chunks } : {}),
  });
  const configure = spec.configure;
  let configured = !configure;
  return {
    configure:
      configure &&
      ((settings: Readonly<Params>) => {
        configure(settings);
        configured = true;
      }),
    render(inputs, frame) {
      if (!configured) throw unconfigured(spec.name);
      const program = slot.get(spec.defines(inputs));
      bindOutput(gl, inputs.output);
      program.use(spec.uniforms(inputs, frame));
      triangle.draw();
    },
    dispose: () => resources.dispose(),
  };
}
