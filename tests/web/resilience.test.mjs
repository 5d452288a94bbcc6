// The page rides out trouble by itself: a stalled stream is shown (the server frozen with SIGSTOP), and when the
// server stops and starts again on the same port the page reconnects with backoff, reopens the preview and draws
// again; the animation loop keeps running all along.
import assert from 'node:assert/strict';
import { after, before, test } from 'node:test';
import { hook, launchBrowser, openPage, sleep, startServer, tempDir, waitFor } from './support.mjs';

let server;
let browser;
let view;
const dataDir = tempDir('resilience');

before(async () => {
  server = await startServer({ dataDir });
  browser = await launchBrowser();
  view = await openPage(browser);
  await view.page.goto(`${server.base}/`);
  await waitFor('frames drawn', async () => (await hook(view.page, 'frames')).drawn >= 10, 20000);
});

after(async () => {
  await browser?.close();
  if (server?.child.signalCode === null) server.child.kill('SIGCONT');
  await server?.stop();
});

// Resolves once the page ran `count` animation frames: it did not freeze.
const animationFrames = (page, count) => page.evaluate((n) => new Promise((done) => {
  let left = n;
  const step = () => (--left <= 0 ? done(true) : requestAnimationFrame(step));
  requestAnimationFrame(step);
}), count);

test('a stalled stream is shown, and clears when frames come again', async () => {
  server.child.kill('SIGSTOP');
  try {
    await waitFor('the stall alert', async () => /stalled/.test(await view.page.textContent('#alert')), 8000);
    assert.equal(await view.page.isVisible('#alert'), true);
    assert.equal(await animationFrames(view.page, 10), true);
  } finally {
    server.child.kill('SIGCONT');
  }
  const drawn = (await hook(view.page, 'frames')).drawn;
  await waitFor('frames again', async () => (await hook(view.page, 'frames')).drawn > drawn + 10, 10000);
  await waitFor('the alert cleared', async () => !(await view.page.isVisible('#alert')), 5000);
});

test('the page reconnects by itself when the server stops and starts again', async () => {
  const { port } = server;
  const before = await hook(view.page, 'frames');
  const previewBefore = await hook(view.page, 'preview');
  await server.stop();
  await waitFor('the page noticed', async () => (await hook(view.page, 'connection')) !== 'open', 5000);
  await waitFor('the outage shown', async () => /unreachable|connecting/.test(await view.page.textContent('#alert')), 3000);
  assert.equal(await animationFrames(view.page, 10), true);
  await sleep(1500);  // a real outage: some reconnection attempts fail
  server = await startServer({ listen: `127.0.0.1:${port}`, dataDir });
  const started = Date.now();
  await waitFor('open again', async () => (await hook(view.page, 'connection')) === 'open', 15000);
  await waitFor('frames again', async () => (await hook(view.page, 'frames')).received > before.received + 20, 15000);
  console.log(`# reconnected ${((Date.now() - started) / 1000).toFixed(1)} s after the server came back`);
  const previewAfter = await waitFor('the preview reopened', async () => {
    const state = await hook(view.page, 'preview');
    return state.loaded && state.src !== previewBefore.src && state;
  });
  assert.ok(previewAfter.naturalWidth > 0);
  await waitFor('the alert cleared', async () => !(await view.page.isVisible('#alert')), 5000);
  assert.equal(await view.page.textContent('#conn'), 'live');
});
