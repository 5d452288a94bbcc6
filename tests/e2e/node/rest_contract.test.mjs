// Every REST endpoint of DESIGN section 5, its responses validated against proto/openapi.yaml with ajv.
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { after, before, test } from 'node:test';
import YAML from 'yaml';
import { api, loadContracts, protoDir, sleep, startServer } from './support.mjs';

const contracts = loadContracts();
let server;

before(async () => { server = await startServer(); });
after(async () => { await server?.stop(); });

// Calls an endpoint and checks status and body against the documented response.
async function call(method, template, apiPath, expectedStatus, options) {
  const response = await api(server, method, `/api/v1${apiPath}`, options);
  assert.equal(response.status, expectedStatus, `${method} ${apiPath}: ${response.text}`);
  const { validate, resolved } = contracts.responseValidator(template, method, expectedStatus);
  if (validate) {
    assert.ok(validate(response.json), `${method} ${apiPath} ${expectedStatus} does not match openapi.yaml: ` +
      `${JSON.stringify(validate.errors)}\n${response.text}`);
  } else if (resolved.content) {
    const type = Object.keys(resolved.content)[0];
    assert.ok((response.headers.get('content-type') || '').startsWith(type), `${apiPath} content type`);
  }
  return response;
}

test('health, status and config match the contract', async () => {
  const health = await call('GET', '/health', '/health', 200);
  assert.equal(health.json.status, 'ok');
  await sleep(1500);  // let the pipeline run so the status has rates and latencies
  const status = await call('GET', '/status', '/status', 200);
  assert.equal(status.json.source.state, 'running');
  assert.ok(status.json.fps > 10, `fps ${status.json.fps}`);
  assert.ok(status.json.latency.processing.samples > 0);
  const config = await call('GET', '/config', '/config', 200);
  assert.equal(config.json.stereo.num_disparities % 16, 0);
});

test('PATCH config applies a valid change and refuses a bad one naming the field', async () => {
  const before = (await call('GET', '/config', '/config', 200)).json;
  const patched = await call('PATCH', '/config', '/config', 200, { body: { pose: { model_level: 3 } } });
  assert.equal(patched.json.pose.model_level, 3);
  assert.equal((await call('GET', '/config', '/config', 200)).json.pose.model_level, 3);
  const bad = await call('PATCH', '/config', '/config', 400, { body: { stereo: { num_disparities: 50 } } });
  assert.match(bad.json.error.message, /stereo\.num_disparities/);
  const unknown = await call('PATCH', '/config', '/config', 400, { body: { stereo: { frobnicate: 1 } } });
  assert.match(unknown.json.error.message, /stereo\.frobnicate/);
  const wrongType = await call('PATCH', '/config', '/config', 400, { body: { pose: { model_level: 'high' } } });
  assert.match(wrongType.json.error.message, /pose\.model_level/);
  await call('PATCH', '/config', '/config', 400, { body: '{"pose": ' });
  await call('PATCH', '/config', '/config', 200, { body: { pose: { model_level: before.pose.model_level } } });
});

test('session lifecycle: create, conflict, get, stop, csv, delete', async () => {
  const empty = await call('GET', '/sessions', '/sessions', 200);
  assert.deepEqual(empty.json.sessions, []);
  const created = await call('POST', '/sessions', '/sessions', 201, { body: { name: 'Morning run', athlete: 'Ann' } });
  const id = created.json.id;
  assert.equal(created.json.state, 'active');
  assert.equal(created.headers.get('location'), `/api/v1/sessions/${id}`);
  const conflict = await call('POST', '/sessions', '/sessions', 409, { body: { name: 'second' } });
  assert.equal(conflict.json.error.code, 'conflict');
  await sleep(1200);
  const running = await call('GET', '/sessions/{id}', `/sessions/${id}`, 200);
  assert.ok(running.json.summary.frames > 0, 'a running session has a summary so far');
  const listed = await call('GET', '/sessions', '/sessions', 200);
  assert.equal(listed.json.sessions.length, 1);
  const stopped = await call('POST', '/sessions/{id}/stop', `/sessions/${id}/stop`, 200);
  assert.equal(stopped.json.state, 'finished');
  assert.ok(stopped.json.summary.frames >= 15, `frames ${stopped.json.summary.frames}`);
  assert.ok(stopped.json.summary.duration_s > 0.9);
  await call('POST', '/sessions/{id}/stop', `/sessions/${id}/stop`, 409);
  const csv = await call('GET', '/sessions/{id}/frames.csv', `/sessions/${id}/frames.csv`, 200, { raw: true });
  assert.equal(csv.headers.get('content-disposition'), `attachment; filename="session-${id}-Morning-run.csv"`);
  assert.equal(csv.headers.get('transfer-encoding'), 'chunked');
  assert.match(csv.text, /^frame,time_s,person,model_level,direction,head_u,/);
  assert.equal(csv.text.trim().split('\n').length - 1, stopped.json.rows);
  await call('DELETE', '/sessions/{id}', `/sessions/${id}`, 204);
  await call('GET', '/sessions/{id}', `/sessions/${id}`, 404);
  await call('DELETE', '/sessions/{id}', `/sessions/${id}`, 404);
  await call('POST', '/sessions/{id}/stop', `/sessions/${id}/stop`, 404);
  await call('GET', '/sessions/{id}/frames.csv', `/sessions/${id}/frames.csv`, 404);
  await call('GET', '/sessions/{id}', '/sessions/abc', 404);
});

