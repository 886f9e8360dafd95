// The emusim replay page (issue 24): the .glb embedded in the page (base64) drawn by three.js with its
// "motion" animation, and the embedded joints' torque and cumulative work curves drawn on plain canvases
// (no chart library), with a cursor at the current time. Bundled by esbuild into one file that the C++
// writer (replay/src/ReplayPage.cpp) inlines into replay.html, so nothing is fetched at view time.
//
// Frames: emusim's Ground is y up (superior), x anterior, z to the astronaut's right, in metres, and glTF
// is y up in metres too, so the scene is drawn as it comes (no axis change).
//
// For tests and the video: window.emusimReplay = {ready, setTime(t_s), duration_s, frames,
// setModelVisible(on)}; ready resolves once the first frame is drawn, setTime resolves once the frame
// at t_s is on screen.
import * as THREE from 'three';
import { GLTFLoader } from 'three/addons/loaders/GLTFLoader.js';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';

const BACKGROUND = 0xdde3ea;
// Colour-blind-safe palette (Okabe-Ito, then two darker tones) for at most 8 joints.
const PALETTE = ['#0072b2', '#d55e00', '#009e73', '#cc79a7', '#e69f00', '#56b4e9', '#000000', '#8c564b'];

const $ = (id) => document.getElementById(id);

function showMessage(text) {
  $('message').textContent = text;
}

function base64ToArrayBuffer(text) {
  const binary = atob(text.replace(/\s+/g, ''));
  const bytes = new Uint8Array(binary.length);
  for (let i = 0; i < binary.length; ++i) bytes[i] = binary.charCodeAt(i);
  return bytes.buffer;
}

function readCurves() {
  const text = $('emusim-curves').textContent.trim();
  const curves = text ? JSON.parse(text) : { time_s: [], joints: [] };
  if (!Array.isArray(curves.time_s) || !Array.isArray(curves.joints))
    throw new Error('the curves JSON needs "time_s" and "joints" arrays');
  for (const joint of curves.joints) {
    for (const key of ['torque_Nm', 'work_J']) {
      if (!Array.isArray(joint[key]) || joint[key].length !== curves.time_s.length)
        throw new Error(`curves: joint "${joint.name}" has ${joint[key] ? joint[key].length : 'no'} ${key} values ` +
                        `for ${curves.time_s.length} times`);
    }
  }
  return curves;
}

function parseGlb(buffer) {
  return new Promise((resolve, reject) => {
    new GLTFLoader().parse(buffer, '', resolve, (err) => reject(new Error(`the embedded .glb: ${err.message || err}`)));
  });
}

// ---- curves --------------------------------------------------------------------------------------

// About `count` round tick values covering [lo, hi].
function niceTicks(lo, hi, count) {
  const span = hi - lo || 1;
  const raw = span / count;
  const power = Math.pow(10, Math.floor(Math.log10(raw)));
  const step = [1, 2, 2.5, 5, 10].map((m) => m * power).find((s) => s >= raw);
  const ticks = [];
  for (let v = Math.ceil(lo / step) * step; v <= hi + step * 1e-9; v += step) ticks.push(Math.abs(v) < step * 1e-9 ? 0 : v);
  return ticks;
}

function formatTick(v) {
  const a = Math.abs(v);
  if (a === 0) return '0';
  if (a >= 1000 || a < 0.01) return v.toExponential(1);
  return String(Number(v.toPrecision(3)));
}

class Plot {
  constructor(canvas, curves, key) {
    this.canvas = canvas;
    this.curves = curves;
    this.key = key;
    const t = curves.time_s;
    this.t0 = t.length ? t[0] : 0;
    this.t1 = t.length ? t[t.length - 1] : 1;
    if (this.t1 <= this.t0) this.t1 = this.t0 + 1;
    let lo = Infinity, hi = -Infinity;
    for (const joint of curves.joints) {
      for (const v of joint[key]) {
        if (v === null || !Number.isFinite(v)) continue;
        lo = Math.min(lo, v);
        hi = Math.max(hi, v);
      }
    }
    if (!Number.isFinite(lo)) { lo = -1; hi = 1; }
    if (lo > 0) lo = 0;  // keep zero in view: the sign of torque and work matters
    if (hi < 0) hi = 0;
    if (hi - lo < 1e-12) { hi += 1; lo -= 1; }
    const pad = 0.05 * (hi - lo);
    this.lo = lo - pad;
    this.hi = hi + pad;
  }

