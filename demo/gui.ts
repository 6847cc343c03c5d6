/**
 * The lil-gui panel, built from the schema (and the demo's own settings): presets and actions on
 * top, then one folder per group with one controller per setting, each with its documentation as
 * a tooltip. No range or default is written here; a length's slider follows the scene's size.
 */
import GUI, { type Controller } from 'lil-gui';
import { schema, PRESET_NAMES, SLICE_TECHNIQUES, type NumberParam, type ParamGroup, type ParamName, type ParamSpec, type Params, type PresetName } from 'alchemy-ao';
import { PARAM_DOCS, paramNames, SLICE_MAX_STEPS, sliceLayout } from 'alchemy-ao/internals';
import { type CameraPath } from 'alchemy-ao/scene';
import { demoSettings, NARROW_SCREEN, type DemoScene } from './settings.js';

const FOLDERS: Record<ParamGroup, string> = { ao: 'Ambient obscurance', blur: 'Filter', temporal: 'Temporal accumulation', shading: 'Shading', view: 'View' };

/** Settings shown at the panel's top, beside the presets, rather than in their group's folder: what a person tries first. */
const TOP_LEVEL: readonly ParamName[] = ['technique'];


export interface PanelActions {
  change(name: ParamName, value: unknown): void;
  scene(name: DemoScene): void;
  preset(name: PresetName): void;
  openFiles(): void;
  screenshot(): void;
  /** Shows or hides the room's moving object. */
  mover(on: boolean): void;
  /** Starts `path`, or stops the one playing; returns whether one is playing now. */
  playPath(path: CameraPath): boolean;
  /** Lists every setting in the overlay too, or goes back to its few lines. */
  overlayDetail(on: boolean): void;
  /** Copies the current settings to the clipboard: as a link, as JSON, or as code for the three.js pass or the AO-only mode. */
  copy(form: TakeHome): void;
  /** Starts tracing the ray-traced truth for the view on screen, or cancels the trace running. */
  traceTruth(): void;
  /** What is drawn over the canvas once a truth is traced. */
  showTruth(show: TruthView): void;
  /** Scores the study's grid for the technique on screen against the traced truth and applies the closest, or cancels the tuning running. */
  tuneForView(): void;
}

/** The views of a traced truth: none over the frame, the truth itself, or ours minus the truth. */
export const TRUTH_VIEWS = ['ours', 'truth', 'difference'] as const;
export type TruthView = (typeof TRUTH_VIEWS)[number];

/** The forms the settings are copied in. */
export const TAKE_HOME = { link: 'copy link to this view', json: 'copy settings as JSON', three: 'copy AlchemyAOPass snippet', aoOnly: 'copy createAOOnly snippet' } as const;
export type TakeHome = keyof typeof TAKE_HOME;

export interface Panel {
  /** Shows `params` (after a change that did not come from the panel). */
  refresh(params: Params): void;
  /** Fits the length sliders to a scene of this bounding radius. */
  fitScene(boundingRadius: number): void;
  /** Shows the overlay switch's state (after the H key changed it). */
  showOverlayDetail(on: boolean): void;
  /** Shows the trace's state: its button's label, the view, and the RMSE line. */
  showTruthState(state: { running: boolean; tuning: boolean; view: TruthView; rmse: string }): void;
  dispose(): void;
}

/** The slider's upper end: the schema's max, or for an unbounded setting its sliderMax (times the scene's bounding radius for a length). */
function sliderMax(spec: NumberParam, boundingRadius: number): number {
  if (Number.isFinite(spec.max)) return spec.max;
  return (spec.sliderMax ?? 1) * (spec.length ? boundingRadius : 1);
}

/** A length's slider moves in steps of at most a thousandth of its range, so a small scene still gets a smooth slider. */
const sliderStep = (spec: NumberParam, max: number) => (spec.length ? Math.min(spec.step, max / 1000) : spec.step);

