/**
 * The obscurance a frame shades with, rendered again from the public pieces: the pipeline's
 * depth and normal targets, an obscurance stage of its own and targets of its own. The stage is
 * deterministic for a given G-buffer and settings, so this reads exactly what the pipeline's
 * own stage produced, and lets a caller sweep AO settings over one G-buffer without drawing the
 * scene again (the study's auto-tune).
 */
import { createFullscreenTriangle, createObscuranceStage, createResources, createTargets, OBSCURANCE_TARGETS, type Camera, type Params, type Pipeline } from 'alchemy-ao';

export interface ObscuranceProbe {
  /** Runs the stage on the pipeline's last G-buffer; returns the obscurance (4 floats a pixel, channel 0), rows bottom-up. */
  read(pipeline: Pipeline, camera: Camera, params: Params): Float32Array;
  dispose(): void;
}

export function createObscuranceProbe(gl: WebGL2RenderingContext): ObscuranceProbe {
  const resources = createResources(gl);
  const targets = createTargets(gl, resources, OBSCURANCE_TARGETS);
  const triangle = createFullscreenTriangle(gl);
  const stage = createObscuranceStage(gl, triangle, targets);
  return {
    read(pipeline, camera, params) {
      targets.resize(pipeline.width, pipeline.height);
      const { target } = stage.render({ depth: pipeline.depthTexture, normal: pipeline.normalTexture }, { params, camera });
      return targets.read(target);
    },
    dispose() {
      stage.dispose();
      triangle.dispose();
      resources.dispose();
    },
  };
}
