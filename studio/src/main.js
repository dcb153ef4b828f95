// rsmt studio: the page. Plain modules: engine.js (the ONNX game loop), view.js (three.js), this file (the UI).
import { View, Skeletons } from './view.js';
import { loadModel, Runner, decode } from './engine.js';
import { turnedPose } from './pose.js';

const $ = (id) => document.getElementById(id);
const base = new URL('./', import.meta.url); // /static/
// the per-launch token of the URL `rsmt studio` printed (?token=...), sent on every API call
const token = new URLSearchParams(location.search).get('token') || '';
const auth = token ? { 'X-Rsmt-Token': token } : {};

const app = {
  info: null, model: null, clips: [], clipCache: new Map(), runner: null, result: null, error: null,
  playing: false, frameMs: [],
};
window.studio = app; // the browser tests and the benchmark drive the page through this object

function message(text, kind = 'error') {
  const m = $('message');
  m.textContent = text;
  m.className = text ? kind : '';
  if (kind === 'error' && text) app.error = text;
}

async function api(path, body, headers = {}) {
  const init = body === undefined ? { headers: auth } : { method: 'POST',
    body: typeof body === 'string' ? body : JSON.stringify(body),
    headers: { 'Content-Type': 'application/json', ...auth, ...headers } };
  const r = await fetch(path, init);
  const type = r.headers.get('Content-Type') || '';
  const data = type.startsWith('application/json') ? await r.json() : await r.text();
  if (!r.ok) throw new Error((data && data.error) || `${path}: HTTP ${r.status}`);
  return data;
}

async function clipData(id) {
  if (!app.clipCache.has(id)) {
    const c = await api(`/api/clip/${encodeURIComponent(id)}`);
    c.positions = Float32Array.from(c.positions);
    app.clipCache.set(id, c);
  }
  return app.clipCache.get(id);
}

function fillSelect(sel, clips, keep) {
  const old = keep ?? sel.value;
  sel.innerHTML = '';
  for (const c of clips) {
    const o = document.createElement('option');
    o.value = c.id; o.textContent = `${c.name} (${c.frames} f, ${c.source})`;
    sel.appendChild(o);
  }
  if (clips.some((c) => c.id === old)) sel.value = old;
}

async function refreshClips(select) {
  app.clips = (await api('/api/clips')).clips;
  const list = $('clip-list');
  list.innerHTML = '';
  for (const c of app.clips) {
    const li = document.createElement('li');
    const label = document.createElement('span'); label.textContent = c.name; li.appendChild(label);
    li.title = `${c.frames} frames at ${app.info.fps} fps (${c.source})`;
    li.dataset.source = c.source;
    for (const role of ['context', 'target', 'style']) {
      const b = document.createElement('button');
      b.textContent = role[0].toUpperCase(); b.title = `use as the ${role} clip`;
      b.onclick = () => { $(`${role}-clip`).value = c.id; onClipChange(role); };
      li.appendChild(b);
    }
    list.appendChild(li);
  }
  for (const role of ['context', 'target', 'style']) fillSelect($(`${role}-clip`), app.clips, select?.[role]);
}

function setRange(el, min, max, value) {
  el.min = min; el.max = max;
  el.value = Math.max(min, Math.min(max, value));
}

async function onClipChange(role) {
  const C = app.info.context_frames;
  if (role === 'context') {
    const c = await clipData($('context-clip').value);
    setRange($('context-frame'), C - 1, c.frames - 1, $('context-frame').value);
  } else if (role === 'target') {
    const c = await clipData($('target-clip').value);
    setRange($('target-frame'), 1, c.frames - 1, $('target-frame').value);
  }
  await frameCamera();
  await drawStill();
}

function labels() {
  $('context-frame-v').textContent = $('context-frame').value;
  $('target-frame-v').textContent = $('target-frame').value;
  $('frames-v').textContent = `${$('frames').value} (${(+$('frames').value / app.info.fps).toFixed(2)} s)`;
  $('turn-v').textContent = `${$('turn').value}°`;
  $('style-strength-v').textContent = (+$('style-strength').value).toFixed(2);
}

// the target pose at its frame, turned about its root and moved by the handle: (J, 3)
function ghostPose(c, frame, turnDeg, dx, dz) {
  const J = app.info.parents.length, o = frame * J * 3;
  return turnedPose(c.positions.subarray(o, o + J * 3), J, turnDeg, dx, dz);
}

// the orbit camera's centre between the context and the target (on clip changes, not while scrubbing)
async function frameCamera() {
  const J = app.info.parents.length;
  const ctx = await clipData($('context-clip').value), tgt = await clipData($('target-clip').value);
  const c = +$('context-frame').value * J * 3, t = +$('target-frame').value * J * 3;
  const x = (ctx.positions[c] + tgt.positions[t] + +$('offset-x').value) / 2;
  const z = (ctx.positions[c + 2] + tgt.positions[t + 2] + +$('offset-z').value) / 2;
  const v = app.view, d = v.camera.position.clone().sub(v.controls.target);
  v.controls.target.set(x, 80, z);
  v.camera.position.copy(v.controls.target).add(d);
}

