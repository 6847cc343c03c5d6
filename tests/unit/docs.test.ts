import { execFileSync } from 'node:child_process';
import { describe, expect, it } from 'vitest';
import { repoRoot } from '../../tools/paths.js';

describe('the API docs (npm run docs: typedoc to docs/api)', () => {
  it('build without a warning: every exported function and class has TSDoc, every link resolves', () => {
    // typedoc.json sets treatWarningsAsErrors, so a missing doc comment fails this.
    expect(() => execFileSync('npx', ['typedoc', '--emit', 'none'], { cwd: repoRoot, stdio: 'pipe', encoding: 'utf8' })).not.toThrow();
  }, 60_000);
});
