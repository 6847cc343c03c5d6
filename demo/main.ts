/**
 * The demo page: the app, the panel, the overlay, the orbit controls, file drop and the URL.
 * With `?test` it renders a fixed number of frames at a fixed size instead, and exposes
 * window.alchemyTest so headless tests (tests/browser) can set parameters, render and read
 * buffers back.
 */
import { describeContext } from '../src/gl/context.js';
import type { ParamName, Params } from '../src/params.js';
import { PRESETS } from '../src/presets.js';
import { orbitRotate, orbitZoom } from '../src/scene/camera.js';
import type { TargetName } from '../src/pipeline.js';
import { createApp, type App } from './app.js';
import { createPanel } from './gui.js';
import { createHud, createMessages } from './hud.js';
import { parseQuery, toQuery } from './url.js';

const canvas = document.getElementById('canvas') as HTMLCanvasElement;
const messages = createMessages(document.getElementById('messages')!);
const progress = document.getElementById('progress')!;
const { patch, orbit, options, problems } = parseQuery(location.search);

function encode(data: Float32Array | Uint8Array): string {
  const bytes = new Uint8Array(data.buffer, data.byteOffset, data.byteLength);
  let text = '';
  for (let i = 0; i < bytes.length; i += 0x8000) text += String.fromCharCode(...bytes.subarray(i, i + 0x8000));
  return btoa(text);
}

/** The canvas as PNG and the state that made it (settings, camera, the URL that reopens it). */
async function captureScreenshot(app: App): Promise<{ png: Blob; json: string }> {
  app.render();
  // toBlob in the same task as the render: the drawing buffer is not preserved past it.
  const png = await new Promise<Blob>((resolve, reject) => canvas.toBlob((blob) => (blob ? resolve(blob) : reject(new Error('canvas.toBlob failed'))), 'image/png'));
  const query = toQuery(app.params, app.orbit);
  const json = JSON.stringify({ params: app.params, camera: app.orbit, scene: app.sceneLabel, url: `${location.origin}${location.pathname}?${query}` }, null, 2);
  return { png, json };
}

function download(blob: Blob, name: string) {
  const link = document.createElement('a');
  link.href = URL.createObjectURL(blob);
  link.download = name;
  link.click();
  setTimeout(() => URL.revokeObjectURL(link.href), 1000);
}