  draw(cursor_s) {
    const canvas = this.canvas;
    const dpr = window.devicePixelRatio || 1;
    const w = canvas.clientWidth, h = canvas.clientHeight;
    if (canvas.width !== Math.round(w * dpr) || canvas.height !== Math.round(h * dpr)) {
      canvas.width = Math.round(w * dpr);
      canvas.height = Math.round(h * dpr);
    }
    const g = canvas.getContext('2d');
    g.setTransform(dpr, 0, 0, dpr, 0, 0);
    g.clearRect(0, 0, w, h);
    const left = 52, right = 10, top = 8, bottom = 34;
    const pw = Math.max(10, w - left - right), ph = Math.max(10, h - top - bottom);
    const x = (t) => left + ((t - this.t0) / (this.t1 - this.t0)) * pw;
    const y = (v) => top + (1 - (v - this.lo) / (this.hi - this.lo)) * ph;
    this.toTime = (px) => this.t0 + ((px - left) / pw) * (this.t1 - this.t0);

    g.font = '11px system-ui, sans-serif';
    g.strokeStyle = '#e3e6eb';
    g.fillStyle = '#4a5262';
    g.lineWidth = 1;
    g.textAlign = 'right';
    g.textBaseline = 'middle';
    for (const v of niceTicks(this.lo, this.hi, 5)) {
      g.beginPath(); g.moveTo(left, y(v)); g.lineTo(left + pw, y(v)); g.stroke();
      g.fillText(formatTick(v), left - 4, y(v));
    }
    g.textAlign = 'center';
    g.textBaseline = 'top';
    for (const t of niceTicks(this.t0, this.t1, 6)) {
      g.beginPath(); g.moveTo(x(t), top); g.lineTo(x(t), top + ph); g.stroke();
      g.fillText(formatTick(t), x(t), top + ph + 4);
    }
    g.fillText('time (s)', left + pw / 2, top + ph + 18);
    g.strokeStyle = '#9aa3b0';
    g.strokeRect(left, top, pw, ph);
    if (this.lo < 0 && this.hi > 0) {
      g.strokeStyle = '#9aa3b0';
      g.beginPath(); g.moveTo(left, y(0)); g.lineTo(left + pw, y(0)); g.stroke();
    }

    const t = this.curves.time_s;
    this.curves.joints.forEach((joint, j) => {
      g.strokeStyle = PALETTE[j % PALETTE.length];
      g.lineWidth = 1.6;
      g.beginPath();
      let pen = false;
      const values = joint[this.key];
      for (let i = 0; i < t.length; ++i) {
        const v = values[i];
        if (v === null || !Number.isFinite(v)) { pen = false; continue; }
        if (pen) g.lineTo(x(t[i]), y(v)); else g.moveTo(x(t[i]), y(v));
        pen = true;
      }
      g.stroke();
    });

    const c = Math.min(Math.max(cursor_s, this.t0), this.t1);
    g.strokeStyle = '#c0102a';
    g.lineWidth = 1.5;
    g.beginPath(); g.moveTo(x(c), top); g.lineTo(x(c), top + ph); g.stroke();
  }
}

// The value of series `values` at time t by linear interpolation on `times` (sorted).
function valueAt(times, values, t) {
  const n = times.length;
  if (!n) return NaN;
  if (t <= times[0]) return values[0];
  if (t >= times[n - 1]) return values[n - 1];
  let a = 0, b = n - 1;
  while (b - a > 1) {
    const m = (a + b) >> 1;
    if (times[m] <= t) a = m; else b = m;
  }
  const va = values[a], vb = values[b];
  if (va === null || vb === null) return NaN;
  return va + ((vb - va) * (t - times[a])) / (times[b] - times[a]);
}

