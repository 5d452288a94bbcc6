// WebSocket messages (hello, frame, session, error) validated against proto/ws/*.schema.json; binary previews
// carry their channel byte and a JPEG; MJPEG and snapshots serve the same images.
import assert from 'node:assert/strict';
import http from 'node:http';
import { after, before, test } from 'node:test';
import { api, connectWs, loadContracts, sleep, startServer } from './support.mjs';

const { ws: schemas } = loadContracts();
let server;

before(async () => { server = await startServer(); });
after(async () => { await server?.stop(); });

function assertValid(validate, message) {
  assert.ok(validate(message), `${message.type} does not match its schema: ${JSON.stringify(validate.errors)}\n` +
    JSON.stringify(message).slice(0, 2000));
}

test('hello comes first, then frames that match the schema', async () => {
  const client = await connectWs(server);
  const hello = await client.next((m) => m.type === 'hello');
  assert.equal(client.texts[0].data.type, 'hello');
  assertValid(schemas.hello, hello);
  assert.equal(hello.joints.length, 13);
  assert.equal(hello.source.width, 320);
  await sleep(2500);
  const frames = client.texts.filter((m) => m.data.type === 'frame').map((m) => m.data);
  assert.ok(frames.length >= 30, `${frames.length} frames in 2.5 s`);
  for (const frame of frames) assertValid(schemas.frame, frame);
  assert.ok(frames.some((f) => f.people.length > 0), 'a person is seen');
  const withPerson = frames.find((f) => f.people.length > 0 && f.people[0].model_level >= 3);
  assert.ok(withPerson, 'a model of level 3 or more');
  assert.ok(Object.keys(withPerson.people[0].joints).includes('waist'));
  for (let i = 1; i < frames.length; ++i) assert.ok(frames[i].index > frames[i - 1].index, 'indices increase');
  await client.close();
});

test('subscribing to a preview channel delivers JPEG binaries at the capped rate', async () => {
  const client = await connectWs(server);
  await client.next((m) => m.type === 'hello');
  const subscribe = { type: 'subscribe', channels: ['overlay', 'mask'], max_fps: 5 };
  assertValid(schemas.subscribe, subscribe);
  client.send(subscribe);
  await sleep(2200);
  const received = client.binaries.length;
  const byChannel = [0, 0, 0, 0];
  for (const { data } of client.binaries) {
    byChannel[data[0]] += 1;
    assert.equal(data[1], 0xff);  // JPEG start of image after the channel byte
    assert.equal(data[2], 0xd8);
  }
  assert.equal(byChannel[0] + byChannel[2], 0, 'only subscribed channels');
  assert.ok(byChannel[1] >= 3 && byChannel[1] <= 14, `overlay previews in 2.2 s at 5/s: ${byChannel[1]}`);
  assert.ok(byChannel[3] >= 3, `mask previews: ${byChannel[3]}`);
  client.send({ type: 'subscribe', channels: [] });
  await sleep(500);
  const afterUnsubscribe = client.binaries.length;
  await sleep(800);
  assert.ok(client.binaries.length - afterUnsubscribe <= 1, 'previews stop after unsubscribing');
  assert.ok(received > 0);
  await client.close();
});

test('bad client messages get error messages and the connection stays', async () => {
  const client = await connectWs(server);
  await client.next((m) => m.type === 'hello');
  for (const bad of ['not json', '{"type": 3}', '{"type":"dance"}', '{"type":"subscribe","channels":["x"]}',
    '{"type":"subscribe","channels":["left"],"max_fps":1000}']) {
    client.socket.send(bad);
    const error = await client.next((m) => m.type === 'error');
    assertValid(schemas.error, error);
  }
  await client.next((m) => m.type === 'frame');  // still streaming
  await client.close();
});

test('an oversized client message closes the connection with 1009', async () => {
  const client = await connectWs(server);
  await client.next((m) => m.type === 'hello');
  const closed = new Promise((done) => client.socket.once('close', (code) => done(code)));
  client.socket.send(JSON.stringify({ type: 'subscribe', channels: [], pad: 'x'.repeat(10000) }));
  assert.equal(await closed, 1009);
  assert.equal((await api(server, 'GET', '/api/v1/health')).status, 200);
});

test('session events reach every client and match the schema', async () => {
  const client = await connectWs(server);
  await client.next((m) => m.type === 'hello');
  const created = await api(server, 'POST', '/api/v1/sessions', { body: { name: 'events' } });
  assert.equal(created.status, 201);
  const started = await client.next((m) => m.type === 'session' && m.event === 'started');
  assertValid(schemas.session, started);
  const late = await connectWs(server);  // a client joining now hears about the active session in hello
  const hello = await late.next((m) => m.type === 'hello');
  assert.equal(hello.session.id, created.json.id);
  await api(server, 'POST', `/api/v1/sessions/${created.json.id}/stop`);
  const stopped = await client.next((m) => m.type === 'session' && m.event === 'stopped');
  assertValid(schemas.session, stopped);
  assert.equal(stopped.session.state, 'finished');
  await api(server, 'DELETE', `/api/v1/sessions/${created.json.id}`);
  assertValid(schemas.session, await client.next((m) => m.type === 'session' && m.event === 'deleted'));
  await late.close();
  await client.close();
});

test('MJPEG streams multipart JPEGs and a snapshot is one JPEG', async () => {
  const snapshot = await fetch(`${server.base}/stream/disparity.jpg`);
  assert.equal(snapshot.status, 200);
  assert.equal(snapshot.headers.get('content-type'), 'image/jpeg');
  const bytes = new Uint8Array(await snapshot.arrayBuffer());
  assert.equal(bytes[0], 0xff);
  assert.equal(bytes[1], 0xd8);
  const parts = await new Promise((resolve, reject) => {
    const request = http.get(`${server.base}/stream/left.mjpg`, (response) => {
      assert.match(response.headers['content-type'], /^multipart\/x-mixed-replace; boundary=/);
      let text = '';
      response.on('data', (chunk) => {
        text += chunk.toString('latin1');
        const count = (text.match(/Content-Type: image\/jpeg/g) || []).length;
        if (count >= 5) { request.destroy(); resolve(count); }
      });
    });
    request.on('error', (error) => { if (error.code !== 'ECONNRESET') reject(error); });
    setTimeout(() => reject(new Error('no MJPEG parts')), 5000);
  });
  assert.ok(parts >= 5);
  const unknown = await fetch(`${server.base}/stream/thermal.mjpg`);
  assert.equal(unknown.status, 404);
});
