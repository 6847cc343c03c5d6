/**
 * Screenshots the interactive demo page (panel, overlay and all) as a person sees it:
 *   npx tsx scripts/screenshot.ts out.png [query]
 * Fails when the page reports an error.
 */
import { writeFileSync } from 'node:fs';
import { launchBrowser, openPage, startDemoServer } from '../harness/browser.js';

const [out = 'screenshot.png', query = ''] = process.argv.slice(2);
const server = await startDemoServer();
const browser = await launchBrowser();
try {
  const { page, problems } = await openPage(browser.browser, `${server.url}/${query ? `?${query}` : ''}`, { width: 1024, height: 640 });
  // Let a few frames render so the overlay has an FPS to show.
  await page.waitForFunction(() => (document.getElementById('hud')?.textContent ?? '').includes('fps'), { timeout: 120_000 });
  await new Promise((resolve) => setTimeout(resolve, 1500));
  writeFileSync(out, await page.screenshot({ type: 'png' }));
  if (problems.errors.length) throw new Error(problems.errors.join('\n'));
  console.log(`wrote ${out}`);
} finally {
  await browser.close();
  await server.close();
}
