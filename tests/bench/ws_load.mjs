#!/usr/bin/env node
// Load benchmark of `stereomocap serve` (issue 3; not a test): the pipeline's frames per second with no clients
// and with 50 WebSocket clients subscribed to frames and one preview channel, 10 of which never read; the
// server's memory over time; and the capture-to-send latency of frame messages (median, p99), measured by the
// server (capture to the write completing) and by the reading clients (capture to receive, same machine clock).
//
// Usage: node tests/bench/ws_load.mjs [--binary build/server/stereomocap] [--source SPEC] [--clients 50]
//                                     [--stalled 10] [--seconds 8] [--channel overlay|none] [--preview-fps 10]
//                                     [--process-size WxH]
// The npm packages come from tests/e2e/node (run `npm ci` there first). Only loopback addresses are used.
import { spawn, spawnSync } from 'node:child_process';
import fs from 'node:fs';
import { createRequire } from 'node:module';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const here = path.dirname(fileURLToPath(import.meta.url));
const repo = path.resolve(here, '../..');
const require = createRequire(path.join(repo, 'tests/e2e/node/package.json'));
const WebSocket = require('ws');

function option(name, fallback) {
  const at = process.argv.indexOf(`--${name}`);
  return at > 0 ? process.argv[at + 1] : fallback;
}
const binary = option('binary', path.join(repo, 'build/server/stereomocap'));
const clients = Number(option('clients', 50));
const stalledCount = Number(option('stalled', 10));
const seconds = Number(option('seconds', 8));
const channel = option('channel', 'overlay');
const previewFps = Number(option('preview-fps', 10));
const processSize = option('process-size', '');
const sleep = (ms) => new Promise((done) => setTimeout(done, ms));

function defaultSource() {
  const bundled = path.join(repo, 'recordings/sample');
  if (fs.existsSync(path.join(bundled, 'recording.json'))) return `recording:${bundled}`;
  const out = fs.mkdtempSync(path.join(os.tmpdir(), 'smc-bench-'));
  const result = spawnSync(binary, ['synth', '--scenario', 'walk-left-right', '--frames', '300', '--out', out],
                           { encoding: 'utf8' });
  if (result.status !== 0) throw new Error(result.stderr);
  return `recording:${out}`;
}

function startServer(source) {
  const data = fs.mkdtempSync(path.join(os.tmpdir(), 'smc-bench-data-'));
  const args = ['serve', '--source', source, '--listen', '127.0.0.1:0', '--data', data];
  if (processSize) args.push('--process-size', processSize);
  const child = spawn(binary, args, { stdio: ['ignore', 'pipe', 'ignore'] });
  return new Promise((resolve, reject) => {
    let out = '';
    child.on('exit', (code) => reject(new Error(`server exited ${code}`)));
    child.stdout.on('data', (chunk) => {
      out += chunk;
      const match = out.match(/open http:\/\/127\.0\.0\.1:(\d+)\/\r?\n/);
      if (match && !child.port) {
        child.port = Number(match[1]);
        resolve(child);
      }
    });
  });
}

const rssMb = (pid) => {
  const status = fs.readFileSync(`/proc/${pid}/status`, 'utf8');
  return Number(status.match(/VmRSS:\s+(\d+)/)[1]) / 1024;
};
const status = async (port) => (await fetch(`http://127.0.0.1:${port}/api/v1/status`)).json();

// Frames processed per second over a window, from the server's counter; memory sampled each second.
async function measure(server, windowS) {
  const first = await status(server.port);
  const start = process.hrtime.bigint();
  const memory = [];
  for (let s = 0; s < windowS; ++s) {
    await sleep(1000);
    memory.push(rssMb(server.pid));
  }
  const last = await status(server.port);
  const elapsed = Number(process.hrtime.bigint() - start) / 1e9;
  return {
    fps: (last.frames.processed - first.frames.processed) / elapsed,
    dropped: last.frames.dropped - first.frames.dropped,
    memory_mb: memory,
    status: last,
  };
}

