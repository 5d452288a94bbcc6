// Recording: a session's CSV holds a row for every frame with a person streamed while it ran; after SIGKILL
// during a session, a restart marks it interrupted with its frames up to the last second.
import assert from 'node:assert/strict';
import { test } from 'node:test';
import { api, connectWs, csvRows, sleep, startServer, tempDir } from './support.mjs';

const kFps = 30;

// Rows streamed over WebSocket (one per person) from the session's first frame on.
function streamedRows(client, fromIndex, toIndex = Infinity) {
  return client.texts
    .map((m) => m.data)
    .filter((m) => m.type === 'frame' && m.index >= fromIndex && m.index <= toIndex)
    .reduce((rows, frame) => rows + frame.people.length, 0);
}

test('a recorded session has one CSV row per person per streamed frame', async () => {
  const server = await startServer();
  try {
    const client = await connectWs(server);
    await client.next((m) => m.type === 'frame');
    const created = await api(server, 'POST', '/api/v1/sessions', { body: { name: 'count' } });
    assert.equal(created.status, 201);
    await sleep(3000);
    const stopped = await api(server, 'POST', `/api/v1/sessions/${created.json.id}/stop`);
    assert.equal(stopped.status, 200);
    const csv = await api(server, 'GET', `/api/v1/sessions/${created.json.id}/frames.csv`, { raw: true });
    const { rows } = csvRows(csv.text);
    assert.equal(rows.length, stopped.json.rows);
    // The session's frames are a run of consecutive streamed frames (one frame at most may differ at each end,
    // depending on where the start request fell between two frames): the best-aligned run holds the same rows.
    const frames = client.texts.map((m) => m.data).filter((m) => m.type === 'frame');
    const sessionFrames = stopped.json.frames;
    assert.ok(sessionFrames >= 45 && sessionFrames <= 100, `about 3 s of frames: ${sessionFrames}`);
    let best = Infinity;
    for (const frame of frames) {
      const streamed = streamedRows(client, frame.index, frame.index + sessionFrames - 1);
      best = Math.min(best, Math.abs(streamed - rows.length));
    }
    assert.equal(best, 0, `a run of ${sessionFrames} streamed frames holds exactly the ${rows.length} CSV rows`);
    // Rows carry session-relative frames and times.
    assert.match(rows[0], /^\d+,\d+\.\d+,0,[1-5],/);
    const lastFrame = Number(rows[rows.length - 1].split(',')[0]);
    assert.ok(lastFrame <= sessionFrames - 1);
    await client.close();
  } finally {
    await server.stop();
  }
});

test('SIGTERM finishes the active session and exits 0', async () => {
  const dataDir = tempDir('sigterm');
  const server = await startServer({ dataDir });
  const created = await api(server, 'POST', '/api/v1/sessions', { body: { name: 'term' } });
  await sleep(1500);
  const exit = await server.stop('SIGTERM');
  assert.equal(exit.code, 0);
  const again = await startServer({ dataDir });
  try {
    const session = await api(again, 'GET', `/api/v1/sessions/${created.json.id}`);
    assert.equal(session.json.state, 'finished');
    assert.ok(session.json.frames >= 20, `frames kept: ${session.json.frames}`);
  } finally {
    await again.stop();
  }
});

test('SIGKILL during a session: after restart it is interrupted and holds its frames up to the last second', async () => {
  const dataDir = tempDir('sigkill');
  const server = await startServer({ dataDir });
  const client = await connectWs(server);
  await client.next((m) => m.type === 'frame');
  const created = await api(server, 'POST', '/api/v1/sessions', { body: { name: 'crash' } });
  const startedAt = client.texts.length;
  await sleep(3000);
  const streamed = client.texts.slice(startedAt).filter((m) => m.data.type === 'frame').length;
  server.child.kill('SIGKILL');
  await server.exited;
  const again = await startServer({ dataDir });
  try {
    const session = await api(again, 'GET', `/api/v1/sessions/${created.json.id}`);
    assert.equal(session.status, 200);
    assert.equal(session.json.state, 'interrupted');
    assert.ok(session.json.ended_at, 'an end time is set');
    assert.ok(session.json.summary && session.json.summary.frames === session.json.frames);
    // Everything but (at most) the last second was committed.
    assert.ok(session.json.frames >= streamed - kFps, `kept ${session.json.frames} of ${streamed} streamed frames`);
    assert.ok(session.json.frames <= streamed + 5);
    const csv = await api(again, 'GET', `/api/v1/sessions/${created.json.id}/frames.csv`, { raw: true });
    assert.equal(csvRows(csv.text).rows.length, session.json.rows);
    // A new session can start: the interrupted one is no longer active.
    assert.equal((await api(again, 'POST', '/api/v1/sessions', { body: { name: 'next' } })).status, 201);
  } finally {
    await again.stop();
  }
});
