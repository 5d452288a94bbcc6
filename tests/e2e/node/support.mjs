// Helpers of the server end-to-end tests: a small recording made once with `stereomocap synth` (or the bundled
// one), starting `stereomocap serve` on a free loopback port with a temporary data folder, schema validators
// built from proto/openapi.yaml and proto/ws/*.schema.json, and a WebSocket client that collects messages.
import { spawn, spawnSync } from 'node:child_process';
import fs from 'node:fs';
import net from 'node:net';
import os from 'node:os';
import path from 'node:path';
import Ajv from 'ajv';
import addFormats from 'ajv-formats';
import WebSocket from 'ws';
import YAML from 'yaml';

export const binary = process.env.SMC_BINARY;
export const protoDir = process.env.SMC_PROTO_DIR;
const bundled = process.env.SMC_BUNDLED_RECORDING;
if (!binary || !protoDir) throw new Error('SMC_BINARY and SMC_PROTO_DIR must be set (CTest sets them)');

export function tempDir(name) {
  return fs.mkdtempSync(path.join(os.tmpdir(), `smc-e2e-${name}-`));
}

let recording;
// The bundled recording when present, else a short synthetic walk rendered once (deterministic: fixed seed).
export function testRecording() {
  if (recording) return recording;
  if (bundled && fs.existsSync(path.join(bundled, 'recording.json'))) {
    recording = bundled;
    return recording;
  }
  const out = path.join(tempDir('recording'), 'walk');
  const result = spawnSync(binary, ['synth', '--scenario', 'walk-left-right', '--seed', '3', '--out', out],
                           { encoding: 'utf8', timeout: 120000 });
  if (result.status !== 0) throw new Error(`synth failed: ${result.stderr}`);
  recording = out;
  return recording;
}

// A server prints its URL at once; under the sanitizers, next to eight other tests, its start once took more than
// 20 s (the camera-absent test in CI), so the wait is generous: a server that never starts still fails.
const kStartTimeoutMs = 60000;

// Starts the server; resolves once it printed the URL it listens on.
export function startServer({ listen = '127.0.0.1:0', dataDir = tempDir('data'), source, extra = [] } = {}) {
  const args = ['serve', '--source', source ?? `recording:${testRecording()}`, '--listen', listen, '--data', dataDir,
    ...extra];
  const child = spawn(binary, args, { stdio: ['ignore', 'pipe', 'pipe'] });
  let stderr = '';
  child.stderr.on('data', (chunk) => { stderr += chunk; });
  return new Promise((resolve, reject) => {
    let stdout = '';
    let started = false;
    const timer = setTimeout(() => { child.kill('SIGKILL'); reject(new Error(`server did not start: ${stderr}`)); }, kStartTimeoutMs);
    child.on('exit', (code) => { clearTimeout(timer); reject(new Error(`server exited ${code}: ${stderr}`)); });
    child.stdout.on('data', (chunk) => {
      stdout += chunk;
      const match = started ? null : stdout.match(/open (http:\/\/\S+)\r?\n/);
      if (!match) return;
      started = true;
      clearTimeout(timer);
      child.removeAllListeners('exit');
      const url = new URL(match[1]);
      const server = {
        child, dataDir, stdout: () => stdout, stderr: () => stderr,
        base: `http://${url.host}`,
        port: Number(url.port),
        token: url.searchParams.get('token'),
        exited: new Promise((done) => child.on('exit', (code, signal) => done({ code, signal }))),
        async stop(signal = 'SIGTERM') {
          if (child.exitCode !== null || child.signalCode !== null) return { code: child.exitCode, signal: child.signalCode };
          child.kill(signal);
          return server.exited;
        },
      };
      resolve(server);
    });
  });
}

export async function api(server, method, apiPath, { body, headers = {}, raw = false } = {}) {
  const init = { method, headers: { ...headers } };
  if (body !== undefined) {
    init.body = typeof body === 'string' ? body : JSON.stringify(body);
    init.headers['Content-Type'] = 'application/json';
  }
  const response = await fetch(`${server.base}${apiPath}`, init);
  const text = await response.text();
  let json;
  if (!raw && (response.headers.get('content-type') || '').includes('application/json')) json = JSON.parse(text);
  return { status: response.status, headers: response.headers, text, json };
}

