// Issue 5: a live session recorded raw (POST /sessions with record_raw) is a recording folder under the data
// folder; `stereomocap process` on it with the same configuration gives exactly the session's frames.csv
// (deterministic replay: JPEG packets stored untouched, times exact, the session starts from a clean state),
// and another configuration gives other numbers. Responses are checked against proto/openapi.yaml.
import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import { test } from 'node:test';
import { api, binary, connectWs, loadContracts, sleep, startServer, tempDir } from './support.mjs';

// A 12 s walk, so that a 3 s session started in the first seconds never meets the loop point.
function longWalk() {
  const out = path.join(tempDir('rawsrc'), 'walk');
  const result = spawnSync(binary, ['synth', '--scenario', 'walk-left-right', '--seed', '6', '--frames', '360',
    '--out', out], { encoding: 'utf8', timeout: 300000 });
  assert.equal(result.status, 0, result.stderr);
  return out;
}

function processCsv(recording, extra = []) {
  const out = path.join(tempDir('rawcsv'), 'replay.csv');
  const result = spawnSync(binary, ['process', recording, '--csv', out, ...extra], { encoding: 'utf8', timeout: 300000 });
  assert.equal(result.status, 0, result.stderr);
  return fs.readFileSync(out, 'utf8');
}

test('a session recorded raw replays to the same CSV', async () => {
  const contracts = loadContracts();
  const server = await startServer({ source: `recording:${longWalk()}` });
  try {
    const client = await connectWs(server);
    await client.next((m) => m.type === 'frame');
    const bad = await api(server, 'POST', '/api/v1/sessions', { body: { name: 'raw', record_raw: 'yes' } });
    assert.equal(bad.status, 400);
    assert.match(bad.json.error.message, /record_raw/);

    const created = await api(server, 'POST', '/api/v1/sessions', { body: { name: 'raw', record_raw: true } });
    assert.equal(created.status, 201, created.text);
    const folder = created.json.raw_recording;
    assert.ok(folder && folder.startsWith(server.dataDir), `the recording is under the data folder: ${folder}`);
    const second = await api(server, 'POST', '/api/v1/sessions', { body: { name: 'again', record_raw: true } });
    assert.equal(second.status, 409);
    await sleep(3000);
    const status = await api(server, 'GET', '/api/v1/status');
    assert.equal(status.json.source.connection.state, 'connected');
    const statusCheck = contracts.responseValidator('/status', 'get', 200);
    assert.ok(statusCheck.validate(status.json), JSON.stringify(statusCheck.validate.errors));

    const stopped = await api(server, 'POST', `/api/v1/sessions/${created.json.id}/stop`);
    assert.equal(stopped.status, 200);
    assert.equal(stopped.json.raw_recording, folder);
    const live = await api(server, 'GET', `/api/v1/sessions/${created.json.id}/frames.csv`, { raw: true });

    const info = JSON.parse(fs.readFileSync(path.join(folder, 'recording.json'), 'utf8'));
    assert.equal(info.frames_dropped, 0);
    assert.equal(info.frames, stopped.json.frames, 'one recorded frame per session frame');
    assert.ok(info.frames >= 45, `about 3 s: ${info.frames}`);

    const replay = processCsv(folder);
    assert.equal(replay.split('\n').length, live.text.split('\n').length);
    assert.equal(replay, live.text, 'process on the raw recording gives the live session CSV');
    console.log(`raw session: ${info.frames} frames, ${replay.split('\n').length - 2} CSV rows, replay identical`);

    const config = path.join(tempDir('rawcfg'), 'config.json');
    fs.writeFileSync(config, JSON.stringify({ metrics: { speed_window_frames: 9 } }));
    assert.notEqual(processCsv(folder, ['--config', config]), live.text, 'another configuration, other numbers');
    // The Session contract with raw_recording (the summary's own contract is the sessions tests' subject).
    const sessionCheck = contracts.responseValidator('/sessions/{id}/stop', 'post', 200);
    const valid = sessionCheck.validate({ ...stopped.json, summary: null });
    assert.ok(valid, JSON.stringify(sessionCheck.validate.errors));
  } finally {
    await server.stop();
  }
});
