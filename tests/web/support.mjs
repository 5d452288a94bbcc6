// Helpers of the browser tests: start `stereomocap serve` on a loopback port with a temporary data folder (as
// tests/e2e/node/support.mjs does), launch Debian's headless Chromium through playwright-core, collect the
// page's console problems, read WebSocket frames as the page received them, and judge screenshots (a small PNG
// decoder, so no image package is needed).
import { spawn } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import zlib from 'node:zlib';
import { chromium } from 'playwright-core';

export const binary = process.env.SMC_BINARY;
export const recording = process.env.SMC_BUNDLED_RECORDING;
export const artifactsDir = process.env.SMC_ARTIFACTS_DIR ?? path.join(os.tmpdir(), 'smc-web-artifacts');
const chromiumPath = process.env.SMC_CHROMIUM ?? '/usr/bin/chromium';
if (!binary || !recording) throw new Error('SMC_BINARY and SMC_BUNDLED_RECORDING must be set (CTest sets them)');

export const sleep = (ms) => new Promise((done) => setTimeout(done, ms));

export function tempDir(name) {
  return fs.mkdtempSync(path.join(os.tmpdir(), `smc-web-${name}-`));
}

// Starts the server; resolves once it printed the URL it listens on.
export function startServer({ listen = '127.0.0.1:0', dataDir = tempDir('data'), extra = [] } = {}) {
  const args = ['serve', '--source', `recording:${recording}`, '--listen', listen, '--data', dataDir, ...extra];
  const child = spawn(binary, args, { stdio: ['ignore', 'pipe', 'pipe'] });
  let stderr = '';
  child.stderr.on('data', (chunk) => { stderr += chunk; });
  return new Promise((resolve, reject) => {
    let stdout = '';
    const timer = setTimeout(() => { child.kill('SIGKILL'); reject(new Error(`server did not start: ${stderr}`)); }, 20000);
    const onExit = (code) => { clearTimeout(timer); reject(new Error(`server exited ${code}: ${stderr}`)); };
    child.on('exit', onExit);
    child.stdout.on('data', (chunk) => {
      stdout += chunk;
      const match = stdout.match(/open (http:\/\/\S+)\r?\n/);
      if (!match || child.listenerCount('exit') === 0 || timer._destroyed) return;
      clearTimeout(timer);
      child.off('exit', onExit);
      const url = new URL(match[1]);
      const exited = new Promise((done) => child.on('exit', (code, signal) => done({ code, signal })));
      resolve({
        child, dataDir, exited, stderr: () => stderr,
        base: `http://${url.host}`,
        port: Number(url.port),
        token: url.searchParams.get('token'),
        async stop() {
          if (child.exitCode === null && child.signalCode === null) child.kill('SIGTERM');
          return exited;
        },
      });
    });
  });
}

export async function api(server, method, apiPath, { body, token } = {}) {
  const headers = token ? { Authorization: `Bearer ${token}` } : {};
  const init = { method, headers };
  if (body !== undefined) {
    init.body = JSON.stringify(body);
    headers['Content-Type'] = 'application/json';
  }
  const response = await fetch(`${server.base}/api/v1${apiPath}`, init);
  const text = await response.text();
  const json = (response.headers.get('content-type') ?? '').includes('json') ? JSON.parse(text) : undefined;
  return { status: response.status, json, text };
}

export async function launchBrowser() {
  // SwiftShader: WebGL on the CPU, as there is no GPU here. (Software compositing would draw faster on a busy
  // machine, but reads the WebGL canvas back and logs "GPU stall due to ReadPixels" warnings.)
  return chromium.launch({
    executablePath: chromiumPath,
    args: ['--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--ignore-gpu-blocklist', '--no-sandbox'],
  });
}

// A page that records its console errors and warnings and uncaught exceptions, and the frame messages it
// received on its WebSocket (payload text, newest last).
export async function openPage(browser, { width = 1280, height = 800 } = {}) {
  const context = await browser.newContext({ viewport: { width, height }, acceptDownloads: true });
  const page = await context.newPage();
  const problems = [];
  page.on('console', (message) => {
    if (message.type() === 'error' || message.type() === 'warning') {
      problems.push(`${message.type()}: ${message.text()} (${message.location().url ?? ''})`);
    }
  });
  page.on('pageerror', (error) => problems.push(`exception: ${error.message}`));
  const frames = [];
  page.on('websocket', (socket) => {
    socket.on('framereceived', ({ payload }) => {
      if (typeof payload !== 'string' || !payload.includes('"type":"frame"')) return;
      frames.push(payload);
      if (frames.length > 600) frames.splice(0, frames.length - 600);
    });
  });
  return { context, page, problems, frames };
}