// Sends bytes as they are (fetch would normalise "..") and returns the status line and body.
export function rawRequest(server, requestText) {
  return new Promise((resolve, reject) => {
    const socket = net.connect(server.port, '127.0.0.1', () => socket.write(requestText));
    let data = Buffer.alloc(0);
    socket.setTimeout(10000, () => { socket.destroy(); reject(new Error('raw request timed out')); });
    socket.on('data', (chunk) => { data = Buffer.concat([data, chunk]); });
    socket.on('error', reject);
    socket.on('close', () => {
      const text = data.toString('latin1');
      const status = Number((text.match(/^HTTP\/1\.1 (\d{3})/) || [])[1]);
      resolve({ status, text, body: text.slice(text.indexOf('\r\n\r\n') + 4) });
    });
  });
}

// OpenAPI 3.0 schemas to JSON Schema for ajv: nullable becomes a union with null.
function toJsonSchema(node) {
  if (Array.isArray(node)) return node.map(toJsonSchema);
  if (!node || typeof node !== 'object') return node;
  const out = {};
  for (const [key, value] of Object.entries(node)) {
    if (key === 'nullable' || key === 'example') continue;
    if (key === '$ref') out.$ref = value.replace('#/components/schemas/', 'openapi.json#/definitions/');
    else out[key] = toJsonSchema(value);
  }
  return node.nullable ? { anyOf: [out, { type: 'null' }] } : out;
}

export function loadContracts() {
  const openapi = YAML.parse(fs.readFileSync(path.join(protoDir, 'openapi.yaml'), 'utf8'));
  const ajv = new Ajv({ allErrors: true, strict: false });
  addFormats(ajv);
  ajv.addSchema({ $id: 'openapi.json', definitions: toJsonSchema(openapi.components.schemas) });
  const ws = {};
  for (const file of fs.readdirSync(path.join(protoDir, 'ws')).filter((f) => f.endsWith('.schema.json'))) {
    const schema = JSON.parse(fs.readFileSync(path.join(protoDir, 'ws', file), 'utf8'));
    ws[file.replace('.schema.json', '')] = ajv.compile(schema);
  }
  const resolveResponse = (response) => (response.$ref
    ? openapi.components.responses[response.$ref.split('/').pop()] : response);
  // The validator of one documented response; throws when the response is not documented.
  function responseValidator(template, method, status) {
    const operation = openapi.paths[template]?.[method.toLowerCase()];
    if (!operation) throw new Error(`${method} ${template} is not in openapi.yaml`);
    const response = operation.responses[String(status)];
    if (!response) throw new Error(`${method} ${template} does not document status ${status}`);
    const resolved = resolveResponse(response);
    const schema = resolved.content?.['application/json']?.schema;
    return { resolved, validate: schema ? ajv.compile(toJsonSchema(schema)) : null };
  }
  return { openapi, ajv, ws, responseValidator };
}

// A WebSocket client that records every message (text parsed, binary kept) with its arrival time.
export function connectWs(server, { query = '' } = {}) {
  return new Promise((resolve, reject) => {
    const socket = new WebSocket(`ws://127.0.0.1:${server.port}/ws${query}`);
    const client = {
      socket, texts: [], binaries: [], waiters: [],
      send: (message) => socket.send(JSON.stringify(message)),
      close: () => new Promise((done) => {
        if (socket.readyState === WebSocket.CLOSED) return done();
        socket.once('close', done);
        socket.close();
      }),
      // Resolves with the first message (already received or coming) for which test() is true.
      next(test, timeoutMs = 5000) {
        const found = client.texts.find((m) => !m.seen && test(m.data));
        if (found) { found.seen = true; return Promise.resolve(found.data); }
        return new Promise((done, fail) => {
          const waiter = { test, done };
          client.waiters.push(waiter);
          setTimeout(() => {
            client.waiters = client.waiters.filter((w) => w !== waiter);
            fail(new Error('timed out waiting for a WebSocket message'));
          }, timeoutMs);
        });
      },
    };
    socket.on('message', (data, isBinary) => {
      const at = process.hrtime.bigint();
      if (isBinary) { client.binaries.push({ data, at }); return; }
      const entry = { data: JSON.parse(data.toString()), at };
      client.texts.push(entry);
      const waiter = client.waiters.find((w) => w.test(entry.data));
      if (waiter) {
        entry.seen = true;
        client.waiters = client.waiters.filter((w) => w !== waiter);
        waiter.done(entry.data);
      }
    });
    socket.once('open', () => resolve(client));
    socket.once('unexpected-response', (request, response) => {
      reject(Object.assign(new Error(`upgrade refused: ${response.statusCode}`), { status: response.statusCode }));
    });
    socket.once('error', reject);
  });
}

export const sleep = (ms) => new Promise((done) => setTimeout(done, ms));

export function csvRows(text) {
  const lines = text.split('\n').filter((line) => line.length > 0);
  return { header: lines[0], rows: lines.slice(1) };
}
