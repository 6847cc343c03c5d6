/**
 * GPU time per pass through EXT_disjoint_timer_query_webgl2. Results arrive a few frames late
 * (queries are read only once available, never waited on); a frame the GPU reports as disjoint
 * is dropped. Without the extension, `available` is false and every call is a no-op, so the
 * pipeline can always be handed a timer.
 */
import { createResources } from './resources.js';

interface TimerQueryExt {
  TIME_ELAPSED_EXT: number;
  GPU_DISJOINT_EXT: number;
}

export interface GpuTimer {
  readonly available: boolean;
  /** Starts timing `label` (one at a time; the pipeline's passes run in sequence). */
  begin(label: string): void;
  /** Stops timing the label begun last. */
  end(): void;
  /** Closes the frame and collects whatever earlier frames have finished. */
  endFrame(): void;
  /** Drops the frame in progress (a pass threw): ends an open query, keeps nothing of it. */
  abortFrame(): void;
  /** The latest complete frame: ms per label, in pass order. Empty until one has arrived. */
  latest(): ReadonlyMap<string, number>;
  /**
   * Every frame completed since the last call, oldest first (benchmarks read them all; the
   * overlay only needs latest()). Frames the GPU reported as disjoint are missing.
   */
  drain(): ReadonlyMap<string, number>[];
  /** Frames whose queries have not all been answered yet. */
  readonly pending: number;
  /** Deletes its queries. */
  dispose(): void;
}

/**
 * Frames whose queries may wait for the GPU's answer; older ones are dropped unread. The query
 * pool therefore never holds more than (MAX_PENDING_FRAMES + 1) frames' worth of queries.
 */
export const MAX_PENDING_FRAMES = 8;

/** Creates a per-pass GPU timer; without EXT_disjoint_timer_query_webgl2 it is a no-op with `available` false. */
export function createGpuTimer(gl: WebGL2RenderingContext): GpuTimer {
  const ext = gl.getExtension('EXT_disjoint_timer_query_webgl2') as TimerQueryExt | null;
  const resources = createResources(gl);
  const free: WebGLQuery[] = [];
  let open: { label: string; query: WebGLQuery }[] = [];
  const pending: { label: string; query: WebGLQuery }[][] = [];
  let latest = new Map<string, number>();
  let completed: Map<string, number>[] = [];
  let active = false;
  if (!ext) {
    return { available: false, begin() {}, end() {}, endFrame() {}, abortFrame() {}, latest: () => latest, drain: () => [], pending: 0, dispose() {} };
  }
  return {
    available: true,
    begin(label) {
      if (active) throw new Error(`GpuTimer: begin('${label}') while another query is open`);
      const query = free.pop() ?? resources.query();
      gl.beginQuery(ext.TIME_ELAPSED_EXT, query);
      open.push({ label, query });
      active = true;
    },
    end() {
      if (!active) return;
      gl.endQuery(ext.TIME_ELAPSED_EXT);
      active = false;
    },
    abortFrame() {
      if (active) gl.endQuery(ext.TIME_ELAPSED_EXT);
      active = false;
      // Its queries may still be answered; they go back to the pool unread.
      for (const { query } of open) free.push(query);
      open = [];
    },
    endFrame() {
      if (open.length) pending.push(open);
      open = [];
      const disjoint = gl.getParameter(ext.GPU_DISJOINT_EXT) as boolean;
      while (pending.length) {
        const frame = pending[0]!;
        const last = frame[frame.length - 1]!.query;
        if (!disjoint && !gl.getQueryParameter(last, gl.QUERY_RESULT_AVAILABLE)) break;
        pending.shift();
        if (!disjoint) {
          latest = new Map(frame.map(({ label, query }) => [label, (gl.getQueryParameter(query, gl.QUERY_RESULT) as number) / 1e6]));
          completed.push(latest);
          // Nobody draining (the overlay): keep a bounded history.
          if (completed.length > 256) completed.shift();
        }
        for (const { query } of frame) free.push(query);
      }
      // A GPU that never answers must not grow the queue without bound.
      while (pending.length > MAX_PENDING_FRAMES) for (const { query } of pending.shift()!) free.push(query);
    },
    latest: () => latest,
    drain() {
      const out = completed;
      completed = [];
      return out;
    },
    get pending() {
      return pending.length;
    },
    dispose: () => resources.dispose(),
  };
}
