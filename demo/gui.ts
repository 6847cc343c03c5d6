/**
 * The lil-gui panel, built from the schema: presets and actions on top, then one folder per
 * group with one controller per parameter, each with its documentation as a tooltip. No range
 * or default is written here.
 */
import GUI, { type Controller } from 'lil-gui';
import { paramNames, schema, type ParamGroup, type ParamName, type ParamSpec, type Params } from '../src/params.js';
import { PRESET_NAMES, type PresetName } from '../src/presets.js';

const FOLDERS: Record<ParamGroup, string> = { ao: 'Ambient obscurance', blur: 'Filter', shading: 'Shading', view: 'View' };

export interface PanelActions {
  change(name: ParamName, value: unknown): void;
  preset(name: PresetName): void;
  openFiles(): void;
  screenshot(): void;
}

export interface Panel {
  /** Shows `params` (after a change that did not come from the panel). */
  refresh(params: Params): void;
  dispose(): void;
}

export function createPanel(params: Params, actions: PanelActions): Panel {
  const gui = new GUI({ title: 'alchemy-ao' });
  const model = structuredClone(params) as Record<string, unknown>;
  const top = { preset: 'default' as PresetName, 'open OBJ + MTL + textures...': actions.openFiles, 'save screenshot (PNG + JSON)': actions.screenshot };
  gui.add(top, 'preset', PRESET_NAMES).onChange((name: PresetName) => actions.preset(name)).domElement.title = "Apply a named parameter set: the thesis' settings, or the defaults.";
  gui.add(top, 'open OBJ + MTL + textures...');
  gui.add(top, 'save screenshot (PNG + JSON)');
  const folders = new Map<ParamGroup, GUI>();
  const controllers: Controller[] = [];
  for (const name of paramNames) {
    const spec: ParamSpec = schema[name];
    let folder = folders.get(spec.group);
    if (!folder) folders.set(spec.group, (folder = gui.addFolder(FOLDERS[spec.group])));
    let controller: Controller;
    switch (spec.kind) {
      case 'number':
        controller = folder.add(model, name, spec.min, spec.max, spec.step);
        break;
      case 'enum':
        controller = folder.add(model, name, [...spec.options]);
        break;
      case 'boolean':
        controller = folder.add(model, name);
        break;
      case 'color':
        controller = folder.addColor(model, name);
        break;
    }
    controller.name(spec.label + (spec.compileTime ? ' *' : ''));
    controller.domElement.title = spec.doc + (spec.compileTime ? ' (* rebuilds a shader)' : '');
    // Sliders report every step; recompiling a shader per step would stall the tab.
    if (spec.compileTime && spec.kind === 'number') controller.onFinishChange((value: unknown) => actions.change(name, value));
    else controller.onChange((value: unknown) => actions.change(name, Array.isArray(value) ? [...value] : value));
    controllers.push(controller);
  }
  return {
    refresh(next) {
      for (const name of paramNames) model[name] = structuredClone(next[name]);
      for (const controller of controllers) controller.updateDisplay();
    },
    dispose: () => gui.destroy(),
  };
}
