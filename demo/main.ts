/**
 * The demo page: the app, the panel, the overlay, the orbit controls, file drop and the URL.
 * With `?test` it renders a fixed number of frames at a fixed size instead, and loads the
 * headless tests' in-page API (harness/in-page/test-api.ts) so they can set parameters, render
 * and read buffers back; the interactive page never loads it.
 */
import { AO_SETTING_NAMES, describeContext, PRESETS, type ParamName, type Params } from 'alchemy-ao';
import { cameraPath, CAMERA_PATH_FRAMES, orbitRotate, orbitZoom, settingsJson, settingsSnippet, type CameraPath, type OrbitState } from 'alchemy-ao/scene';
import { createApp, type App } from './app.js';
import { createPanel, TAKE_HOME, type TakeHome, type TruthView } from './gui.js';
import { createTruthTracer, drawTruth, rescore, type TruthImage } from './truth.js';
import { writeTruthColour } from './truth-colour.js';
import { tuneForView } from './tune.js';
import { createHud, createMessages } from './hud.js';
import type { DemoScene } from './settings.js';
import { parseQuery, toQuery, type DemoOptions } from './url.js';

const canvas = document.getElementById('canvas') as HTMLCanvasElement;
const messages = createMessages(document.getElementById('messages')!);
const progress = document.getElementById('progress')!;
const { patch, orbit, options, problems } = parseQuery(location.search);
/** The built-in scene the panel last chose (the URL carries it). */
let shownScene: DemoScene = options.scene;

export async function captureScreenshot(app: App): Promise<{ png: Blob; json: string }> {
  app.render();
  // toBlob in the same task as the render: the drawing buffer is not preserved past it.
  const png = await new Promise<Blob>((resolve, reject) => canvas.toBlob((blob) => (blob ? resolve(blob) : reject(new Error('canvas.toBlob failed'))), 'image/png'));
  const query = toQuery(app.params, app.orbit, shownScene);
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

/** Closest and farthest the orbit may zoom, scene units: inside the room to well outside Sibenik. */
const ZOOM = { min: 0.5, max: 500 } as const;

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
      if (pinch > 0) app.orbit = orbitZoom(app.orbit, pinch / distance, ZOOM.min, ZOOM.max);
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
      app.orbit = orbitZoom(app.orbit, Math.exp(event.deltaY * 0.001), ZOOM.min, ZOOM.max);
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
  input.accept = '.obj,.ply,.mtl,.gltf,.glb,.bin,image/*';
  input.addEventListener('change', () => void load([...(input.files ?? [])]));
  return () => input.click();
}

/** Test mode draws at a fixed size; the interactive page follows the canvas's CSS size. */
function sizeCanvas(options: DemoOptions) {
  if (options.test) {
    document.body.classList.add('test');
    canvas.style.width = `${options.width}px`;
    canvas.style.height = `${options.height}px`;
    canvas.width = options.width;
    canvas.height = options.height;
    return;
  }
  const fit = () => {
    const dpr = Math.min(window.devicePixelRatio || 1, 2);
    canvas.width = Math.max(1, Math.round(canvas.clientWidth * dpr));
    canvas.height = Math.max(1, Math.round(canvas.clientHeight * dpr));
  };
  fit();
  new ResizeObserver(fit).observe(canvas);
}

/** The URL follows the state, at most twice a second (browsers throttle history updates). */
function syncUrl(app: App) {
  let shownQuery = location.search.replace(/^\?/, '');
  setInterval(() => {
    const query = [toQuery(app.params, app.orbit, shownScene), options.obj ? `obj=${encodeURIComponent(options.obj)}` : ''].filter(Boolean).join('&');
    if (query !== shownQuery) {
      history.replaceState(null, '', `${location.pathname}${query ? `?${query}` : ''}`);
      shownQuery = query;
    }
  }, 500);
}

/** A camera path playing: where it started and how many frames it has run. */
interface Playing {
  path: CameraPath;
  start: OrbitState;
  frame: number;
}

/** The camera one frame further along the path, forth for CAMERA_PATH_FRAMES frames and back again. */
function stepPath(app: App, playing: Playing) {
  const period = 2 * CAMERA_PATH_FRAMES;
  const t = playing.frame % period;
  app.orbit = cameraPath(playing.path, playing.start, t < CAMERA_PATH_FRAMES ? t : period - t);
  playing.frame++;
}