function addController(folder: GUI, model: Record<string, unknown>, name: string, spec: ParamSpec, sceneRadius: number): Controller {
  switch (spec.kind) {
    case 'number':
      return folder.add(model, name, spec.min, sliderMax(spec, sceneRadius), sliderStep(spec, sliderMax(spec, sceneRadius)));
    case 'enum':
      return folder.add(model, name, [...spec.options]);
    case 'boolean':
      return folder.add(model, name);
    case 'color':
      return folder.addColor(model, name);
  }
}

export function createPanel(params: Params, scene: DemoScene, sceneRadius: number, actions: PanelActions): Panel {
  const gui = new GUI({ title: 'alchemy-ao' });
  const model = { ...structuredClone(params), scene } as Record<string, unknown>;
  const top = { preset: 'default' as PresetName, 'open OBJ + MTL + textures...': actions.openFiles, 'save screenshot (PNG + JSON)': actions.screenshot };
  gui.add(top, 'preset', PRESET_NAMES).onChange((name: PresetName) => actions.preset(name)).domElement.title = "Apply a named parameter set: the thesis' settings, the tuned ones, or the defaults.";
  gui.add(top, 'open OBJ + MTL + textures...');
  gui.add(top, 'save screenshot (PNG + JSON)');
  const folders = new Map<ParamGroup, GUI>();
  const folder = (group: ParamGroup) => folders.get(group) ?? folders.set(group, gui.addFolder(FOLDERS[group])).get(group)!;
  const controllers: Controller[] = [];
  const lengths: { controller: Controller; spec: NumberParam }[] = [];
  /** The settings only some techniques read, greyed out while another is chosen. */
  const perTechnique: { controller: Controller; techniques: readonly string[] }[] = [];
  const showTechnique = (technique: string) => {
    for (const { controller, techniques } of perTechnique) controller.enable(techniques.includes(technique));
  };
  const layout = { reads: '' };
  let layoutController: Controller | undefined;
  let samplesController: Controller | undefined;
  const showLayout = (settings: Params) => {
    const { slices, steps } = sliceLayout(settings);
    const slice = (SLICE_TECHNIQUES as readonly string[]).includes(settings.technique);
    layout.reads = slice ? `${slices} x 2 x ${steps} = ${2 * slices * steps}` : '-';
    layoutController?.updateDisplay();
    // The slider ends where the slices' marches do (a larger N is refused: settingsProblem).
    samplesController?.max(slice ? 2 * settings.slices * SLICE_MAX_STEPS : schema.samples.max).updateDisplay();
  };
  for (const name of paramNames) {
    const spec: ParamSpec = schema[name];
    const controller = addController(TOP_LEVEL.includes(name) ? gui : folder(spec.group), model, name, spec, sceneRadius);
    controller.name(spec.label + (spec.compileTime ? ' *' : ''));
    controller.domElement.title = PARAM_DOCS[name] + (spec.compileTime ? ' (* rebuilds a shader)' : '');
    // Sliders report every step; recompiling a shader per step would stall the tab.
    if (spec.compileTime && spec.kind === 'number') controller.onFinishChange((value: unknown) => actions.change(name, value));
    else controller.onChange((value: unknown) => actions.change(name, Array.isArray(value) ? [...value] : value));
    if (spec.kind === 'number' && spec.length) lengths.push({ controller, spec });
    if (spec.techniques) perTechnique.push({ controller, techniques: spec.techniques });
    if (name === 'samples') {
      samplesController = controller;
      // How a slice estimator spends N (sliceLayout): a rounded N reads what this row says.
      layoutController = folder(spec.group).add(layout, 'reads').name('reads: slices x 2 x steps').disable();
      layoutController.domElement.title = `The depths GTAO and the bitmask read for N: slices x 2 sides x N / (2 slices) steps a side, rounded, at most ${SLICE_MAX_STEPS} steps a side.`;
    }
    if (name === 'technique') controller.onChange((value: string) => {
      showTechnique(value);
      actions.change(name, value);
    });
    controllers.push(controller);
  }
  showTechnique(params.technique);
  showLayout(params);
  const sceneSpec = demoSettings.scene;
  const sceneController = folder(sceneSpec.group).add(model, 'scene', [...sceneSpec.options]).name(sceneSpec.label).onChange((name: DemoScene) => actions.scene(name));
  sceneController.domElement.title = sceneSpec.doc;
  const { mover, cameraPath } = demoSettings;
  const motion = { mover: mover.value, cameraPath: cameraPath.value as CameraPath, play: () => undefined as unknown };
  const moverController = folder(mover.group).add(motion, 'mover').name(mover.label).onChange((on: boolean) => actions.mover(on));
  moverController.domElement.title = mover.doc;
  folder(cameraPath.group).add(motion, 'cameraPath', [...cameraPath.options]).name(cameraPath.label).domElement.title = cameraPath.doc;
  const play = folder(cameraPath.group).add(motion, 'play').name('play camera path');
  motion.play = () => play.name(actions.playPath(motion.cameraPath) ? 'stop camera path' : 'play camera path');
  play.domElement.title = 'Plays the chosen camera path forth and back (again to stop); turn temporal on and off while it plays.';
  const overlay = { detail: false };
  const overlayController = folder('view').add(overlay, 'detail').name('overlay: all settings (H)').onChange((on: boolean) => actions.overlayDetail(on));
  overlayController.domElement.title = 'The overlay in the corner shows technique, frame and GPU times and the renderer; this adds every AO setting and the browser strings.';
  const truthFolder = gui.addFolder('Ray-traced truth');
  const truth = { trace: () => actions.traceTruth(), tune: () => actions.tuneForView(), show: 'ours' as TruthView, rmse: 'not traced yet' };
  const traceButton = truthFolder.add(truth, 'trace').name('trace the truth for this view (T)');
  traceButton.domElement.title = "Ray-traces the AO the study scores against (cosine-weighted rays bounded at r, against the scene's own triangles) for the view on screen, in workers: a preview first, then 256 rays per point. Moving the camera abandons it.";
  const showController = truthFolder.add(truth, 'show', [...TRUTH_VIEWS]).name('show').onChange((view: TruthView) => actions.showTruth(view));
  showController.domElement.title = 'ours: the frame as it is; truth: the ray-traced AO; difference: ours minus the truth (blue where ours is darker, red where lighter, full colour at 0.25).';
  const rmseController = truthFolder.add(truth, 'rmse').name('RMSE').disable();
  const tuneButton = truthFolder.add(truth, 'tune').name('tune for this view (U)');
  tuneButton.domElement.title = "Scores the study's auto-tune grid for the technique on screen against the traced truth, one setting a frame, and applies the closest (your settings count as one, so it is never further).";
  const home = gui.addFolder('Take it home');
  const copies = Object.fromEntries(Object.keys(TAKE_HOME).map((form) => [form, () => actions.copy(form as TakeHome)]));
  for (const [form, label] of Object.entries(TAKE_HOME)) home.add(copies, form).name(label);
  home.controllers[0]!.domElement.title = 'A link that opens this page with these settings and this camera.';
  // The page opens with the frame in view: every folder folded (the panel would otherwise cover
  // a quarter of a desktop window and most of a phone's), and on a narrow screen the panel too.
  for (const child of gui.folders) child.close();
  if (window.innerWidth <= NARROW_SCREEN) gui.close();
  return {
    refresh(next) {
      for (const name of paramNames) model[name] = structuredClone(next[name]);
      for (const controller of controllers) controller.updateDisplay();
      showTechnique(next.technique);
      showLayout(next);
    },
    showTruthState({ running, tuning, view, rmse }) {
      traceButton.name(running ? 'cancel the trace (T)' : 'trace the truth for this view (T)');
      tuneButton.name(tuning ? 'cancel the tuning (U)' : 'tune for this view (U)');
      truth.show = view;
      truth.rmse = rmse;
      showController.updateDisplay();
      rmseController.updateDisplay();
    },
    showOverlayDetail(on) {
      overlay.detail = on;
      overlayController.updateDisplay();
    },
    fitScene(boundingRadius) {
      for (const { controller, spec } of lengths) {
        const max = sliderMax(spec, boundingRadius);
        controller.max(max).step(sliderStep(spec, max)).updateDisplay();
      }
    },
    dispose: () => gui.destroy(),
  };
}
