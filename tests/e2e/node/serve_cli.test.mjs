// `stereomocap serve` on the command line: bad flags and sources exit 2 naming them; the synthetic source serves.
import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';
import { test } from 'node:test';
import { api, binary, connectWs, startServer, tempDir } from './support.mjs';

function serve(args) {
  return spawnSync(binary, ['serve', '--data', tempDir('cli'), ...args], { encoding: 'utf8', timeout: 30000 });
}

test('bad sources and listen addresses exit 2 naming them', () => {
  const cases = [
    [['--source', 'uvc'], /--calibration FILE is required with --source uvc/],
    [['--source', 'uvc:12'], /VID:PID/],
    [['--source', 'camera:1'], /unknown source kind "camera"/],
    [['--source', 'recording:/nonexistent/rec'], /\/nonexistent\/rec/],
    [['--source', 'synthetic:moonwalk'], /moonwalk/],
    [['--listen', 'localhost'], /--listen must be ADDR:PORT/],
    [['--listen', '127.0.0.1:99999'], /--listen/],
    [['--frobnicate'], /--frobnicate/],
  ];
  for (const [args, message] of cases) {
    const result = serve(args);
    assert.equal(result.status, 2, `${args.join(' ')}: ${result.stderr}`);
    assert.match(result.stderr, message);
  }
});

test('serve --help lists the flags', () => {
  const result = spawnSync(binary, ['serve', '--help'], { encoding: 'utf8' });
  assert.equal(result.status, 0);
  for (const flag of ['--source', '--listen', '--data', '--token', '--config']) assert.match(result.stdout, new RegExp(flag));
});

test('the synthetic source renders live', async () => {
  const server = await startServer({ source: 'synthetic:walk-left-right' });
  try {
    const client = await connectWs(server);
    const hello = await client.next((m) => m.type === 'hello');
    assert.equal(hello.source.description.startsWith('synthetic:') || hello.source.description.includes('walk-left-right'), true);
    await client.next((m) => m.type === 'frame' && m.people.length > 0, 10000);
    assert.equal((await api(server, 'GET', '/api/v1/health')).status, 200);
    await client.close();
  } finally {
    await server.stop();
  }
});