async function drawStill() {
  labels();
  if (app.playing) return;
  const J = app.info.parents.length;
  const ctx = await clipData($('context-clip').value), tgt = await clipData($('target-clip').value);
  const cf = +$('context-frame').value, tf = +$('target-frame').value;
  app.characters.update(ctx.positions, 1, cf * J * 3);
  const g = ghostPose(tgt, tf, +$('turn').value, +$('offset-x').value, +$('offset-z').value);
  app.ghost.update(g, 1);
  app.ghost.visible = true;
  app.baseline.setCount(0);
  app.trail.setCount(0);
  app.view.handle.position.set(g[0], 0.5, g[2]);
  app.view.handle.rotation.y = tgt.heading[tf] + (+$('turn').value * Math.PI) / 180; // the knob: the target's facing
}

function request() {
  const crowd = Math.max(1, +$('crowd').value || 1);
  const styleId = $('style-clip').value;
  const long = app.clips.filter((c) => c.frames >= app.info.style_frames).map((c) => c.id);
  return {
    context: { clip: $('context-clip').value, frame: +$('context-frame').value },
    target: { clip: $('target-clip').value, frame: +$('target-frame').value,
      offset: [+$('offset-x').value, +$('offset-z').value], turn: +$('turn').value },
    style: crowd > 1 ? [styleId, ...long.filter((s) => s !== styleId)] : styleId,
    frames: +$('frames').value, crowd, baseline: $('baseline').checked && crowd === 1,
    style_strength: +$('style-strength').value,
  };
}

// a crowd: the camera back far enough to see every character's start and target
function fitCrowd(x) {
  const p = [decode(x.context_positions), decode(x.target_positions)];
  let [x0, x1, z0, z1] = [Infinity, -Infinity, Infinity, -Infinity];
  for (const a of p) for (let k = 0; k < a.length; k += 3) {
    x0 = Math.min(x0, a[k]); x1 = Math.max(x1, a[k]); z0 = Math.min(z0, a[k + 2]); z1 = Math.max(z1, a[k + 2]);
  }
  const v = app.view, size = Math.max(x1 - x0, z1 - z0, 300);
  const d = v.camera.position.clone().sub(v.controls.target).normalize().multiplyScalar(size * 1.1 + 300);
  v.controls.target.set((x0 + x1) / 2, 60, (z0 + z1) / 2);
  v.camera.position.copy(v.controls.target).add(d);
}

// fetch the once-per-transition inputs and start the runner; returns the server's answer
async function begin(req) {
  $('verdict').textContent = ''; // the last result's verdict goes with it
  const x = await api('/api/transition', req);
  if (req.crowd > 1 && !req.seed) fitCrowd(x);
  x.context_frames = app.info.context_frames;
  app.runner = new Runner(app.model, $('int8').checked ? await app.model.int8() : app.model.step);
  await app.runner.start(x);
  app.x = x;
  app.request = req;
  return x;
}

function finish() {
  const r = app.runner;
  app.result = { frames: r.frames, batch: r.B, joints: r.J, positions: Array.from(r.positions),
    rotations: Array.from(r.rotations), stepMs: r.stepMs.slice() };
  $('download').disabled = $('download-glb').disabled = r.B < 1;
  const sc = $('scrub');
  sc.max = r.frames - 1; sc.value = r.frames - 1; sc.disabled = false;
  $('scrub-v').textContent = `${r.frames} / ${r.frames}`;
  app.verdict = r.B === 1 ? judge() : Promise.resolve(null); // a crowd is not judged
}

// the first character's generated world poses, as the server's /api/bvh and /api/judge take them
function firstCharacter() {
  const r = app.runner, J = r.J, B = r.B, pos = [], rot = [];
  for (let i = 0; i < r.frames; i++) {
    pos.push(...r.positions.subarray(i * B * J * 3, i * B * J * 3 + J * 3));
    rot.push(...r.rotations.subarray(i * B * J * 4, i * B * J * 4 + J * 4));
  }
  return { ...app.request, crowd: 1, style: [app.request.style].flat()[0], positions: pos, rotations: rot };
}

// the bundled style judges' verdicts on the generated frames, shown under the result slider
async function judge() {
  const el = $('verdict');
  el.textContent = '';
  if (!app.info.judge_frames || app.runner.frames < app.info.judge_frames) return null;
  try {
    const { verdicts } = await api('/api/judge', firstCharacter());
    el.textContent = verdicts.length ? 'judged ' + verdicts.map((v) =>
      `${v.style} ${Math.round(100 * v.probability)}% (${v.judge})`).join(' · ') : '';
    return verdicts;
  } catch (e) { el.textContent = `no verdict: ${e.message}`; return null; }
}

