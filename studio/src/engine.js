// The game loop of the README ("A game loop") over the exported graphs, in onnxruntime-web (WASM):
// prepare once per transition, the LSTM warm-up on the first 9 context frames, then one step per frame with the
// step graph's next_* outputs fed back as its state inputs.
import * as ort from 'onnxruntime-web/wasm';

export { ort };

const WINDOW = ['window_to_world', 'window_quat', 'window_origin'];

export function decode(a) {
  // {dims, b64} (little-endian float32) -> Float32Array
  const bin = atob(a.b64);
  const bytes = new Uint8Array(bin.length);
  for (let i = 0; i < bin.length; i++) bytes[i] = bin.charCodeAt(i);
  return new Float32Array(bytes.buffer);
}

export async function loadModel(info, base) {
  ort.env.wasm.wasmPaths = new URL('ort/', base).href;
  // threads: the page's ?threads=N, else up to 4 where the page is cross-origin isolated (the server's headers)
  const asked = +new URLSearchParams(location.search).get('threads');
  const threads = !self.crossOriginIsolated ? 1 : asked > 0 ? asked : Math.max(1, Math.min(4, navigator.hardwareConcurrency || 1));
  ort.env.wasm.numThreads = threads;
  const opts = { executionProviders: ['wasm'], graphOptimizationLevel: 'all' };
  const sidecar = await (await fetch(info.model.sidecar)).json();
  const [prepare, step] = await Promise.all([
    ort.InferenceSession.create(info.model.prepare, opts),
    ort.InferenceSession.create(info.model.step, opts),
  ]);
  const model = { sidecar, prepare, step, threads, stepInt8: null };
  // the int8 step graph (quantized weights and activations: faster, ~0.1 cm from float32), loaded on first use
  model.int8 = async () => model.stepInt8 || (model.stepInt8 = await ort.InferenceSession.create(info.model.step_int8, opts));
  return model;
}

// rows k of a (B, T, D) array -> (B, D)
function frameOf(data, B, T, D, k) {
  const out = new Float32Array(B * D);
  for (let b = 0; b < B; b++) out.set(data.subarray((b * T + k) * D, (b * T + k + 1) * D), b * D);
  return out;
}

export class Runner {
  // session: the step graph to run (model.step, or the int8 one)
  constructor(model, session = model.step) {
    this.model = model;
    this.session = session;
    this.frames = 0;
    this.i = 0;
  }

  // x: the /api/transition answer
  async start(x) {
    const { sidecar, prepare } = this.model, step = this.session;
    const B = x.batch, F = x.frames, inp = x.inputs;
    const t = (name, data, dims) => new ort.Tensor('float32', data, dims);
    // style clips: one per character from the unique ones the server sent
    const S = inp.styles.dims, styles = decode(inp.styles), per = S[1] * S[2];
    const style = new Float32Array(B * per);
    for (let b = 0; b < B; b++) style.set(styles.subarray(x.style_index[b] * per, (x.style_index[b] + 1) * per), b * per);
    const feeds = { style_clip: t('style_clip', style, [B, S[1], S[2]]) };
    for (const n of sidecar.prepare_inputs.slice(1)) feeds[n] = t(n, decode(inp[n]), inp[n].dims);
    const consts = await prepare.run(feeds);
    this.consts = {};
    for (const n of sidecar.prepare_outputs) this.consts[n] = consts[n];
    for (const n of WINDOW) this.consts[n] = t(n, decode(inp[n]), inp[n].dims);
    const [_, T, D] = inp.pose.dims, M2 = inp.phase.dims[2];
    const pose = decode(inp.pose), phase = decode(inp.phase);
    // the recurrent state (the core's: the LSTM's h and c, the GRU's h): the fed-back inputs other than pose and
    // phase, zero at first
    const fb = sidecar.feedback, rec = Object.values(fb).filter((n) => n !== 'pose' && n !== 'phase');
    const nextOf = Object.fromEntries(Object.entries(fb).map(([o, i]) => [i, o]));
    let state = {};
    for (const n of rec) {
      const shape = [B, ...sidecar.shapes_without_batch[n]];
      state[n] = t(n, new Float32Array(shape.reduce((a, b) => a * b, 1)), shape);
    }
    const C = x.context_frames || 10;
    for (let k = 0; k < C - 1; k++) { // the warm-up on the context: only the recurrent state is kept
      const tta = new ort.Tensor('int64', new BigInt64Array(B).fill(BigInt(F + C - 2 - k)), [B]);
      const out = await step.run({ ...this.consts, pose: t('pose', frameOf(pose, B, T, D, k), [B, D]),
        phase: t('phase', frameOf(phase, B, C, M2, k), [B, M2]), ...state, tta }, rec.map((n) => nextOf[n]));
      state = Object.fromEntries(rec.map((n) => [n, out[nextOf[n]]]));
    }
    this.state = { pose: t('pose', frameOf(pose, B, T, D, C - 1), [B, D]),
      phase: t('phase', frameOf(phase, B, C, M2, C - 1), [B, M2]), ...state };
    this.B = B; this.frames = F; this.i = 0;
    this.J = sidecar.skeleton.names.length;
    this.positions = new Float32Array(F * B * this.J * 3); // (F, B, J, 3) world
    this.rotations = new Float32Array(F * B * this.J * 4); // (F, B, J, 4) world (w, x, y, z)
    this.stepMs = [];
    this.feeds = null;
  }

  get done() { return this.i >= this.frames; }

  // one frame for the whole batch; returns its world positions (B, J, 3)
  async step() {
    if (this.done) throw new Error(`the transition is complete (${this.frames} frames)`);
    const B = this.B, i = this.i;
    const tta = new ort.Tensor('int64', new BigInt64Array(B).fill(BigInt(this.frames - 1 - i)), [B]);
    const t0 = performance.now();
    const feeds = this.feeds || (this.feeds = { ...this.consts });
    Object.assign(feeds, this.state);
    feeds.tta = tta;
    const out = await this.session.run(feeds);
    this.stepMs.push(performance.now() - t0);
    const fb = this.model.sidecar.feedback;
    const next = {};
    for (const k in fb) next[fb[k]] = out[k];
    this.state = next;
    const n = B * this.J;
    this.positions.set(out.positions.data, i * n * 3);
    this.rotations.set(out.rotations.data, i * n * 4);
    this.i = i + 1;
    return this.positions.subarray(i * n * 3, (i + 1) * n * 3);
  }
}
