// A token-protected server (a non-loopback listen address): the page, served as a 401, asks for the token,
// says so when one is refused, and then works with it (frames, preview, sessions, configuration). A page opened
// with the printed ?token= URL needs no dialog, removes the token from the address bar and keeps it for the tab.
import assert from 'node:assert/strict';
import { after, before, test } from 'node:test';
import { hook, launchBrowser, openPage, startServer, waitFor } from './support.mjs';

const token = 'web-test-token-7f3a';
let server;
let browser;

before(async () => {
  server = await startServer({ listen: '0.0.0.0:0', extra: ['--token', token] });
  server.base = `http://127.0.0.1:${server.port}`;  // connect through loopback only
  browser = await launchBrowser();
});

after(async () => {
  await browser?.close();
  await server?.stop();
});

async function works(page) {
  await waitFor('frames drawn', async () => (await hook(page, 'frames')).drawn >= 10, 20000);
  const preview = await waitFor('the preview', async () => {
    const state = await hook(page, 'preview');
    return state.loaded && state.naturalWidth > 0 && state;
  });
  assert.match(preview.src, new RegExp(`token=${token}`));
  await page.locator('#gui [data-key="stereo.num_disparities"] input').waitFor();
  assert.equal(await page.isVisible('#alert'), false);
}

test('without a token the page asks for it, refuses a wrong one, then works', async () => {
  const view = await openPage(browser);
  try {
    const response = await view.page.goto(`${server.base}/`);
    assert.equal(response.status(), 401);
    await view.page.locator('#token-dialog').waitFor({ state: 'visible' });
    assert.equal(await hook(view.page, 'askingForToken'), true);
    await view.page.fill('#token-input', 'wrong-token');
    await view.page.click('#token-submit');
    await waitFor('the refusal', async () => /refused/.test(await view.page.textContent('#token-error')));
    assert.equal(await view.page.isVisible('#token-dialog'), true);
    await view.page.fill('#token-input', token);
    await view.page.click('#token-submit');
    await view.page.locator('#token-dialog').waitFor({ state: 'hidden' });
    await works(view.page);
    // The only console complaints are the requests refused before the token was given.
    const others = view.problems.filter((p) => !/status of 401/.test(p));
    assert.deepEqual(others, []);
  } finally {
    await view.context.close();
  }
});

test('the printed ?token= URL works at once, leaves the address bar and survives a reload', async () => {
  const view = await openPage(browser);
  try {
    await view.page.goto(`${server.base}/?token=${token}`);
    await works(view.page);
    assert.equal(await view.page.isVisible('#token-dialog'), false);
    assert.equal(new URL(view.page.url()).search, '');
    await view.page.reload();
    await works(view.page);
    assert.equal(await view.page.isVisible('#token-dialog'), false);
    assert.deepEqual(view.problems.filter((p) => !/status of 401/.test(p)), []);
  } finally {
    await view.context.close();
  }
});
