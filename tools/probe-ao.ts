import { launchBrowser, startDemoServer } from './harness.js';
import { openDemo } from './demo-page.js';
const server = await startDemoServer();
const browser = await launchBrowser();
const demo = await openDemo(browser.browser, server.url, {});
const probes = await demo.call<Record<string, [number, number, number]>>('probes');
for (const q of [{}, { intensity: 0.15, contrast: 3 }, { intensity: 0.3, contrast: 2 }, {intensity: 0.2, contrast: 1}]) {
  await demo.call('setParams', { ...q });
  const img = await demo.target('aoRaw');
  const imgB = await demo.target('ao');
  const out: Record<string, string> = {};
  for (const [k, p] of Object.entries(probes)) {
    const [x, y] = await demo.call<[number, number]>('project', p);
    let s = 0, sb = 0, n = 0;
    for (let dy = -1; dy <= 1; dy++) for (let dx = -1; dx <= 1; dx++) { const i = ((Math.floor(y) + dy) * img.width + Math.floor(x) + dx) * 4; s += img.data[i]!; sb += imgB.data[i]!; n++; }
    out[k] = `raw ${(s / n).toFixed(3)} blur ${(sb / n).toFixed(3)} @${x.toFixed(0)},${y.toFixed(0)}`;
  }
  console.log(JSON.stringify(q), out);
}
console.log(demo.problems.errors);
await browser.close(); await server.close();
