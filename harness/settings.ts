/**
 * Settings as the instruments record and key them: a patch over the defaults written out in
 * full, and the key of an image, which holds every setting that changes it.
 */
import { defaultParams, withParams, type Params } from '../src/params.js';

/**
 * A patch's full settings: every parameter given, so no setting of an earlier configuration
 * carries over in a page (what the page shows, the debug view, is left to it).
 */
export function settingsOf(patch: Partial<Params>): Partial<Params> {
  const { debugView: _view, ...rest } = withParams(defaultParams(), patch);
  return rest;
}

/**
 * The key of the image `patch` renders: its full settings, so two configurations that differ in
 * any setting that changes the image (the sample space, say) never share a cached result.
 */
export const imageKey = (patch: Partial<Params>): string => JSON.stringify(settingsOf(patch));
