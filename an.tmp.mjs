import { build } from 'esbuild';
import { readFileSync } from 'node:fs';
import { gzipSync } from 'node:zlib';
const strip = (s) => s.replace(/\/\*[\s\S]*?\*\//g, '').split('\n').map((l) => l.replace(/\/\/.*$/, '').trim()).filter((l) => l !== '').join('\n');
const entry = process.argv[2];
const r = await build({ stdin: { contents: entry, resolveDir: '/work/main', loader: 'ts' }, bundle: true, minify: true, write: false, metafile: true, format: 'esm', external: ['three', 'three/*', 'postprocessing', 'gl-matrix'],
  plugins: [{ name: 'glsl', setup(b) { b.onResolve({ filter: /\.glsl\?raw$/ }, (a) => ({ path: new URL(a.path.replace('?raw',''), 'file://' + a.resolveDir + '/').pathname, namespace: 'glsl' })); b.onLoad({ filter: /.*/, namespace: 'glsl' }, (a) => ({ contents: 'export default ' + JSON.stringify(strip(readFileSync(a.path, 'utf8'))), loader: 'js' })); } }] });
const out = r.outputFiles[0].text;
console.log('total min', out.length, 'gz', gzipSync(out).length);
const inputs = Object.entries(Object.values(r.metafile.outputs)[0].inputs).sort((a, b) => b[1].bytesInOutput - a[1].bytesInOutput);
for (const [k, v] of inputs.slice(0, 40)) console.log(v.bytesInOutput, k);
