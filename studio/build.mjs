// Builds the page into ../src/rsmt/studio/static (committed, shipped in the Python package): app.js (the page's
// modules with three.js and onnxruntime-web bundled), index.html, studio.css and the one onnxruntime-web WASM
// build the page loads (SIMD + threads; it runs single-threaded where the page is not cross-origin isolated).
import * as esbuild from 'esbuild';
import { cpSync, mkdirSync, rmSync } from 'node:fs';

const out = new URL('../src/rsmt/studio/static/', import.meta.url).pathname;
rmSync(out, { recursive: true, force: true });
mkdirSync(`${out}ort`, { recursive: true });
await esbuild.build({
  entryPoints: ['src/main.js'], bundle: true, format: 'esm', minify: true, outfile: `${out}app.js`,
  conditions: ['onnxruntime-web-use-extern-wasm'], target: 'es2022', legalComments: 'linked', logLevel: 'info',
});
for (const f of ['index.html', 'studio.css']) cpSync(`src/${f}`, `${out}${f}`);
const ort = 'node_modules/onnxruntime-web/dist/';
for (const f of ['ort-wasm-simd-threaded.wasm', 'ort-wasm-simd-threaded.mjs']) cpSync(ort + f, `${out}ort/${f}`);
cpSync('node_modules/three/LICENSE', `${out}three-LICENSE`);