function showFrame(i) {
  const r = app.runner, J = r.J, B = r.B;
  app.characters.update(r.positions, B, i * B * J * 3);
  if ($('trail').checked && B === 1) { // every 5th frame so far, faded
    const n = Math.floor(i / 5) + 1, t = new Float32Array(n * J * 3);
    for (let k = 0; k < n; k++) t.set(r.positions.subarray(k * 5 * J * 3, (k * 5 + 1) * J * 3), k * J * 3);
    app.trail.update(t, n);
  } else app.trail.setCount(0);
  if (app.x.baseline_positions) {
    if (!app.x._baseline) {
      const bp = decode(app.x.baseline_positions);
      for (let k = 0; k < bp.length; k += 3) bp[k] += 150; // side by side, 1.5 m to the right
      app.x._baseline = bp;
    }
    app.baseline.update(app.x._baseline, 1, i * J * 3);
  } else app.baseline.setCount(0);
}

// all frames as fast as the step runs (each frame one step-graph run fed its own state), for tests and benchmarks
app.generate = async (req = request()) => {
  message('');
  try {
    await begin(req);
    while (!app.runner.done) await app.runner.step();
    finish();
    showFrame(app.runner.frames - 1);
    app.view.render();
    const verdicts = await app.verdict;
    return { ok: true, frames: app.result.frames, batch: app.result.batch, stepMs: app.result.stepMs, verdicts };
  } catch (e) {
    message(e.message);
    return { ok: false, error: e.message };
  }
};

app.show = (i) => { showFrame(i); app.view.render(); };

// the time to draw the last generated frame of every character (bone matrices, render, a pixel read to wait for it)
app.drawMs = (repeats = 10) => {
  const gl = app.view.renderer.getContext(), px = new Uint8Array(4), ts = [];
  for (let k = 0; k < repeats; k++) {
    const t0 = performance.now();
    showFrame(app.runner.frames - 1);
    app.view.render();
    gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, px);
    ts.push(performance.now() - t0);
  }
  return ts.sort((a, b) => a - b)[ts.length >> 1];
};

// play: one step per displayed frame at the model's fps; a crowd loops its transitions
async function play() {
  if (app.playing) { app.playing = false; return; }
  message('');
  let req = request();
  try { await begin(req); } catch (e) { message(e.message); return; }
  app.playing = true;
  $('play').textContent = 'stop';
  app.ghost.visible = req.crowd === 1;
  const dt = 1000 / app.info.fps;
  let last = performance.now() - dt;
  const times = [];
  while (app.playing) {
    await new Promise((res) => requestAnimationFrame(res));
    const now = performance.now();
    if (now - last < dt - 2) continue;
    last = now;
    const t0 = performance.now();
    if (app.runner.done) {
      finish();
      if (req.crowd === 1) break;
      req = { ...req, seed: (req.seed || 0) + 1 }; // the crowd goes on: new targets for everyone
      await begin(req);
      continue;
    }
    await app.runner.step();
    const t1 = performance.now();
    showFrame(app.runner.i - 1);
    app.view.render();
    times.push([t1 - t0, performance.now() - t0]);
    if (times.length > 30) times.shift();
    const med = (k) => times.map((t) => t[k]).sort((a, b) => a - b)[times.length >> 1];
    $('status').textContent = `${app.runner.B} character${app.runner.B > 1 ? 's' : ''}: step ${med(0).toFixed(2)} ms, ` +
      `frame ${med(1).toFixed(2)} ms (budget ${dt.toFixed(1)} ms) · frame ${app.runner.i}/${app.runner.frames}`;
  }
  app.playing = false;
  $('play').textContent = 'play';
}

async function download(format = 'bvh') {
  if (!app.result) return;
  try {
    const r2 = await fetch(`/api/${format}`, { method: 'POST', headers: { 'Content-Type': 'application/json', ...auth },
      body: JSON.stringify(firstCharacter()) });
    if (!r2.ok) throw new Error((await r2.json()).error);
    const name = (r2.headers.get('Content-Disposition') || '').match(/filename="(.+)"/)?.[1] || `transition.${format}`;
    const a = document.createElement('a');
    a.href = URL.createObjectURL(await r2.blob()); a.download = name; a.click();
    message(`downloaded ${name}`, 'info');
  } catch (e) { message(e.message); }
}