test('an active session cannot be deleted', async () => {
  const created = await call('POST', '/sessions', '/sessions', 201, { body: { name: 'keep' } });
  await call('DELETE', '/sessions/{id}', `/sessions/${created.json.id}`, 409);
  await call('POST', '/sessions/{id}/stop', `/sessions/${created.json.id}/stop`, 200);
});

test('POST sessions refuses bad bodies naming the field', async () => {
  const badJson = await call('POST', '/sessions', '/sessions', 400, { body: '{"name": "x"' });
  assert.match(badJson.json.error.message, /not valid JSON/);
  const wrongType = await call('POST', '/sessions', '/sessions', 400, { body: { name: 5 } });
  assert.match(wrongType.json.error.message, /^name must be a string/);
  const missing = await call('POST', '/sessions', '/sessions', 400, { body: { athlete: 'Ann' } });
  assert.match(missing.json.error.message, /name is required/);
  const athlete = await call('POST', '/sessions', '/sessions', 400, { body: { name: 'x', athlete: [] } });
  assert.match(athlete.json.error.message, /^athlete must be a string/);
  const unknown = await call('POST', '/sessions', '/sessions', 400, { body: { name: 'x', colour: 'red' } });
  assert.match(unknown.json.error.message, /colour/);
  await call('POST', '/sessions', '/sessions', 400, { body: [1, 2] });
});

test('the OpenAPI document is served and equals proto/openapi.yaml', async () => {
  const served = await call('GET', '/openapi.yaml', '/openapi.yaml', 200, { raw: true });
  const file = fs.readFileSync(path.join(protoDir, 'openapi.yaml'), 'utf8');
  assert.equal(served.text, file);
  const document = YAML.parse(served.text);
  assert.match(document.openapi, /^3\./);
  for (const endpoint of ['/health', '/status', '/config', '/sessions', '/sessions/{id}', '/sessions/{id}/stop',
    '/sessions/{id}/frames.csv']) {
    assert.ok(document.paths[endpoint], `${endpoint} documented`);
  }
});

test('unknown API paths are JSON 404, other paths a plain page', async () => {
  const apiMissing = await api(server, 'GET', '/api/v1/nothing');
  assert.equal(apiMissing.status, 404);
  assert.equal(apiMissing.json.error.code, 'not_found');
  const pageMissing = await api(server, 'GET', '/nothing.html');
  assert.equal(pageMissing.status, 404);
  assert.match(pageMissing.headers.get('content-type'), /^text\/plain/);
  const wrongMethod = await api(server, 'PUT', '/api/v1/sessions');
  assert.equal(wrongMethod.status, 405);
  const wrongRouteMethod = await api(server, 'DELETE', '/api/v1/config');
  assert.equal(wrongRouteMethod.status, 405);
  assert.match(wrongRouteMethod.headers.get('allow'), /PATCH/);
  const index = await api(server, 'GET', '/');
  assert.equal(index.status, 200);
  assert.match(index.headers.get('content-type'), /^text\/html/);
  assert.match(index.text, /\/ws/);
});
