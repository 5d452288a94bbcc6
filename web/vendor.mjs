// Copies the few files of the pinned npm packages that the page imports (node_modules/, installed by `npm ci`)
// to vendor/, which the server serves at /vendor/ (it never serves node_modules/). Copies only what changed, so
// running it on every build is cheap. Usage: node vendor.mjs (web/install.sh runs it after npm ci).
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const here = path.dirname(fileURLToPath(import.meta.url));

// vendor path -> node_modules path
const files = {
  'three/three.module.js': 'three/build/three.module.js',
  'three/three.core.js': 'three/build/three.core.js',
  'three/addons/controls/OrbitControls.js': 'three/examples/jsm/controls/OrbitControls.js',
  'three/LICENSE': 'three/LICENSE',
  'uplot/uPlot.esm.js': 'uplot/dist/uPlot.esm.js',
  'uplot/uPlot.min.css': 'uplot/dist/uPlot.min.css',
  'uplot/LICENSE': 'uplot/LICENSE',
  'lil-gui/lil-gui.esm.js': 'lil-gui/dist/lil-gui.esm.js',
  'lil-gui/LICENSE.md': 'lil-gui/LICENSE.md',
};

let copied = 0;
for (const [target, source] of Object.entries(files)) {
  const from = path.join(here, 'node_modules', source);
  const to = path.join(here, 'vendor', target);
  if (!fs.existsSync(from)) throw new Error(`${from} is missing: run npm ci in ${here}`);
  const content = fs.readFileSync(from);
  if (fs.existsSync(to) && fs.readFileSync(to).equals(content)) continue;
  fs.mkdirSync(path.dirname(to), { recursive: true });
  fs.writeFileSync(to, content);
  copied += 1;
}
console.log(`web: vendor/ up to date (${Object.keys(files).length} files, ${copied} copied)`);