/** The settings in one of the take-home forms (the panel's copy buttons). */
function takeHome(app: Pick<App, 'params' | 'orbit'>, form: TakeHome, page: Location = location): string {
  switch (form) {
    case 'link':
      return `${page.origin}${page.pathname}?${[toQuery(app.params, app.orbit, shownScene), options.obj ? `obj=${encodeURIComponent(options.obj)}` : ''].filter(Boolean).join('&')}`;
    case 'json':
      return settingsJson(app.params, app.orbit);
    case 'three':
    case 'aoOnly':
      return settingsSnippet(app.params, form);
  }
}

/** Copies a take-home form to the clipboard; where the page may not write it (no permission, not a secure context), shows the text to copy by hand. */
function copySettings(app: App, form: TakeHome) {
  const text = takeHome(app, form);
  const shown = () => messages.show('info', `${TAKE_HOME[form]}: the clipboard is not available here; select and copy:\n${text}`, 60000);
  if (!navigator.clipboard) return shown();
  navigator.clipboard.writeText(text).then(() => messages.show('info', `${TAKE_HOME[form].replace(/^copy /, 'copied ')}`), shown);
}

/** The ray-traced truth on the page: its tracer, the last image, what is shown, the tuning, and the overlay's line. */
interface TruthState {
  /** Called each frame: a new view abandons the trace and its image; new AO settings re-score ours against it. */
  follow(): void;
  toggle(): void;
  tune(): void;
  show(view: TruthView): void;
  readonly line: string | undefined;
  /** Whether the workers are tracing the view on screen (any change of the view abandons them). */
  readonly tracing: boolean;
}

function createTruthState(app: App, panel: () => ReturnType<typeof createPanel>): TruthState {
  const tracer = createTruthTracer(app, () => app.sceneGeometry());
  // The tracer's workers load the ray tracer once the page is idle, not when T is pressed.
  const idle = (window as { requestIdleCallback?: (run: () => void, options: { timeout: number }) => void }).requestIdleCallback;
  if (idle) idle(() => tracer.warm(), { timeout: 3000 });
  else setTimeout(() => tracer.warm(), 1000);
  const overlay = document.getElementById('truth') as HTMLCanvasElement;
  const legend = document.getElementById('legend')!;
  // The legend's bar in the difference view's own colours: ours - truth from -0.25 to 0.25.
  const stops = [-0.25, -0.125, 0, 0.125, 0.25].map((d) => {
    const rgba = new Uint8Array(4);
    writeTruthColour(rgba, 0, { truth: new Float32Array([0.5]), ours: new Float32Array([0.5 + d]) }, 0, 'difference');
    return `rgb(${rgba[0]}, ${rgba[1]}, ${rgba[2]})`;
  });
  legend.querySelector('i')!.style.background = `linear-gradient(to right, ${stops.join(', ')})`;
  let image: TruthImage | undefined;
  let view: TruthView = 'ours';
  let line: string | undefined;
  let tuning: AbortController | undefined;
  // What the truth depends on (scene, camera, mover, r), and what ours does besides (every AO setting).
  const truthKey = () => JSON.stringify([app.sceneLabel, app.orbit, app.mover, app.params.radius]);
  const oursKey = () => JSON.stringify([app.params.guardBand, ...AO_SETTING_NAMES.map((name) => app.params[name])]);
  let tracedFor = '';
  let scoredFor = '';
  let seenParams: Params | undefined;
  let seenOrbit: OrbitState | undefined;
  let seenMover: boolean | undefined;
  let seenScene: string | undefined;
  const rmseText = (traced: TruthImage) => `${traced.rmse.toFixed(4)}${traced.final ? '' : ` (preview, ${traced.rays} rays)`}`;
  const refresh = () => {
    overlay.style.display = image && view !== 'ours' ? 'block' : 'none';
    legend.style.display = image && view === 'difference' ? 'flex' : 'none';
    if (image && view !== 'ours') drawTruth(overlay, image, view);
    panel().showTruthState({ running: tracer.running, tuning: tuning !== undefined, view, rmse: image ? rmseText(image) : 'not traced yet' });
  };
  const drop = (why: string) => {
    tracer.cancel();
    tuning?.abort();
    image = undefined;
    line = why;
    refresh();
  };
  return {
    get line() {
      return line;
    },
    get tracing() {
      return tracer.running;
    },
    follow() {
      if (tuning) return;
      // The keys are built only when the settings or the orbit object changed (both are replaced,
      // never changed in place), not every frame.
      if (app.params === seenParams && app.orbit === seenOrbit && app.mover === seenMover && app.sceneLabel === seenScene) return;
      seenParams = app.params;
      seenOrbit = app.orbit;
      seenMover = app.mover;
      seenScene = app.sceneLabel;
      if ((tracer.running || image) && truthKey() !== tracedFor) return drop('truth: the view changed; trace again (T)');
      if (image && oursKey() !== scoredFor) {
        const key = (scoredFor = oursKey());
        const traced = image;
        void rescore(app, traced)
          .then((scored) => {
            // A later trace, a dropped image or later settings make this score stale.
            if (image !== traced || scoredFor !== key) return;
            image = scored;
            line = `truth (${scored.rays} rays): RMSE ${scored.rmse.toFixed(4)} for these settings`;
            refresh();
          })
          .catch((error: unknown) => drop(`truth: ${(error as Error).message}`));
      }
    },
    toggle() {
      if (tuning) return;
      if (tracer.running) return drop('truth: cancelled');
      tracedFor = truthKey();
      scoredFor = oursKey();
      image = undefined;
      line = 'truth: tracing...';
      if (view === 'ours') view = 'difference';
      refresh();
      const started = performance.now();
      void tracer
        .trace(
          (pass) => {
            image = pass;
            line = `truth ${pass.final ? '' : 'preview '}(${pass.rays} rays): RMSE ${pass.rmse.toFixed(4)}`;
            refresh();
          },
          (done, total) => {
            line = `truth: tracing ${Math.round((100 * done) / total)}%${image ? `, preview RMSE ${image.rmse.toFixed(4)}` : ''}`;
          },
        )
        .then((final) => {
          if (final) line = `truth (${final.rays} rays, ${((performance.now() - started) / 1000).toFixed(1)} s): RMSE ${final.rmse.toFixed(4)}`;
          refresh();
        })
        .catch((error: unknown) => {
          drop(`truth: ${(error as Error).message}`);
          messages.show('error', `tracing the truth failed: ${(error as Error).message}`);
        });
    },
    tune() {
      if (tuning) {
        tuning.abort();
        return;
      }
      if (!image?.final || tracer.running) {
        messages.show('info', 'trace the truth for this view first (T): tuning scores each setting against it');
        return;
      }
      const traced = image;
      const controller = (tuning = new AbortController());
      refresh();
      void tuneForView(app, traced, (done, total, best) => (line = `tuning ${app.params.technique}: ${done}/${total}, best RMSE ${best.toFixed(4)}`), controller.signal)
        .then((result) => {
          tuning = undefined;
          scoredFor = '';
          seenParams = undefined;
          if (result) messages.show('info', `tuned ${result.best.technique} for this view: RMSE ${result.rmse.toFixed(4)} (the settings before: ${result.before.toFixed(4)}), over ${result.scored} settings of the study's grid`);
          else line = 'tuning: cancelled, settings kept';
          panel().refresh(app.params);
          refresh();
        })
        .catch((error: unknown) => {
          tuning = undefined;
          messages.show('error', `tuning failed: ${(error as Error).message}`);
          refresh();
        });
    },
    show(next) {
      view = next;
      refresh();
    },
  };
}