function buildLegend(curves, materials) {
  const rows = curves.joints.map((joint, j) =>
    `<tr><td><span class="swatch" style="background:${PALETTE[j % PALETTE.length]}"></span>${escapeHtml(joint.name)}</td>` +
    `<td class="num" data-joint="${j}" data-key="torque_Nm"></td><td class="num" data-joint="${j}" data-key="work_J"></td></tr>`);
  const mats = [...materials.entries()].map(([name, colour]) =>
    `<span><span class="swatch" style="background:${colour}"></span>${escapeHtml(name)}</span>`);
  $('legend').innerHTML =
    (rows.length
      ? `<table><tr><th align="left">joint</th><th align="right">torque (N&#183;m)</th><th align="right">work (J)</th></tr>${rows.join('')}</table>`
      : '<p>No joint curves in this result.</p>') +
    (mats.length ? `<h2>Scene</h2><div>${mats.join(' &nbsp; ')}</div>` : '');
}

function updateLegendValues(curves, t) {
  for (const cell of document.querySelectorAll('#legend td[data-joint]')) {
    const joint = curves.joints[Number(cell.dataset.joint)];
    const v = valueAt(curves.time_s, joint[cell.dataset.key], t);
    cell.textContent = Number.isFinite(v) ? v.toFixed(2) : '-';
  }
}

function escapeHtml(text) {
  return String(text).replace(/[&<>"']/g, (c) => ({ '&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;', "'": '&#39;' })[c]);
}

// ---- scene ---------------------------------------------------------------------------------------

function materialsOf(root) {
  const found = new Map();
  root.traverse((obj) => {
    if (!obj.isMesh) return;
    for (const m of Array.isArray(obj.material) ? obj.material : [obj.material]) {
      if (m && m.name && !found.has(m.name) && m.color) found.set(m.name, '#' + m.color.getHexString());
    }
  });
  return found;
}

function nextFrame() {
  return new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve)));
}

