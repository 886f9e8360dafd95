// Opens a replay page in headless chromium (web/chromium.mjs), checks what the page says of its
// animation, and takes three screenshots of the 3D view for check_screens.py: the background (model
// hidden), the scene at 20 % and 70 % of the animation, and at 20 % again (the control: the
// same time draws the same picture). Fails on any console error.
// usage: node browser_test.mjs WEB_BUILD_DIR PAGE OUT_DIR EXPECTED_DURATION_S EXPECTED_FRAMES
import path from 'node:path';
import { pathToFileURL } from 'node:url';

const [web, page, out, durationText, framesText] = process.argv.slice(2);
const { openReplay } = await import(pathToFileURL(path.join(web, 'chromium.mjs')).href);

function fail(message) {
  console.error(`FAIL: ${message}`);
  process.exitCode = 1;
}

const replay = await openReplay(page, { width: 1280, height: 720 });
try {
  console.log(`ready: duration_s ${replay.duration_s}, frames ${replay.frames}`);
  // As the caller expects (the test .glb: 2 s over 41 frames; a real run: its coordinates.mot). The
  // .glb's times are float32: 1e-6 relative.
  if (Math.abs(replay.duration_s - Number(durationText)) > 1e-6 * Math.max(1, Number(durationText))) fail(`duration_s ${replay.duration_s}, expected ${durationText}`);
  if (replay.frames !== Number(framesText)) fail(`frames ${replay.frames}, expected ${framesText}`);
  const view = replay.page.locator('#view canvas');
  await replay.page.evaluate(() => window.emusimReplay.setModelVisible(false));
  await view.screenshot({ path: path.join(out, 'background.png') });
  await replay.page.evaluate(() => window.emusimReplay.setModelVisible(true));
  for (const [name, fraction] of [['t1', 0.2], ['t2', 0.7], ['t1_again', 0.2]]) {
    const t = await replay.page.evaluate((f) => window.emusimReplay.setTime(f * window.emusimReplay.duration_s), fraction);
    const label = await replay.page.locator('#time').textContent();
    console.log(`${name}: setTime -> ${t.toFixed(3)} s, the page shows "${label}"`);
    if (!label.startsWith(t.toFixed(2))) fail(`the time label "${label}" does not show ${t.toFixed(2)}`);
    await view.screenshot({ path: path.join(out, `${name}.png`) });
  }
  await replay.page.screenshot({ path: path.join(out, 'page.png') });
  if (replay.errors.length) fail(`the console showed errors:\n  ${replay.errors.join('\n  ')}`);
  else console.log('console: no error');
} finally {
  await replay.close();
}
