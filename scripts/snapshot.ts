/**
 * Renders demo views headless to PNG files, for a person to look at:
 *   npx tsx scripts/snapshot.ts out.png [key=value ...]   (e.g. debugView=aoRaw w=512 h=512)
 */
import { writeFileSync } from 'node:fs';
import { launchBrowser, startDemoServer } from '../harness/browser.js';
import { openDemo } from '../harness/demo-page.js';
import { encodePng } from '../harness/png.js';

const [out = 'snapshot.png', ...pairs] = process.argv.slice(2);
const query = Object.fromEntries(pairs.map((pair) => pair.split('=') as [string, string]));
const width = Number(query.w ?? 512);
const height = Number(query.h ?? 512);
delete query.w;
delete query.h;
const server = await startDemoServer();
const browser = await launchBrowser();
try {
  const demo = await openDemo(browser.browser, server.url, query, { width, height });
  writeFileSync(out, encodePng(await demo.canvas()));
  if (demo.problems.errors.length) console.error(demo.problems.errors.join('\n'));
  console.log(`wrote ${out}`);
} finally {
  await browser.close();
  await server.close();
}
