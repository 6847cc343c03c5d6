/**
 * The on-frame overlay (SPEC section 1, pass 5): technique, parameters, renderer, FPS and ms per
 * frame. Text only (textContent), so nothing from a file name or an MTL reaches the page as HTML.
 */
import { paramNames, schema, type Params } from '../src/params.js';

export interface Hud {
  update(params: Params, frameMs: number, sceneLabel: string): void;
}

/** The HUD's parameter lines: every AO and blur setting, as the schema labels them. */
export function describeParams(params: Params): string[] {
  return paramNames
    .filter((name) => schema[name].group === 'ao' || schema[name].group === 'blur')
    .map((name) => {
      const value = params[name];
      return `${schema[name].label} = ${typeof value === 'number' ? Number(value.toPrecision(4)) : String(value)}`;
    });
}

export function createHud(element: HTMLElement, renderer: string): Hud {
  let smoothed = 0;
  return {
    update(params, frameMs, sceneLabel) {
      // An exponential average: steady enough to read, quick enough to follow a change.
      smoothed = smoothed === 0 ? frameMs : smoothed * 0.9 + frameMs * 0.1;
      element.textContent = [
        `alchemy-ao | ${params.technique} | ${sceneLabel}`,
        `${(1000 / smoothed).toFixed(1)} fps | ${smoothed.toFixed(1)} ms/frame`,
        renderer,
        '',
        ...describeParams(params),
      ].join('\n');
    },
  };
}

/** Error and warning lines at the bottom of the page; text only. */
export function createMessages(element: HTMLElement): { show(kind: 'error' | 'warning' | 'info', text: string, ms?: number): void; list(): string[] } {
  const shown: string[] = [];
  return {
    show(kind, text, ms = kind === 'error' ? 15000 : 6000) {
      const line = document.createElement('div');
      line.className = kind;
      line.textContent = text;
      element.append(line);
      shown.push(`${kind}: ${text}`);
      setTimeout(() => line.remove(), ms);
    },
    list: () => [...shown],
  };
}
