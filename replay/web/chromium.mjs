// Opens a replay page in Debian's headless chromium through playwright-core (pinned in package.json),
// for the browser test and the video (render_video.mjs). The flags keep chromium off the network
// (a closed machine refuses its background connections) and give it a new empty profile.
import { chromium } from 'playwright-core';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { pathToFileURL } from 'node:url';

export const CHROMIUM = process.env.EMUSIM_CHROMIUM || '/usr/bin/chromium';

// {browser, page, errors, close()}: `errors` collects the console's errors and the page's uncaught
// exceptions from the start. The page is loaded and window.emusimReplay.ready awaited.
export async function openReplay(htmlPath, { width = 1280, height = 720, timeout_ms = 60000 } = {}) {
  if (!fs.existsSync(CHROMIUM)) throw new Error(`${CHROMIUM} not found (apt-get install chromium)`);
  if (!fs.existsSync(htmlPath)) throw new Error(`${htmlPath}: no such page`);
  const profile = fs.mkdtempSync(path.join(os.tmpdir(), 'emusim-chromium-'));
  const context = await chromium.launchPersistentContext(profile, {
    executablePath: CHROMIUM,
    headless: true,
    viewport: { width, height },
    deviceScaleFactor: 1,
    args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
           '--disable-background-networking', '--disable-component-update', '--disable-sync',
           // WebGL without a GPU: chromium's software renderer (SwiftShader), which it no longer
           // falls back to by itself.
           '--enable-unsafe-swiftshader', '--use-angle=swiftshader'],
  });
  const close = async () => {
    await context.close().catch(() => {});
    fs.rmSync(profile, { recursive: true, force: true });
  };
  try {
    const page = context.pages()[0] || (await context.newPage());
    const errors = [];
    page.on('console', (msg) => { if (msg.type() === 'error') errors.push(`console: ${msg.text()}`); });
    page.on('pageerror', (err) => errors.push(`page error: ${err.message}`));
    // Nothing may leave the machine: the page is self-contained, so any request but file:// is a bug.
    await page.route((url) => url.protocol !== 'file:' && url.protocol !== 'data:' && url.protocol !== 'blob:',
                     (route) => { errors.push(`network request: ${route.request().url()}`); route.abort(); });
    await page.goto(pathToFileURL(path.resolve(htmlPath)).href, { timeout: timeout_ms });
    await page.waitForFunction(() => window.emusimReplay && window.emusimReplay.ready, null, { timeout: timeout_ms });
    const info = await page.evaluate(async () => {
      try {
        const r = await window.emusimReplay.ready;
        return { duration_s: r.duration_s, frames: r.frames };
      } catch (err) {
        return { error: String(err && err.message || err) };
      }
    });
    if (info.error) throw new Error(`the page could not show the replay: ${info.error}`);
    return { page, errors, close, ...info };
  } catch (err) {
    await close();
    throw err;
  }
}
