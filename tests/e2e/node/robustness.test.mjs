// Bad input gets the right 4xx and the server stays up; a stalled WebSocket client slows neither the pipeline
// nor another client; on a non-loopback listen address every request needs the token.
import assert from 'node:assert/strict';
import { after, before, test } from 'node:test';
import { api, connectWs, rawRequest, sleep, startServer } from './support.mjs';

let server;
before(async () => { server = await startServer(); });
after(async () => { await server?.stop(); });

const get = (target, extra = '') => `GET ${target} HTTP/1.1\r\nHost: 127.0.0.1\r\nConnection: close\r\n${extra}\r\n`;

test('targets leaving the web root are refused', async () => {
  for (const target of ['/../etc/passwd', '/web/../../etc/passwd', '/%2e%2e/%2e%2e/etc/passwd', '/..%2fetc%2fpasswd',
    '/a/./b', '/api/v1/../v1/health', 'relative']) {
    const response = await rawRequest(server, get(target));
    assert.equal(response.status, 400, `${target}: ${response.text.slice(0, 200)}`);
    assert.doesNotMatch(response.body, /root:/);
  }
  assert.equal((await api(server, 'GET', '/api/v1/health')).status, 200);
});

test('oversized bodies get 413, oversized headers 431, unknown methods 405', async () => {
  const big = await api(server, 'POST', '/api/v1/sessions', { body: JSON.stringify({ name: 'x'.repeat(100000) }) });
  assert.equal(big.status, 413);
  assert.equal(big.json.error.code, 'payload_too_large');
  const header = await rawRequest(server, get('/api/v1/health', `X-Big: ${'y'.repeat(20000)}\r\n`));
  assert.equal(header.status, 431);
  const method = await rawRequest(server, 'BREW /api/v1/health HTTP/1.1\r\nHost: x\r\nConnection: close\r\n\r\n');
  assert.ok([400, 405].includes(method.status), `unknown method: ${method.status}`);
  const put = await rawRequest(server, 'PUT /index.html HTTP/1.1\r\nHost: x\r\nContent-Length: 0\r\nConnection: close\r\n\r\n');
  assert.equal(put.status, 405);
  const garbage = await rawRequest(server, 'this is not http\r\n\r\n');
  assert.equal(garbage.status, 400);
  assert.equal((await api(server, 'GET', '/api/v1/health')).status, 200);
});

test('/ws without an upgrade is a 400', async () => {
  const response = await api(server, 'GET', '/ws');
  assert.equal(response.status, 400);
});

// Frames processed and dropped per window, from the server's counters.
async function pipelineRate(ms) {
  const first = (await api(server, 'GET', '/api/v1/status')).json.frames;
  const start = Date.now();
  await sleep(ms);
  const last = (await api(server, 'GET', '/api/v1/status')).json.frames;
  return { fps: (last.processed - first.processed) / ((Date.now() - start) / 1000), dropped: last.dropped - first.dropped };
}

function frameRate(client, fromAt) {
  const frames = client.texts.filter((m) => m.data.type === 'frame' && m.at >= fromAt);
  if (frames.length < 2) return 0;
  return (frames.length - 1) / (Number(frames[frames.length - 1].at - frames[0].at) / 1e9);
}

test('a stalled client slows neither the pipeline nor another client', async () => {
  // Baseline first: the pipeline's own rate on this machine (lower under sanitizers), then the same with a
  // client that subscribed to everything and stopped reading.
  const baseline = await pipelineRate(3000);
  const stalled = await connectWs(server);
  await stalled.next((m) => m.type === 'hello');
  stalled.send({ type: 'subscribe', channels: ['overlay', 'left', 'disparity', 'mask'] });
  await sleep(300);
  stalled.socket._socket.pause();  // stops reading: the server's writes to it back up
  const healthy = await connectWs(server);
  await healthy.next((m) => m.type === 'hello');
  const start = process.hrtime.bigint();
  const loaded = await pipelineRate(5000);
  const rate = frameRate(healthy, start);
  assert.ok(loaded.fps >= 0.9 * baseline.fps, `pipeline ${loaded.fps.toFixed(1)} vs ${baseline.fps.toFixed(1)} frames/s`);
  assert.ok(rate >= 0.9 * loaded.fps, `the healthy client gets ${rate.toFixed(1)} of ${loaded.fps.toFixed(1)} frames/s`);
  assert.ok(loaded.dropped <= baseline.dropped + 3, `dropped ${loaded.dropped} vs ${baseline.dropped} before`);
  const latencies = healthy.texts.filter((m) => m.data.type === 'frame' && m.at >= start)
    .map((m) => Number(m.at - BigInt(m.data.captured_ns)) / 1e6).sort((a, b) => a - b);
  const p99 = latencies[Math.floor(0.99 * (latencies.length - 1))];
  assert.ok(p99 < 200, `capture-to-receive p99 of the healthy client: ${p99} ms`);
  stalled.socket.terminate();
  await healthy.close();
});

test('a client that never reads is disconnected after the idle limit', async () => {
  const stalled = await connectWs(server);
  await stalled.next((m) => m.type === 'hello');
  stalled.send({ type: 'subscribe', channels: ['overlay', 'left', 'disparity', 'mask'] });
  await sleep(200);
  stalled.socket._socket.pause();
  const before = (await api(server, 'GET', '/api/v1/status')).json.clients;
  assert.ok(before >= 1);
  const deadline = Date.now() + 20000;
  let clients = before;
  while (Date.now() < deadline && clients >= before) {
    await sleep(500);
    clients = (await api(server, 'GET', '/api/v1/status')).json.clients;
  }
  assert.ok(clients < before, 'the stalled client was dropped');
  stalled.socket.terminate();
});