// Polls fn (async) until it returns a truthy value; throws with the description after timeoutMs.
export async function waitFor(description, fn, timeoutMs = 15000, everyMs = 100) {
  const deadline = Date.now() + timeoutMs;
  let last;
  while (Date.now() < deadline) {
    last = await fn();
    if (last) return last;
    await sleep(everyMs);
  }
  throw new Error(`timed out waiting for ${description} (last: ${JSON.stringify(last)})`);
}

export const hook = (page, name, ...args) => page.evaluate(([n, a]) => window.__smc[n](...a), [name, args]);

export function percentile(values, p) {
  const sorted = [...values].sort((a, b) => a - b);
  if (!sorted.length) return NaN;
  return sorted[Math.min(sorted.length - 1, Math.max(0, Math.ceil(p * sorted.length) - 1))];
}

// --- PNG -----------------------------------------------------------------------------------------------------

// Decodes an 8-bit, non-interlaced truecolour PNG (what Chromium's screenshots are) to RGBA.
export function decodePng(buffer) {
  let offset = 8;
  let width = 0;
  let height = 0;
  let channels = 0;
  const idat = [];
  while (offset < buffer.length) {
    const length = buffer.readUInt32BE(offset);
    const type = buffer.toString('latin1', offset + 4, offset + 8);
    const data = buffer.subarray(offset + 8, offset + 8 + length);
    if (type === 'IHDR') {
      width = data.readUInt32BE(0);
      height = data.readUInt32BE(4);
      const [depth, colour, , , interlace] = data.subarray(8, 13);
      if (depth !== 8 || interlace !== 0 || (colour !== 2 && colour !== 6)) {
        throw new Error(`unsupported PNG: depth ${depth}, colour type ${colour}, interlace ${interlace}`);
      }
      channels = colour === 6 ? 4 : 3;
    } else if (type === 'IDAT') {
      idat.push(data);
    }
    offset += 12 + length;
  }
  const raw = zlib.inflateSync(Buffer.concat(idat));
  const stride = width * channels;
  const pixels = Buffer.alloc(width * height * 4);
  let previous = Buffer.alloc(stride);
  for (let y = 0; y < height; y += 1) {
    const filter = raw[y * (stride + 1)];
    const line = Buffer.from(raw.subarray(y * (stride + 1) + 1, (y + 1) * (stride + 1)));
    for (let i = 0; i < stride; i += 1) {
      const a = i >= channels ? line[i - channels] : 0;
      const b = previous[i];
      const c = i >= channels ? previous[i - channels] : 0;
      let add = 0;
      if (filter === 1) add = a;
      else if (filter === 2) add = b;
      else if (filter === 3) add = (a + b) >> 1;
      else if (filter === 4) {
        const p = a + b - c;
        const pa = Math.abs(p - a);
        const pb = Math.abs(p - b);
        const pc = Math.abs(p - c);
        add = pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
      }
      line[i] = (line[i] + add) & 0xff;
    }
    for (let x = 0; x < width; x += 1) {
      const out = (y * width + x) * 4;
      pixels[out] = line[x * channels];
      pixels[out + 1] = line[x * channels + 1];
      pixels[out + 2] = line[x * channels + 2];
      pixels[out + 3] = channels === 4 ? line[x * channels + 3] : 255;
    }
    previous = line;
  }
  return { width, height, pixels };
}

// Distinct colours (4 bits per channel) and the standard deviation of the luminance of an RGBA image.
export function imageStats({ width, height, pixels }) {
  const colours = new Set();
  let sum = 0;
  let sumSquares = 0;
  const count = width * height;
  for (let i = 0; i < count * 4; i += 4) {
    const [r, g, b] = [pixels[i], pixels[i + 1], pixels[i + 2]];
    colours.add(((r >> 4) << 8) | ((g >> 4) << 4) | (b >> 4));
    const luminance = 0.2126 * r + 0.7152 * g + 0.0722 * b;
    sum += luminance;
    sumSquares += luminance * luminance;
  }
  const mean = sum / count;
  return { colours: colours.size, luminanceStd: Math.sqrt(Math.max(0, sumSquares / count - mean * mean)) };
}