/** The animation loop: render, refresh the panel when the app reverted a setting, update the overlay. */
function runLoop(app: App, panel: ReturnType<typeof createPanel>, hud: ReturnType<typeof createHud>, motion: { playing?: Playing }, truth: TruthState) {
  let previous = 0;
  let shown = app.params;
  /** What the last drawn frame showed: while the workers trace it, an unchanged view is not drawn again. */
  const drawn: { params?: Params; orbit?: OrbitState; width: number; height: number; pipeline?: App['pipeline'] } = { width: 0, height: 0 };
  let frameMs = 0;
  const frame = (now: number) => {
    try {
      if (motion.playing) stepPath(app, motion.playing);
      // A still view while the workers trace it is the frame already on screen: drawing it again
      // would only take the CPU and GPU time the trace needs (any change of the view or the
      // settings, or a pipeline made anew after a lost context, draws again; a change of the view
      // abandons the trace).
      const canvas = app.gl.canvas as HTMLCanvasElement;
      const still = truth.tracing && !app.mover && !motion.playing && drawn.params === app.params && drawn.orbit === app.orbit && drawn.width === canvas.width && drawn.height === canvas.height && drawn.pipeline === app.pipeline;
      if (!still) {
        app.render();
        drawn.params = app.params;
        drawn.orbit = app.orbit;
        drawn.width = canvas.width;
        drawn.height = canvas.height;
        drawn.pipeline = app.pipeline;
      }
      // The app may have changed the settings itself (a shader that failed to build reverts them).
      if (app.params !== shown) panel.refresh((shown = app.params));
      // Frame time as the interval between frames: what a user feels, GPU work included.
      truth.follow();
      // While a still view is not drawn, the overlay keeps the last drawn frames' time.
      if (!still && previous > 0) frameMs = now - previous;
      if (frameMs > 0) hud.update({ params: app.params, frameMs, gpu: app.timer.latest(), sceneLabel: app.sceneLabel, ...(truth.line ? { truth: truth.line } : {}) });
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

/** The page a person uses: overlay, panel, controls, URL and the loop. */
function startInteractive(app: App, openFiles: () => void, fitScene: { current?: (boundingRadius: number) => void }) {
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
  const motion: { playing?: Playing } = {};
  const truth = createTruthState(app, () => panel);
  const panel = createPanel(app.params, shownScene, app.sceneRadius, {
    change: (name: ParamName, value: unknown) => apply({ [name]: value } as Partial<Params>),
    scene: (name) => {
      shownScene = name;
      void app.loadBuiltin(name);
    },
    preset: (name) => apply(PRESETS[name]),
    openFiles,
    mover: (on) => {
      app.mover = on;
    },
    playPath: (path) => {
      if (motion.playing) {
        // Stopping puts the camera back where the path started.
        app.orbit = motion.playing.start;
        motion.playing = undefined;
      } else motion.playing = { path, start: app.orbit, frame: 0 };
      return motion.playing !== undefined;
    },
    overlayDetail: (on) => {
      hud.detailed = on;
    },
    copy: (form) => copySettings(app, form),
    traceTruth: () => truth.toggle(),
    tuneForView: () => truth.tune(),
    showTruth: (view) => truth.show(view),
    screenshot: () => {
      captureScreenshot(app)
        .then(({ png, json }) => {
          download(png, 'alchemy-ao.png');
          download(new Blob([json], { type: 'application/json' }), 'alchemy-ao.json');
        })
        .catch((error: unknown) => messages.show('error', String(error)));
    },
  });
  fitScene.current = (boundingRadius) => panel.fitScene(boundingRadius);
  window.addEventListener('keydown', (event) => {
    if (event.target instanceof HTMLInputElement || event.target instanceof HTMLTextAreaElement) return;
    if (event.key === 't' || event.key === 'T') return truth.toggle();
    if (event.key === 'u' || event.key === 'U') return truth.tune();
    if (event.key === 'a' || event.key === 'A') return apply({ aoEnabled: !app.params.aoEnabled });
    if (event.key === 's' || event.key === 'S') return apply({ debugView: app.params.debugView === 'split' ? 'final' : 'split' });
    if (event.key !== 'h' && event.key !== 'H') return;
    hud.detailed = !hud.detailed;
    panel.showOverlayDetail(hud.detailed);
  });
  attachControls(app);
  syncUrl(app);
  runLoop(app, panel, hud, motion, truth);
}

async function main() {
  sizeCanvas(options);
  const fitScene: { current?: (boundingRadius: number) => void } = {};
  const app = await createApp(
    canvas,
    patch,
    orbit,
    {
      message: (kind, text) => messages.show(kind, text),
      progress: ({ stage, done, total }) => {
        progress.textContent = stage === 'done' ? '' : `loading: ${stage} (${done}/${total})`;
      },
      sceneChanged: (_label, boundingRadius) => fitScene.current?.(boundingRadius),
    },
    options.test,
    options.scene,
  );
  for (const problem of problems) messages.show('warning', problem);
  if (options.obj) {
    await app.loadUrl(options.obj);
    // The URL's camera and radius are for the model it names: the model's own framing and scale
    // must not replace them.
    if (orbit) app.orbit = orbit;
    if (patch.radius !== undefined) app.setParams({ radius: patch.radius });
  }
  const openFiles = attachFiles(app);

  if (options.test) {
    // Loaded only here, so the interactive page's bundle carries none of the test API.
    const { exposeTestApi } = await import('../harness/in-page/test-api.js');
    exposeTestApi(app, canvas, messages, captureScreenshot, { tracer: (traced) => createTruthTracer(traced, () => traced.sceneGeometry()), tune: (tuned, image) => tuneForView(tuned, image, () => undefined) });
    for (let i = 0; i < options.frames; i++) app.render();
    Object.assign(window, { alchemyReady: true });
    return;
  }
  startInteractive(app, openFiles, fitScene);
}

main().catch((error: unknown) => {
  messages.show('error', String((error as Error)?.message ?? error));
  console.error(error);
});
