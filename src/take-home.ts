/**
 * The settings on screen in forms an app takes home: the AO patch itself (what differs from the
 * defaults, and only what the technique reads), as JSON and as code for AlchemyAOPass and
 * createAOOnly. The demo's copy buttons call these; a browser test pastes the three.js snippet
 * into the three.js example and reads the same settings back.
 */
import {
  AO_SETTING_NAMES,
  defaultParams,
  paramNames,
  sameSetting,
  schema,
  STUDY_ONLY_NAMES,
  techniqueReads,
  validateParams,
  type ParamName,
  type ParamSpec,
  type Params,
} from './params.js';

/**
 * The AO settings of `params` that differ from the defaults and that its technique reads, with
 * `technique` first: what the rest are read by comes first to a person reading the snippet.
 */
export function aoPatch(params: Params): Partial<Params> {
  const defaults = defaultParams();
  const patch: Record<string, unknown> = {};
  if (params.technique !== defaults.technique) patch.technique = params.technique;
  for (const name of AO_SETTING_NAMES) {
    if (name === 'technique' || !techniqueReads(name, params.technique) || sameSetting(params[name], defaults[name])) continue;
    patch[name] = structuredClone(params[name]);
  }
  return patch as Partial<Params>;
}

/**
 * A value as JavaScript source: numbers as the shortest text that reads back exactly, strings in
 * single quotes with every quote, backslash and line break escaped (the settings are validated
 * first, so a string is an option of the schema; the escape is what keeps the text inert anyway).
 */
function valueSource(value: unknown): string {
  if (typeof value === 'string') return `'${value.replace(/[\\'\n\r\u2028\u2029]/g, (c) => `\\u${c.charCodeAt(0).toString(16).padStart(4, '0')}`)}'`;
  if (Array.isArray(value)) return `[${value.map(valueSource).join(', ')}]`;
  return JSON.stringify(value);
}

/** A JavaScript literal of the patch, one setting a line. */
function literal(patch: Partial<Params>, indent: string): string {
  const entries = Object.entries(patch).map(([name, value]) => `${indent}  ${name}: ${valueSource(value)},`);
  return entries.length ? `{\n${entries.join('\n')}\n${indent}}` : '{}';
}

export type SnippetTarget = 'three' | 'aoOnly';

/** Code that applies `params`' AO settings to an AlchemyAOPass named `ao` ('three') or passes them to createAOOnly's render ('aoOnly'). */
export function settingsSnippet(params: Params, target: SnippetTarget): string {
  // Settings an app built by hand, checked as a frame checks them: no text reaches the code unchecked.
  validateParams(params);
  if (target !== 'three' && target !== 'aoOnly') throw new RangeError(`alchemy-ao: settingsSnippet target '${String(target)}' is not one of 'three', 'aoOnly'`);
  const patch = aoPatch(params);
  const note = Object.keys(patch).length ? '// alchemy-ao settings: those that differ from the defaults' : '// alchemy-ao at its defaults: nothing to set';
  if (target === 'three') {
    // The pass's configuration has no study knob (STUDY_ONLY_NAMES): one set here is said, not written.
    const knobs = Object.keys(patch).filter((name) => (STUDY_ONLY_NAMES as string[]).includes(name));
    for (const name of knobs) delete (patch as Record<string, unknown>)[name];
    const left = knobs.length ? `\n// left out: ${knobs.join(', ')} (study knobs; the three.js pass keeps their defaults, createAOOnly takes them)` : '';
    return `${note}${left}\nObject.assign(ao.configuration, ${literal(patch, '')});\n`;
  }
  return `${note}\nconst settings = ${literal(patch, '')};\nconst obscurance = ao.render({ depth, projection }, settings); // each frame\n`;
}

/** The settings (every one that differs from the defaults, shading and view included) and the camera, as the demo's JSON. */
export function settingsJson(params: Params, camera?: unknown): string {
  const defaults = defaultParams();
  const settings = Object.fromEntries(paramNames.filter((name) => !sameSetting(params[name], defaults[name])).map((name) => [name, params[name]]));
  return `${JSON.stringify(camera === undefined ? { settings } : { settings, camera }, null, 2)}\n`;
}