async function start() {
  const curves = readCurves();
  const glbText = $('emusim-glb').textContent;
  if (!glbText.trim()) throw new Error('the page holds no scene (.glb)');
  const gltf = await parseGlb(base64ToArrayBuffer(glbText));
  const clip = gltf.animations.find((a) => a.name === 'motion');
  if (!clip) throw new Error(`the .glb has no animation named "motion" (found: ${gltf.animations.map((a) => a.name).join(', ') || 'none'})`);
  const extras = (gltf.asset && gltf.asset.extras && gltf.asset.extras.emusim) || {};
  const duration_s = clip.duration;
  const frames = Number.isInteger(extras.frames) ? extras.frames : Math.max(0, ...clip.tracks.map((k) => k.times.length));

  const view = $('view');
  const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  view.appendChild(renderer.domElement);
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(BACKGROUND);
  scene.add(new THREE.HemisphereLight(0xffffff, 0x6a7080, 2.2));
  const sun = new THREE.DirectionalLight(0xffffff, 2.0);
  sun.position.set(3, 6, 4);
  scene.add(sun);
  const model = gltf.scene;
  scene.add(model);

  const mixer = new THREE.AnimationMixer(model);
  const action = mixer.clipAction(clip);
  action.setLoop(THREE.LoopOnce, 1);
  action.clampWhenFinished = true;
  action.play();
  let time_s = 0;
  const applyTime = (t) => {
    time_s = Math.min(Math.max(Number(t) || 0, 0), duration_s);
    action.reset();  // enabled, not paused, so a time at the clip's end still poses the model
    action.time = time_s;
    mixer.update(0);
  };
  applyTime(0);

  // Camera: on the astronaut's right (+z), a little in front (+x) and above, so that a task body in
  // front of it (the payload, the module) does not hide it; framing the whole scene's box at t = 0.
  model.updateMatrixWorld(true);
  const box = new THREE.Box3().setFromObject(model);
  const size = box.getSize(new THREE.Vector3());
  const centre = box.getCenter(new THREE.Vector3());
  const radius = Math.max(0.5 * size.length(), 0.3);
  const camera = new THREE.PerspectiveCamera(35, 1, radius / 100, radius * 100);
  const distance = radius / Math.sin(THREE.MathUtils.degToRad(35 / 2)) * 1.05;
  camera.position.copy(centre).add(new THREE.Vector3(0.45, 0.35, 1.0).normalize().multiplyScalar(distance));
  const controls = new OrbitControls(camera, renderer.domElement);
  controls.target.copy(centre);
  controls.update();
  const grid = new THREE.GridHelper(Math.max(2, 4 * radius), 20, 0x9aa3b0, 0xbfc6cf);
  grid.position.set(centre.x, box.min.y, centre.z);
  scene.add(grid);

  const plots = [new Plot($('torque'), curves, 'torque_Nm'), new Plot($('work'), curves, 'work_J')];
  buildLegend(curves, materialsOf(model));
  const info = [extras.task && `task ${extras.task}`, extras.condition && `condition ${extras.condition}`,
                `${frames} frames`, `${duration_s.toFixed(2)} s`].filter(Boolean);
  $('info').textContent = info.join(' \u00b7 ');

  const slider = $('slider'), play = $('play'), label = $('time');
  let playing = false;
  let last = null;
  const draw = () => {
    const w = view.clientWidth, h = view.clientHeight;
    const canvas = renderer.domElement;
    if (canvas.width !== Math.round(w * renderer.getPixelRatio()) || canvas.height !== Math.round(h * renderer.getPixelRatio())) {
      renderer.setSize(w, h, true);
      camera.aspect = w / Math.max(h, 1);
      camera.updateProjectionMatrix();
    }
    renderer.render(scene, camera);
    for (const p of plots) p.draw(time_s);
    updateLegendValues(curves, time_s);
    slider.value = String(Math.round((duration_s > 0 ? time_s / duration_s : 0) * Number(slider.max)));
    label.textContent = `${time_s.toFixed(2)} / ${duration_s.toFixed(2)} s`;
  };
  const loop = (now) => {
    if (playing) {
      if (last !== null) {
        let t = time_s + (now - last) / 1000;
        if (t > duration_s) t = 0;  // loop the replay
        applyTime(t);
      }
      last = now;
    }
    draw();
    requestAnimationFrame(loop);
  };
  const setPlaying = (on) => {
    playing = on;
    last = null;
    play.textContent = on ? 'Pause' : 'Play';
  };
  play.addEventListener('click', () => setPlaying(!playing));
  slider.addEventListener('input', () => {
    setPlaying(false);
    applyTime((Number(slider.value) / Number(slider.max)) * duration_s);
  });
  for (const p of plots) {
    p.canvas.addEventListener('click', (e) => {
      if (!p.toTime) return;
      setPlaying(false);
      applyTime(p.toTime(e.offsetX));
    });
  }
  play.disabled = false;
  slider.disabled = false;
  draw();
  requestAnimationFrame(loop);

  return {
    duration_s,
    frames,
    async setTime(t) {
      setPlaying(false);
      applyTime(t);
      draw();
      await nextFrame();
      return time_s;
    },
    // Hides the model (not the grid and background): the browser test's reference for "the body is drawn".
    async setModelVisible(on) {
      model.visible = !!on;
      draw();
      await nextFrame();
    },
    play() { setPlaying(true); },
    pause() { setPlaying(false); },
  };
}

// setTime and setModelVisible wait for the scene, so a caller may use them before awaiting ready.
let impl = null;
const api = {
  ready: null,
  duration_s: NaN,
  frames: 0,
  async setTime(t) { await api.ready; return impl.setTime(t); },
  async setModelVisible(on) { await api.ready; return impl.setModelVisible(on); },
};
window.emusimReplay = api;
api.ready = start().then((ready) => {
  impl = ready;
  api.duration_s = ready.duration_s;
  api.frames = ready.frames;
  api.play = ready.play;
  api.pause = ready.pause;
  return api;
}, (err) => {
  showMessage(`The replay could not be shown: ${err.message}`);
  console.error(`emusim replay: ${err.message}`);
  throw err;
});
