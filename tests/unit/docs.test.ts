import { execFileSync } from 'node:child_process';
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { repoRoot } from '../../harness/paths.js';
import { generated, replaceBlock } from '../../scripts/docs.js';

describe('the API docs (npm run docs: typedoc to docs/api)', () => {
  it('build without a warning: every exported function and class has TSDoc, every link resolves', () => {
    // typedoc.json sets treatWarningsAsErrors, so a missing doc comment fails this.
    expect(() => execFileSync('npx', ['typedoc', '--emit', 'none'], { cwd: repoRoot, stdio: 'pipe', encoding: 'utf8' })).not.toThrow();
  }, 60_000);
});

describe('the generated docs (npm run docs:generate)', () => {
  it('are what the schema and docs/data/ give: README blocks, parameters, study and performance pages', () => {
    for (const { file, content } of generated()) expect(readFileSync(join(repoRoot, file), 'utf8'), `${file} is stale: npm run docs:generate`).toBe(content);
  });

  it('would see a stale block (the check can fail)', () => {
    const readme = readFileSync(join(repoRoot, 'README.md'), 'utf8');
    expect(replaceBlock(readme, 'params', 'stale')).not.toBe(generated().find((g) => g.file === 'README.md')!.content);
  });

  it('keep the README a product page: at most 12 KB, every local link resolves', () => {
    const readme = readFileSync(join(repoRoot, 'README.md'), 'utf8');
    expect(Buffer.byteLength(readme)).toBeLessThanOrEqual(12 * 1024);
    for (const [, target] of readme.matchAll(/\]\(((?!https?:|#)[^)\s]+)\)/g)) expect(() => readFileSync(join(repoRoot, target!.replace(/#.*$/, ''))), target).not.toThrow();
  });

  it('name no run date or session in src/, shaders/ or the README (a run is named in docs/ only)', () => {
    const files = [...execFileSync('git', ['ls-files', 'src', 'shaders'], { cwd: repoRoot, encoding: 'utf8' }).split('\n').filter(Boolean), 'README.md'];
    for (const file of files) {
      const text = readFileSync(join(repoRoot, file), 'utf8');
      expect(text, file).not.toMatch(/\b20\d\d-\d\d-\d\d\b/);
      expect(text, file).not.toMatch(/\b(this|previous|last) session\b|\bthe run of\b|\bREADME, Performance\b/i);
    }
  });
});
