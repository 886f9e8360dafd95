#!/usr/bin/env node
// The replay video (issue 24, --video): renders N frames of a replay page evenly over its animation
// in headless chromium (window.emusimReplay.setTime, then a screenshot per frame) and encodes them
// into an MP4 with Debian's ffmpeg: H.264 (libx264, yuv420p) where ffmpeg has it, else MPEG-4 part 2.
//
// usage: node render_video.mjs --page replay.html --out replay.mp4 [--frames 120] [--fps 30]
//                              [--width 1280] [--height 720] [--frame-png K:PATH]
// --frame-png K:PATH also keeps frame K (0-based) as a PNG (the README's figure).
// Exit 0 when the MP4 is written; 2 on a bad option; 1 on any other failure, with one message.
import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { openReplay } from './chromium.mjs';

function usage(message) {
  console.error(`render_video.mjs: ${message}\nusage: node render_video.mjs --page replay.html --out replay.mp4 ` +
                '[--frames N>=2] [--fps F] [--width W] [--height H] [--frame-png K:PATH]');
  process.exit(2);
}

function parseArgs(argv) {
  const opts = { frames: 120, fps: 30, width: 1280, height: 720 };
  for (let i = 0; i < argv.length; i += 2) {
    const key = argv[i], value = argv[i + 1];
    if (value === undefined) usage(`${key} needs a value`);
    const int = (min) => {
      if (!/^\d+$/.test(value) || Number(value) < min) usage(`${key} must be an integer >= ${min}, got '${value}'`);
      return Number(value);
    };
    switch (key) {
      case '--page': opts.page = value; break;
      case '--out': opts.out = value; break;
      case '--frames': opts.frames = int(2); break;
      case '--width': opts.width = int(16); break;
      case '--height': opts.height = int(16); break;
      case '--fps':
        if (!(Number(value) > 0 && Number(value) <= 240)) usage(`--fps must be in (0, 240], got '${value}'`);
        opts.fps = Number(value);
        break;
      case '--frame-png': {
        const m = /^(\d+):(.+)$/.exec(value);
        if (!m) usage(`--frame-png must be K:PATH, got '${value}'`);
        opts.framePng = { index: Number(m[1]), path: m[2] };
        break;
      }
      default: usage(`unknown option '${key}'`);
    }
  }
  if (!opts.page) usage('--page is required');
  if (!opts.out) usage('--out is required');
  if (opts.width % 2 || opts.height % 2) usage('--width and --height must be even (yuv420p video)');
  if (opts.framePng && opts.framePng.index >= opts.frames)
    usage(`--frame-png: frame ${opts.framePng.index} is past the last frame (${opts.frames - 1})`);
  return opts;
}

function encoder() {
  let list = '';
  try {
    list = execFileSync('ffmpeg', ['-hide_banner', '-encoders'], { encoding: 'utf8', stdio: ['ignore', 'pipe', 'ignore'] });
  } catch (err) {
    throw new Error(`ffmpeg cannot be run (apt-get install ffmpeg): ${err.message}`);
  }
  return /^\s*V\S*\s+libx264\s/m.test(list)
    ? ['-c:v', 'libx264', '-pix_fmt', 'yuv420p', '-crf', '20', '-preset', 'medium']
    : ['-c:v', 'mpeg4', '-pix_fmt', 'yuv420p', '-q:v', '3'];
}

async function main() {
  const opts = parseArgs(process.argv.slice(2));
  const codec = encoder();
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'emusim-video-'));
  try {
    const replay = await openReplay(opts.page, { width: opts.width, height: opts.height });
    try {
      for (let i = 0; i < opts.frames; ++i) {
        const t = (replay.duration_s * i) / (opts.frames - 1);
        await replay.page.evaluate((ts) => window.emusimReplay.setTime(ts), t);
        await replay.page.screenshot({ path: path.join(dir, `frame_${String(i).padStart(5, '0')}.png`) });
      }
      if (replay.errors.length) throw new Error(`the page reported errors:\n  ${replay.errors.join('\n  ')}`);
    } finally {
      await replay.close();
    }
    if (opts.framePng)
      fs.copyFileSync(path.join(dir, `frame_${String(opts.framePng.index).padStart(5, '0')}.png`), opts.framePng.path);
    // Written beside the output under a temporary name and renamed: never a half MP4 at --out.
    const partial = path.join(path.dirname(path.resolve(opts.out)), `.${path.basename(opts.out)}.partial-${process.pid}.mp4`);
    try {
      execFileSync('ffmpeg', ['-hide_banner', '-loglevel', 'error', '-y', '-framerate', String(opts.fps),
                              '-i', path.join(dir, 'frame_%05d.png'), ...codec, '-r', String(opts.fps),
                              '-movflags', '+faststart', partial], { stdio: ['ignore', 'inherit', 'inherit'] });
      fs.renameSync(partial, opts.out);
    } catch (err) {
      fs.rmSync(partial, { force: true });
      throw new Error(`ffmpeg failed to encode ${opts.out}: ${err.message}`);
    }
    console.log(`render_video.mjs: ${opts.out}: ${opts.frames} frames at ${opts.fps} fps (${codec[1]})`);
  } finally {
    fs.rmSync(dir, { recursive: true, force: true });
  }
}

main().catch((err) => {
  console.error(`render_video.mjs: ${err.message}`);
  process.exit(1);
});