/** What headless tests call through page.evaluate. Buffers come back base64-encoded. */
function exposeTestApi(app: App) {
  const api = {
    params: () => structuredClone(app.params),
    setParams: (next: Partial<Params>) => app.setParams(next),
    orbit: () => structuredClone(app.orbit),
    setOrbit: (next: Partial<App['orbit']>) => {
      app.orbit = { ...app.orbit, ...next };
    },
    query: () => toQuery(app.params, app.orbit),
    loadUrl: (url: string) => app.loadUrl(url),
    loadBuiltin: (name: Params['scene']) => app.loadBuiltin(name),
    /** Fetches each URL into a File and drops them all on the canvas, as a user would. */
    dropFiles: async (urls: string[]) => {
      const transfer = new DataTransfer();
      for (const url of urls) {
        const response = await fetch(url);
        transfer.items.add(new File([await response.blob()], decodeURIComponent(url.replace(/^.*\//, ''))));
      }
      const loaded = new Promise((resolve) => canvas.addEventListener('alchemy-files-loaded', resolve, { once: true }));
      canvas.dispatchEvent(new DragEvent('drop', { dataTransfer: transfer, bubbles: true, cancelable: true }));
      return loaded.then((event) => (event as CustomEvent<boolean>).detail);
    },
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
    /** Renders `frames` frames and returns the GPU ms per pass of the latest measured one. */
    gpuTimings: async (frames = 6) => {
      for (let i = 0; i < frames && app.timer.latest().size === 0; i++) {
        app.render();
        app.gl.finish();
        await new Promise((resolve) => setTimeout(resolve, 20));
      }
      return { available: app.timer.available, passes: Object.fromEntries(app.timer.latest()) };
    },
    screenshot: async () => {
      const { png, json } = await captureScreenshot(app);
      const head = new Uint8Array(await png.slice(0, 8).arrayBuffer());
      return { type: png.type, size: png.size, signature: Array.from(head), json };
    },
    camera: () => {
      const camera = app.camera();
      return { view: [...camera.view], projection: [...camera.projection], near: camera.near, far: camera.far };
    },
    project: (point: [number, number, number]) => app.project(point),
    probes: () => app.probes(),
    messages: () => messages.list(),
    sceneLabel: () => app.sceneLabel,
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

/** Dropped or picked files load as one model; the canvas announces the outcome for tests. */
function attachFiles(app: App): () => void {
  const load = async (files: File[]) => {
    const ok = await app.loadFiles(files);
    progress.textContent = '';
    canvas.dispatchEvent(new CustomEvent('alchemy-files-loaded', { detail: ok }));
  };
  window.addEventListener('dragover', (event) => event.preventDefault());
  window.addEventListener('drop', (event) => {
    event.preventDefault();
    void load([...(event.dataTransfer?.files ?? [])]);
  });
  const input = document.createElement('input');
  input.type = 'file';
  input.multiple = true;
  input.accept = '.obj,.mtl,image/*';
  input.addEventListener('change', () => void load([...(input.files ?? [])]));
  return () => input.click();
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

  const app = await createApp(
    canvas,
    patch,
    orbit,
    {
      message: (kind, text) => messages.show(kind, text),
      progress: ({ stage, done, total }) => {
        progress.textContent = stage === 'done' ? '' : `loading: ${stage} (${done}/${total})`;
      },
    },
    options.test,
  );
  for (const problem of problems) messages.show('warning', problem);
  if (options.obj) await app.loadUrl(options.obj);
  const openFiles = attachFiles(app);

  if (options.test) {
    exposeTestApi(app);
    for (let i = 0; i < options.frames; i++) app.render();
    Object.assign(window, { alchemyReady: true });
    return;
  }

  const info = describeContext(app.gl);
  const hud = createHud(document.getElementById('hud')!, { renderer: info.renderer, vendor: info.vendor, browser: navigator.userAgent.replace(/^.*\) (?=\S+\/[\d.]+ \S+\/[\d.]+$)/, '') });
  const apply = (next: Partial<Params>) => {
    try {
      app.setParams(next);
    } catch (error) {
      messages.show('error', (error as Error).message);
    }
    panel.refresh(app.params);
  };
  const panel = createPanel(app.params, {
    change: (name: ParamName, value: unknown) => apply({ [name]: value } as Partial<Params>),
    preset: (name) => apply(PRESETS[name]),
    openFiles,
    screenshot: () => {
      captureScreenshot(app)
        .then(({ png, json }) => {
          download(png, 'alchemy-ao.png');
          download(new Blob([json], { type: 'application/json' }), 'alchemy-ao.json');
        })
        .catch((error: unknown) => messages.show('error', String(error)));
    },
  });
  attachControls(app);

  // The URL follows the state, at most twice a second (browsers throttle history updates).
  let shownQuery = location.search.replace(/^\?/, '');
  setInterval(() => {
    const query = [toQuery(app.params, app.orbit), options.obj ? `obj=${encodeURIComponent(options.obj)}` : ''].filter(Boolean).join('&');
    if (query !== shownQuery) {
      history.replaceState(null, '', `${location.pathname}${query ? `?${query}` : ''}`);
      shownQuery = query;
    }
  }, 500);

  let previous = 0;
  const frame = (now: number) => {
    try {
      app.render();
      // Frame time as the interval between frames: what a user feels, GPU work included.
      if (previous > 0) hud.update({ params: app.params, frameMs: now - previous, gpu: app.timer.latest(), sceneLabel: app.sceneLabel });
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
