/** What the demo's truth tracer (demo/truth.ts) and its workers (demo/truth-worker.ts) say to each other, and the grid a pass traces. */
import type { Geometry, ReferenceOptions } from '../harness/truth/raytrace.js';

/** A pass's grid: every `stride`-th pixel of a width x height frame, at the centre of its stride x stride block. */
export interface TruthFrame {
  width: number;
  height: number;
  stride: number;
  /** View z per pixel, rows bottom-up. */
  depth: Float32Array;
  /** View-space normal per pixel, 3 floats. */
  normal: Float32Array;
  projection: ArrayLike<number>;
}

export type TruthMessage = { scene: { geometry: Geometry } } | { frame: TruthFrame } | { trace: { id: number; options: ReferenceOptions; start: number; end: number } };

/** The grid's pixels (x, y) and their count across and down. */
export function gridOf(width: number, height: number, stride: number): { w: number; h: number; pixel: (i: number) => { x: number; y: number } } {
  const w = Math.floor(width / stride);
  const h = Math.floor(height / stride);
  const half = Math.floor(stride / 2);
  return { w, h, pixel: (i) => ({ x: (i % w) * stride + half, y: Math.floor(i / w) * stride + half }) };
}