function percentile(sorted, fraction) {
  if (sorted.length === 0) return NaN;
  return sorted[Math.min(sorted.length - 1, Math.round(fraction * (sorted.length - 1)))];
}

function connect(port, stalled) {
  return new Promise((resolve, reject) => {
    const socket = new WebSocket(`ws://127.0.0.1:${port}/ws`);
    const client = { socket, stalled, latencies: [], frames: 0, previews: 0, closed: false, recording: false };
    socket.on('message', (data, isBinary) => {
      if (isBinary) { client.previews += 1; return; }
      const message = JSON.parse(data.toString());
      if (message.type === 'hello') {
        // --channel none: frames only, so that the previews' bytes do not queue ahead of the frame messages.
        const channels = channel === 'none' ? [] : [channel];
        socket.send(JSON.stringify({ type: 'subscribe', channels, max_fps: previewFps }));
        if (stalled) socket._socket.pause();  // never reads again: the server's queue for it fills
        resolve(client);
      } else if (message.type === 'frame' && client.recording) {
        client.frames += 1;
        client.latencies.push(Number(process.hrtime.bigint() - BigInt(message.captured_ns)) / 1e6);
      }
    });
    socket.on('close', () => { client.closed = true; });
    socket.on('error', reject);
  });
}

const source = option('source', defaultSource());
const server = await startServer(source);
try {
  await sleep(2000);  // warm up: decoder, pipeline, allocations
  const idle = await measure(server, seconds);
  const connected = [];
  for (let i = 0; i < clients; ++i) connected.push(await connect(server.port, i < stalledCount));
  await sleep(1000);
  connected.forEach((c) => { c.recording = true; });
  const loaded = await measure(server, seconds);
  const stillConnectedStalled = connected.filter((c) => c.stalled && !c.closed).length;
  connected.forEach((c) => { c.recording = false; });
  const reading = connected.filter((c) => !c.stalled);
  const latencies = reading.flatMap((c) => c.latencies).sort((a, b) => a - b);
  const perClientFps = reading.map((c) => c.frames / seconds);
  const report = {
    source,
    clients,
    stalled: stalledCount,
    stalled_still_connected_at_end: stillConnectedStalled,
    preview: { channel, max_fps: previewFps },
    fps_without_clients: idle.fps,
    fps_with_clients: loaded.fps,
    fps_ratio: loaded.fps / idle.fps,
    dropped_frames: { idle: idle.dropped, loaded: loaded.dropped },
    reading_client_fps: { min: Math.min(...perClientFps), max: Math.max(...perClientFps) },
    memory_mb: { idle: idle.memory_mb, loaded: loaded.memory_mb },
    capture_to_receive_ms: { p50: percentile(latencies, 0.5), p99: percentile(latencies, 0.99), samples: latencies.length },
    capture_to_send_ms_server: loaded.status.latency.capture_to_send,
    processing_ms_server: loaded.status.latency.processing,
  };
  console.log(JSON.stringify(report, null, 2));
  console.log(`pipeline ${idle.fps.toFixed(2)} frames/s without clients, ${loaded.fps.toFixed(2)} with ${clients} ` +
    `(${stalledCount} never reading): ${(100 * (report.fps_ratio - 1)).toFixed(1)} %`);
  console.log(`memory ${idle.memory_mb[0].toFixed(1)} -> ${loaded.memory_mb[loaded.memory_mb.length - 1].toFixed(1)} MB; ` +
    `capture-to-send p50 ${report.capture_to_send_ms_server.p50_ms.toFixed(2)} ms, p99 ` +
    `${report.capture_to_send_ms_server.p99_ms.toFixed(2)} ms (server); capture-to-receive p50 ` +
    `${report.capture_to_receive_ms.p50.toFixed(2)} ms, p99 ${report.capture_to_receive_ms.p99.toFixed(2)} ms (clients)`);
  for (const c of connected) c.socket.terminate();
} finally {
  server.kill('SIGTERM');
}
