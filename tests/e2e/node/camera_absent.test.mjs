// Issue 5: a server on a camera that is not attached stays up: status reports the source `disconnected` with
// the device fault (checked against proto/openapi.yaml), a raw session cannot start (503), and SIGTERM still stops
// it promptly (the capture thread waiting for the camera is woken).
import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';
import path from 'node:path';
import { test } from 'node:test';
import { api, binary, loadContracts, sleep, startServer, tempDir } from './support.mjs';

const kDocData = '/usr/share/doc/opencv-doc/examples/data';

test('an absent camera is reported as disconnected and the server stays up', async () => {
  const calibration = path.join(tempDir('camcal'), 'calibration.yml');
  const calibrate = spawnSync(binary, ['calibrate', '--left', `${kDocData}/left[0-9]*.jpg`, '--right',
    `${kDocData}/right[0-9]*.jpg`, '--board', '9x6', '--square', '0.025', '--out', calibration],
  { encoding: 'utf8', timeout: 120000 });
  assert.equal(calibrate.status, 0, calibrate.stderr);

  const server = await startServer({ source: 'v4l2:/dev/video-smc-absent',
    extra: ['--calibration', calibration, '--size', '640x480'] });
  try {
    await sleep(1500);
    const status = await api(server, 'GET', '/api/v1/status');
    assert.equal(status.status, 200);
    assert.equal(status.json.source.connection.state, 'disconnected');
    assert.match(status.json.source.connection.error, /video-smc-absent: no such device/);
    assert.equal(status.json.source.state, 'running', 'the pipeline waits for the camera, it has not failed');
    const check = loadContracts().responseValidator('/status', 'get', 200);
    assert.ok(check.validate(status.json), JSON.stringify(check.validate.errors));

    const raw = await api(server, 'POST', '/api/v1/sessions', { body: { name: 'raw', record_raw: true } });
    assert.equal(raw.status, 503);
    assert.match(raw.json.error.message, /no frames/);
    const health = await api(server, 'GET', '/api/v1/health');
    assert.equal(health.status, 200);
  } finally {
    const started = Date.now();
    const { code } = await server.stop('SIGTERM');
    assert.equal(code, 0);
    assert.ok(Date.now() - started < 5000, `stopped in ${Date.now() - started} ms`);
  }
});
