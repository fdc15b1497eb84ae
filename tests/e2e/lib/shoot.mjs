// A developer's tool, not a test: `node tests/e2e/lib/shoot.mjs 'demo=x&lang=pl' name [width] [playMs]`
// serves the production build, opens the query in the headless Chromium with the GPU flags, waits until the
// demo is ready (and, with playMs, presses Play and lets it run that long), and writes a full-page
// screenshot to test-output/e2e/shot-<name>.png (for looking at a demo).
import { serve } from './server.mjs';
import { launch, openPage, screenshotPath } from './browser.mjs';
import { DIST, ready } from './app.mjs';

const [query, name = 'page', width = '1280', playMs = '0'] = process.argv.slice(2);
const server = await serve(DIST);
const context = await launch();
const { page, problems } = await openPage(context);
await page.setViewportSize({ width: Number(width), height: 900 });
await page.goto(`${server.url}?${query}`);
await ready(page);
if (Number(playMs) > 0) {
  await page.click('button.play');
  await page.waitForTimeout(Number(playMs));
  await page.click('button.play');
}
const path = screenshotPath(`shot-${name}`);
await page.screenshot({ path, fullPage: true });
console.log(path, problems.length ? `\nproblems:\n${problems.join('\n')}` : '');
await context.close();
await server.close();
