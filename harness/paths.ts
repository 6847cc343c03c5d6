/** Where things are, for Node-side scripts and tests. */
import { existsSync } from 'node:fs';
import { resolve } from 'node:path';
import { fileURLToPath } from 'node:url';

export const repoRoot = resolve(fileURLToPath(new URL('.', import.meta.url)), '..');

/**
 * The shared test models (../shared/models beside the checkout), or ALCHEMY_SHARED_MODELS.
 * Undefined when absent: callers skip with a message instead of failing.
 */
export function sharedModelsDir(): string | undefined {
  const dir = process.env.ALCHEMY_SHARED_MODELS ?? resolve(repoRoot, '../shared/models');
  return existsSync(dir) ? dir : undefined;
}
