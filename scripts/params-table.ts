/**
 * The README's parameter table, generated from the schema. `npm run docs:params` rewrites the
 * block between the params markers; tests/unit/params.test.ts fails when it is stale.
 */
import { readFileSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { paramNames, schema, type ParamSpec } from '../src/params.js';
import { repoRoot } from '../tools/paths.js';

function range(spec: ParamSpec): string {
  switch (spec.kind) {
    case 'number':
      return `${spec.min} to ${spec.max}${spec.integer ? ', integer' : ''}`;
    case 'enum':
      return spec.options.map((o) => `\`${o}\``).join(', ');
    case 'boolean':
      return 'true / false';
    case 'color':
      return 'RGB, each 0 to 1';
  }
}

function shown(spec: ParamSpec): string {
  return spec.kind === 'color' ? `[${spec.value.join(', ')}]` : String(spec.value);
}

export function paramsTable(): string {
  const rows = paramNames.map((name) => {
    const spec: ParamSpec = schema[name];
    const symbol = spec.kind === 'number' && spec.symbol ? ` (${spec.symbol})` : '';
    return `| \`${name}\`${symbol} | ${spec.group} | ${shown(spec)} | ${range(spec)} | ${spec.doc}${spec.compileTime ? ' Rebuilds a shader.' : ''} |`;
  });
  return ['| parameter | group | default | range | what it does |', '|---|---|---|---|---|', ...rows].join('\n');
}

if (process.argv[1] === fileURLToPath(import.meta.url)) {
  const file = join(repoRoot, 'README.md');
  const readme = readFileSync(file, 'utf8');
  const start = '<!-- params:start -->';
  const end = '<!-- params:end -->';
  const a = readme.indexOf(start);
  const b = readme.indexOf(end);
  if (a < 0 || b < 0) throw new Error('README.md has no params markers');
  writeFileSync(file, `${readme.slice(0, a + start.length)}\n${paramsTable()}\n${readme.slice(b)}`);
  console.log('README.md parameter table updated');
}
