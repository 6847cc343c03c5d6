/**
 * The obscurance a frame shades with, rendered again from the public pieces: the pipeline's
 * depth and normal targets, an obscurance stage of its own and targets of its own. The stage is
 * deterministic for a given G-buffer and settings, so this reads exactly what the pipeline's
 * own stage produced, and lets a caller sweep AO settings over one G-buffer without drawing the
 * scene again (the study's auto-tune). With a guard band it runs as the pipeline does: over the
 * band's G-buffer, with the band's camera, the obscurance read over the viewport; a setting that
 * changes the band itself needs the pipeline to draw its G-buffer again first.
 */
import { mat4 } from 'gl-matrix';
import { createFullscreenTriangle, EVERY_ESTIMATOR, guardBandCamera, type Camera, type Params, type Pipeline, type RayTracedScene } from 'alchemy-ao';
import { createObscuranceStage, createResources, createTargets, OBSCURANCE_TARGETS, viewportRegion } from 'alchemy-ao/internals';

export interface ObscuranceProbe {
  /**
   * Runs the stage on the pipeline's last G-buffer; returns the obscurance (4 floats a pixel,
   * channel 0), rows bottom-up. 'raytraced' traces `rays`, the scene the pipeline traced.
   */
  read(pipeline: Pipeline, camera: Camera, params: Params, rays?: RayTracedScene): Float32Array;
  dispose(): void;
}

export function createObscuranceProbe(gl: WebGL2RenderingContext): ObscuranceProbe {
  const resources = createResources(gl);
  const targets = createTargets(gl, resources, OBSCURANCE_TARGETS);
  const triangle = createFullscreenTriangle(gl);
  const stage = createObscuranceStage(gl, triangle, targets, EVERY_ESTIMATOR);
  const band: Camera = { view: mat4.create(), projection: mat4.create(), near: 0, far: 0 };
  return {
    read(pipeline, camera, params, rays) {
      const { width, height, guard } = pipeline;
      stage.setRayScene(rays);
      targets.resize(width + 2 * guard, height + 2 * guard);
      const region = viewportRegion({ x: 0, y: 0, width: 0, height: 0 }, guard, width, height);
      stage.configure(params);
      const { target } = stage.render({ depth: pipeline.depthTexture, normal: pipeline.normalTexture, region }, { camera: guardBandCamera(band, camera, guard, width, height) });
      return targets.read(target, region);
    },
    dispose() {
      stage.dispose();
      triangle.dispose();
      resources.dispose();
    },
  };
}
