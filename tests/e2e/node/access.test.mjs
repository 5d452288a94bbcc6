// Listening on a non-loopback address (0.0.0.0; the tests connect through 127.0.0.1 only) requires the token
// printed at start, as a Bearer header or ?token=, for REST, streams and WebSockets alike.
import assert from 'node:assert/strict';
import { after, before, test } from 'node:test';
import { api, connectWs, startServer } from './support.mjs';

let server;
before(async () => { server = await startServer({ listen: '0.0.0.0:0' }); });
after(async () => { await server?.stop(); });

test('the printed URL carries a generated token', () => {
  assert.match(server.token ?? '', /^[0-9a-f]{64}$/);
  assert.match(server.stdout(), /open http:\/\/127\.0\.0\.1:\d+\/\?token=[0-9a-f]{64}/);
});

test('missing or wrong tokens get 401 JSON; the right one passes', async () => {
  const missing = await api(server, 'GET', '/api/v1/status');
  assert.equal(missing.status, 401);
  assert.equal(missing.json.error.code, 'unauthorized');
  const wrong = await api(server, 'GET', '/api/v1/status', { headers: { Authorization: `Bearer ${'0'.repeat(64)}` } });
  assert.equal(wrong.status, 401);
  const prefix = await api(server, 'GET', `/api/v1/status?token=${server.token.slice(0, 32)}`);
  assert.equal(prefix.status, 401);
  assert.equal((await api(server, 'GET', '/')).status, 401);
  assert.equal((await api(server, 'GET', '/stream/left.jpg')).status, 401);
  const bearer = await api(server, 'GET', '/api/v1/status', { headers: { Authorization: `Bearer ${server.token}` } });
  assert.equal(bearer.status, 200);
  const query = await api(server, 'GET', `/api/v1/health?token=${server.token}`);
  assert.equal(query.status, 200);
  assert.equal((await api(server, 'GET', `/?token=${server.token}`)).status, 200);
});

test('a WebSocket needs the token too', async () => {
  await assert.rejects(connectWs(server), (error) => error.status === 401);
  const client = await connectWs(server, { query: `?token=${server.token}` });
  await client.next((m) => m.type === 'hello');
  await client.close();
});

test('--token sets the token', async () => {
  const fixed = await startServer({ listen: '0.0.0.0:0', extra: ['--token', 'secret-token-1'] });
  try {
    assert.equal(fixed.token, 'secret-token-1');
    assert.equal((await api(fixed, 'GET', '/api/v1/health')).status, 401);
    assert.equal((await api(fixed, 'GET', '/api/v1/health', { headers: { Authorization: 'Bearer secret-token-1' } })).status, 200);
  } finally {
    await fixed.stop();
  }
});
