/**
 * The on-frame overlay (Rouabeh 2018, §4.3-4.4, pass 5): what the thesis put on its frame, in one
 * corner: technique and scene, frame time and FPS, GPU milliseconds per pass
 * (EXT_disjoint_timer_query_webgl2 where present) with a small history graph, and the renderer.
 * The full settings (every AO, filter and temporal value), the vendor and browser strings are
 * there on demand (the H key, or the panel's switch), never by default: the panel shows them
 * already. Text only (textContent), so nothing from a file name or an MTL reaches the page as HTML.
 */
import { schema, type Params } from 'alchemy-ao';
import { isObscuranceSetting, paramNames } from 'alchemy-ao/internals';
import { NARROW_SCREEN } from './settings.js';

export interface HudFrame {
  params: Params;
  /** Time since the previous frame, ms. */
  frameMs: number;
  /** GPU ms per pass of the latest measured frame; empty without timer queries. */
  gpu: ReadonlyMap<string, number>;
  sceneLabel: string;
  /** The ray-traced truth's line (its progress, or the RMSE against it), when one was traced. */
  truth?: string;
}

export interface Hud {
  update(frame: HudFrame): void;
  /** Whether the overlay lists every setting and the browser strings too. */
  detailed: boolean;
}

/** The overlay's parameter lines: every AO, filter and temporal setting, as the schema labels them. */
export function describeParams(params: Params): string[] {
  return paramNames
    .filter(isObscuranceSetting)
    .map((name) => {
      const value = params[name];
      return `${schema[name].label} = ${typeof value === 'number' ? Number(value.toPrecision(4)) : String(value)}`;
    });
}

const HISTORY = 120;
/** The compact overlay's width in characters: a renderer string longer than this is cut. */
const WIDTH = 46;

const cut = (line: string, width = WIDTH) => (line.length > width ? `${line.slice(0, width - 1)}…` : line);

/**
 * GPU time per pass in lines of at most WIDTH characters: `gtao 1.52  bilateral 0.40 ...`.
 */
function passLines(gpu: ReadonlyMap<string, number>): string[] {
  const lines: string[] = [];
  let line = '';
  for (const [pass, ms] of gpu) {
    const item = `${pass} ${ms.toFixed(2)}`;
    if (line && line.length + 2 + item.length > WIDTH) {
      lines.push(line);
      line = '';
    }
    line = line ? `${line}  ${item}` : item;
  }
  if (line) lines.push(line);
  return lines;
}

export function createHud(element: HTMLElement, strings: { renderer: string; vendor: string; browser: string }): Hud {
  const text = document.createElement('div');
  const graph = document.createElement('canvas');
  graph.width = HISTORY;
  graph.height = 20;
  element.replaceChildren(text, graph);
  const context = graph.getContext('2d');
  const history: number[] = [];
  let smoothed = 0;
  let detailed = false;

  const draw = () => {
    if (!context) return;
    const max = Math.max(16.7, ...history) * 1.1;
    context.clearRect(0, 0, graph.width, graph.height);
    context.fillStyle = 'rgba(255,255,255,0.15)';
    const y60 = graph.height - (16.7 / max) * graph.height;
    context.fillRect(0, y60, graph.width, 1); // the 60 fps line
    context.strokeStyle = '#7fd1ff';
    context.beginPath();
    history.forEach((ms, i) => {
      const x = (i / (HISTORY - 1)) * graph.width;
      const y = graph.height - (ms / max) * graph.height;
      if (i === 0) context.moveTo(x, y);
      else context.lineTo(x, y);
    });
    context.stroke();
  };

  return {
    get detailed() {
      return detailed;
    },
    set detailed(on: boolean) {
      detailed = on;
    },
    update({ params, frameMs, gpu, sceneLabel, truth }) {
      // An exponential average: steady enough to read, quick enough to follow a change.
      smoothed = smoothed === 0 ? frameMs : smoothed * 0.9 + frameMs * 0.1;
      const gpuTotal = [...gpu.values()].reduce((a, b) => a + b, 0);
      history.push(gpu.size ? gpuTotal : frameMs);
      if (history.length > HISTORY) history.shift();
      const timing = gpu.size ? [`GPU ${gpuTotal.toFixed(2)} ms`, ...passLines(gpu)] : ['no GPU timer: graph = frame time'];
      // On a narrow screen the compact overlay keeps to what it is for: technique, time, the truth's line.
      const narrow = window.innerWidth <= NARROW_SCREEN && !detailed;
      const compact = [
        cut(`${params.technique} · ${sceneLabel}`),
        `${smoothed.toFixed(1)} ms · ${(1000 / smoothed).toFixed(0)} fps${narrow && gpu.size ? ` · GPU ${gpuTotal.toFixed(1)} ms` : ''}`,
        ...(narrow ? [] : [...timing, cut(strings.renderer)]),
        ...(truth ? [cut(truth)] : []),
      ];
      text.textContent = (detailed ? [...compact, strings.vendor, strings.browser, '', ...describeParams(params), '', 'H: fewer lines'] : narrow ? compact : [...compact, 'H: all settings']).join('\n');
      draw();
    },
  };
}

/** The most message lines on the page at once: more would cover the frame (a model's MTL can warn dozens of times). */
export const MAX_MESSAGE_LINES = 4;

/**
 * Error and warning lines at the bottom of the page; text only. A line that is already shown is
 * counted rather than repeated ("(x6)"), and at most MAX_MESSAGE_LINES are on the page: a newer
 * one pushes out the oldest. `list` keeps every message, for the tests.
 */
export function createMessages(element: HTMLElement): { show(kind: 'error' | 'warning' | 'info', text: string, ms?: number): void; list(): string[] } {
  const shown: string[] = [];
  const lines = new Map<string, { line: HTMLDivElement; count: number; timer: ReturnType<typeof setTimeout> }>();
  const remove = (key: string) => {
    const entry = lines.get(key);
    if (!entry) return;
    clearTimeout(entry.timer);
    entry.line.remove();
    lines.delete(key);
  };
  return {
    show(kind, text, ms = kind === 'error' ? 15000 : 6000) {
      shown.push(`${kind}: ${text}`);
      const key = `${kind}\n${text}`;
      const same = lines.get(key);
      if (same) {
        same.count++;
        same.line.textContent = `${text} (x${same.count})`;
        clearTimeout(same.timer);
        same.timer = setTimeout(() => remove(key), ms);
        return;
      }
      const line = document.createElement('div');
      line.className = kind;
      line.textContent = text;
      element.append(line);
      lines.set(key, { line, count: 1, timer: setTimeout(() => remove(key), ms) });
      // The oldest first out (a Map keeps insertion order).
      while (lines.size > MAX_MESSAGE_LINES) remove(lines.keys().next().value!);
    },
    list: () => [...shown],
  };
}