async function upload(file) {
  try {
    const c = await api('/api/upload', await file.text(), { 'Content-Type': 'text/plain', 'X-Name': encodeURIComponent(file.name) });
    // the server keeps a bounded number of uploads: the least recently used ones it dropped are gone from the lists
    for (const id of [c.id, ...(c.dropped || [])]) app.clipCache.delete(id);
    await refreshClips();
    const dropped = c.dropped && c.dropped.length ? `; dropped ${c.dropped.join(', ')} (the upload limit)` : '';
    message(`added ${c.name} (${c.frames} frames)${dropped}`, 'info');
    return { ok: true, clip: c };
  } catch (e) {
    message(e.message);
    return { ok: false, error: e.message };
  }
}
app.upload = upload;

function dragHandle(view) {
  const canvas = view.renderer.domElement;
  let mode = null;
  canvas.addEventListener('pointerdown', (ev) => {
    const { hit } = view.pick(ev);
    if (!hit || app.playing) return;
    mode = hit; view.controls.enabled = false; canvas.setPointerCapture(ev.pointerId);
  });
  canvas.addEventListener('pointermove', async (ev) => {
    if (!mode) return;
    const { point } = view.pick(ev);
    const tgt = await clipData($('target-clip').value), J = app.info.parents.length;
    const o = +$('target-frame').value * J * 3;
    if (mode === 'ring') {
      $('offset-x').value = (point.x - tgt.positions[o]).toFixed(1);
      $('offset-z').value = (point.z - tgt.positions[o + 2]).toFixed(1);
    } else {
      const h = view.handle.position, f = tgt.heading[+$('target-frame').value];
      const a = ((Math.atan2(point.x - h.x, point.z - h.z) - f) * 180) / Math.PI;
      $('turn').value = Math.round(((a + 540) % 360) - 180);
    }
    drawStill();
  });
  const up = () => { mode = null; view.controls.enabled = true; };
  canvas.addEventListener('pointerup', up);
  canvas.addEventListener('pointercancel', up);
}

async function init() {
  app.info = await api('/api/info');
  const view = (app.view = new View($('view')));
  const P = app.info.parents;
  app.characters = new Skeletons(view.scene, P, app.info.max_crowd, 0x2a6fdb);
  app.ghost = new Skeletons(view.scene, P, 1, 0xe07a10, 0.35);
  app.baseline = new Skeletons(view.scene, P, 1, 0x888888);
  app.trail = new Skeletons(view.scene, P, 256, 0x7fa3e0, 0.3);
  await refreshClips();
  const ids = app.clips.map((c) => c.id);
  $('style-clip').value = ids[Math.min(1, ids.length - 1)];
  $('frames').max = Math.min(app.info.max_frames, 120);
  // the style strength: the prepare graph's style_strength input, for a model with a learned null style only
  const strength = $('style-strength');
  strength.value = app.info.style_strength;
  strength.disabled = !app.info.null_style;
  $('style-strength-row').title = app.info.null_style
    ? 'how much of the style clip\'s style: 1 as trained, 0 none, above 1 more'
    : 'this model was trained without style dropout (it has no null style), so its style strength is fixed at 1';
  strength.title = $('style-strength-row').title;
  for (const role of ['context', 'target']) await onClipChange(role);
  $('context-frame').value = Math.min(60, +$('context-frame').max);
  $('target-frame').value = Math.min(100, +$('target-frame').max);
  for (const id of ['context-clip', 'target-clip', 'style-clip']) $(id).onchange = () => onClipChange(id.split('-')[0]);
  for (const id of ['context-frame', 'target-frame', 'frames', 'turn', 'offset-x', 'offset-z', 'style-strength']) $(id).oninput = drawStill;
  $('play').onclick = play;
  $('scrub').oninput = () => { // through the generated frames (when not playing)
    if (app.playing || !app.result) return;
    showFrame(+$('scrub').value);
    $('scrub-v').textContent = `${+$('scrub').value + 1} / ${app.runner.frames}`;
  };
  $('download').onclick = () => download('bvh');
  $('download-glb').onclick = () => download('glb');
  $('upload').onchange = (ev) => { for (const f of ev.target.files) upload(f); ev.target.value = ''; };
  document.addEventListener('dragover', (ev) => { ev.preventDefault(); document.body.classList.add('drop'); });
  document.addEventListener('dragleave', () => document.body.classList.remove('drop'));
  document.addEventListener('drop', (ev) => {
    ev.preventDefault(); document.body.classList.remove('drop');
    for (const f of ev.dataTransfer.files) upload(f);
  });
  dragHandle(view);
  await frameCamera();
  await drawStill();
  const loop = () => { if (!app.playing) view.render(); requestAnimationFrame(loop); };
  loop();
  message('loading the model…', 'info');
  app.model = await loadModel(app.info, base);
  message('', 'info');
  $('play').disabled = false;
  $('engine').textContent = `onnxruntime-web (WASM, ${app.model.threads} thread${app.model.threads > 1 ? 's' : ''})`;
}

app.ready = init().then(() => true, (e) => { message(`studio failed to start: ${e.message}`); return false; });
