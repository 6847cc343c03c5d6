/**
 * The demo page: the app, the panel, the overlay and the orbit controls. With `?test` it renders
 * a fixed number of frames at a fixed size instead, and exposes window.alchemyTest so headless
 * tests (tests/browser) can set parameters, render and read buffers back.
 */
import { describeContext } from '../src/gl/context.js';
import type { ParamName, Params } from '../src/params.js';
import { orbitRotate, orbitZoom } from '../src/scene/camera.js';
import type { TargetName } from '../src/pipeline.js';
import { createApp, type App } from './app.js';
import { createPanel } from './gui.js';
import { createHud, createMessages } from './hud.js';
import { parseQuery } from './url.js';

const canvas = document.getElementById('canvas') as HTMLCanvasElement;
const messages = createMessages(document.getElementById('messages')!);
const { patch, options, problems } = parseQuery(location.search);

function encode(data: Float32Array | Uint8Array): string {
  const bytes = new Uint8Array(data.buffer, data.byteOffset, data.byteLength);
  let text = '';
  for (let i = 0; i < bytes.length; i += 0x8000) text += String.fromCharCode(...bytes.subarray(i, i + 0x8000));
  return btoa(text);
}

/** What headless tests call through page.evaluate. Buffers come back base64-encoded. */
function exposeTestApi(app: App) {
  const api = {
    params: () => structuredClone(app.params),
    setParams: (next: Partial<Params>) => app.setParams(next),
    setOrbit: (next: Partial<App['orbit']>) => {
      app.orbit = { ...app.orbit, ...next };
    },
    loadUrl: (url: string) => app.loadUrl(url),
    loadBuiltin: (name: Params['scene']) => app.loadBuiltin(name),
    render: (frames = 1) => {
      for (let i = 0; i < frames; i++) app.render();
    },
    /** Renders and reads the canvas: RGBA bytes, rows bottom-up. */
    renderAndReadCanvas: () => {
      app.render();
      const { gl } = app;
      const pixels = new Uint8Array(gl.drawingBufferWidth * gl.drawingBufferHeight * 4);
      gl.readPixels(0, 0, gl.drawingBufferWidth, gl.drawingBufferHeight, gl.RGBA, gl.UNSIGNED_BYTE, pixels);
      return { width: gl.drawingBufferWidth, height: gl.drawingBufferHeight, data: encode(pixels) };
    },
    /** Renders and reads a pipeline target: 4 floats per pixel, rows bottom-up. */
    renderAndReadTarget: (name: Exclude<TargetName, 'zbuffer'>) => {
      app.render();
      return { width: app.pipeline.width, height: app.pipeline.height, data: encode(app.pipeline.readTarget(name)) };
    },
    camera: () => {
      const camera = app.camera();
      return { view: [...camera.view], projection: [...camera.projection], near: camera.near, far: camera.far };
    },
    project: (point: [number, number, number]) => app.project(point),
    probes: () => app.probes(),
    messages: () => messages.list(),
    /** Loses the context through WEBGL_lose_context and waits until the app has rebuilt it. */
    loseAndRestoreContext: async () => {
      const extension = app.gl.getExtension('WEBGL_lose_context');
      if (!extension) throw new Error('WEBGL_lose_context is not available');
      const event = (name: string) => new Promise((resolve) => canvas.addEventListener(name, resolve, { once: true }));
      const lost = event('webglcontextlost');
      extension.loseContext();
      await lost;
      // Restoring is allowed only once the lost event's dispatch has finished.
      await new Promise((resolve) => setTimeout(resolve, 0));
      const restored = event('webglcontextrestored');
      extension.restoreContext();
      await restored;
    },
    sceneLabel: () => app.sceneLabel,
  };
  Object.assign(window, { alchemyTest: api });
}

function attachControls(app: App) {
  const pointers = new Map<number, { x: number; y: number }>();
  let pinch = 0;
  canvas.addEventListener('pointerdown', (event) => {
    canvas.setPointerCapture(event.pointerId);
    pointers.set(event.pointerId, { x: event.clientX, y: event.clientY });
  });
  canvas.addEventListener('pointermove', (event) => {
    const last = pointers.get(event.pointerId);
    if (!last) return;
    const current = { x: event.clientX, y: event.clientY };
    pointers.set(event.pointerId, current);
    if (pointers.size === 1) {
      app.orbit = orbitRotate(app.orbit, current.x - last.x, current.y - last.y);
    } else if (pointers.size === 2) {
      const [a, b] = [...pointers.values()];
      const distance = Math.hypot(a!.x - b!.x, a!.y - b!.y);
      if (pinch > 0) app.orbit = orbitZoom(app.orbit, pinch / distance, 0.5, 500);
      pinch = distance;
    }
  });
  const release = (event: PointerEvent) => {
    pointers.delete(event.pointerId);
    if (pointers.size < 2) pinch = 0;
  };
  canvas.addEventListener('pointerup', release);
  canvas.addEventListener('pointercancel', release);
  canvas.addEventListener(
    'wheel',
    (event) => {
      event.preventDefault();
      app.orbit = orbitZoom(app.orbit, Math.exp(event.deltaY * 0.001), 0.5, 500);
    },
    { passive: false },
  );
}

async function main() {
  if (options.test) {
    document.body.classList.add('test');
    canvas.style.width = `${options.width}px`;
    canvas.style.height = `${options.height}px`;
    canvas.width = options.width;
    canvas.height = options.height;
  } else {
    const fit = () => {
      const dpr = Math.min(window.devicePixelRatio || 1, 2);
      canvas.width = Math.max(1, Math.round(canvas.clientWidth * dpr));
      canvas.height = Math.max(1, Math.round(canvas.clientHeight * dpr));
    };
    fit();
    new ResizeObserver(fit).observe(canvas);
  }

  const app = await createApp(canvas, patch, { message: (kind, text) => messages.show(kind, text) }, options.test);
  for (const problem of problems) messages.show('warning', problem);
  if (options.obj) await app.loadUrl(options.obj);

  if (options.test) {
    exposeTestApi(app);
    for (let i = 0; i < options.frames; i++) app.render();
    Object.assign(window, { alchemyReady: true });
    return;
  }

  const renderer = describeContext(app.gl).renderer;
  const hud = createHud(document.getElementById('hud')!, renderer);
  const panel = createPanel(app.params, (name: ParamName, value: unknown) => {
    try {
      app.setParams({ [name]: value } as Partial<Params>);
    } catch (error) {
      messages.show('error', (error as Error).message);
      panel.refresh(app.params);
    }
  });
  attachControls(app);
  let previous = 0;
  const frame = (now: number) => {
    try {
      app.render();
      // Frame time as the interval between frames: what a user feels, GPU work included.
      if (previous > 0) hud.update(app.params, now - previous, app.sceneLabel);
      previous = now;
    } catch (error) {
      messages.show('error', (error as Error).message);
      console.error(error);
      return; // stop the loop: a GL or shader error would repeat every frame
    }
    requestAnimationFrame(frame);
  };
  requestAnimationFrame(frame);
}

main().catch((error: unknown) => {
  messages.show('error', String((error as Error)?.message ?? error));
  console.error(error);
});
