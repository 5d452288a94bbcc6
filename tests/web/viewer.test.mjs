// The live page against the real server playing the bundled recording: the 3D skeleton follows the WebSocket
// frames, the charts gain points, the preview loads, sessions start, stop, download and delete from the page,
// the model level and refused configuration values go through PATCH /config, capture-to-display latency, and
// screenshots at 1280x800 and 1024x768 that are not blank. The page must log no console error or warning.
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { after, before, test } from 'node:test';
import {
  api, artifactsDir, decodePng, hook, imageStats, launchBrowser, openPage, percentile, sleep, startServer, waitFor,
} from './support.mjs';

let server;
let browser;
let view;  // {page, problems, frames}

before(async () => {
  server = await startServer();
  browser = await launchBrowser();
  view = await openPage(browser, { width: 1280, height: 800 });
  await view.page.goto(`${server.base}/`);
  await waitFor('frames drawn', async () => (await hook(view.page, 'frames')).drawn >= 10, 20000);
});

after(async () => {
  await browser?.close();
  await server?.stop();
});

const worldOf = (point) => [point.x, -point.y, -point.z];

// The scene's joints and the frame drawn, read together so they belong to each other.
async function sceneNow(page) {
  return page.evaluate(() => ({
    frames: window.__smc.frames(), people: window.__smc.scenePeople(), scales: window.__smc.sceneScales(),
  }));
}

test('the 3D skeleton follows the frames and matches the last WebSocket frame', async () => {
  const seen = new Set();
  const firstPositions = [];
  let matched = 0;
  const lags = [];
  for (let attempt = 0; attempt < 40 && (matched < 5 || seen.size < 5); attempt += 1) {
    await sleep(120);
    const { frames, people, scales } = await sceneNow(view.page);
    // The page draws the newest frame it had at its last animation frame: at most a few frames behind what
    // arrived since, however slowly this (software-rendered) browser draws.
    const lastOnTheWire = JSON.parse(view.frames[view.frames.length - 1]).index;
    assert.ok(frames.drawnIndex <= lastOnTheWire && lastOnTheWire - frames.drawnIndex <= 15,
              `drawn ${frames.drawnIndex}, last WebSocket frame ${lastOnTheWire}`);
    lags.push(lastOnTheWire - frames.drawnIndex);
    const payload = view.frames.map((text) => JSON.parse(text)).find((f) => f.index === frames.drawnIndex);
    if (!payload || !payload.people.length) continue;
    const expected = Object.entries(payload.people[0].joints).filter(([, p]) => p.x != null && p.y != null && p.z != null);
    assert.ok(people.length >= 1, 'a skeleton in the scene');
    const scene = people[0].joints;
    assert.deepEqual(Object.keys(scene).sort(), expected.map(([name]) => name).sort(),
                     `the scene shows exactly the key points with 3D coordinates of frame ${payload.index}`);
    for (const [name, point] of expected) {
      worldOf(point).forEach((value, axis) => {
        assert.ok(Math.abs(scene[name][axis] - value) < 1e-9, `${name}[${axis}]: scene ${scene[name][axis]}, frame ${value}`);
      });
    }
    // Each sphere's size follows its joint's confidence: 0.4 of full at 0, full at 1.
    for (const [name, point] of expected) {
      const size = 0.4 + 0.6 * Math.min(Math.max(point.confidence, 0), 1);
      assert.ok(Math.abs(scales[0].joints[name] - size) < 1e-9,
                `${name}: sphere scale ${scales[0].joints[name]}, confidence ${point.confidence}`);
    }
    matched += 1;
    seen.add(payload.index);
    firstPositions.push(JSON.stringify(scene));
  }
  console.log(`# drawn frame behind the last WebSocket frame by ${lags.join(', ')} frames`);
  assert.ok(matched >= 5, `matched ${matched} drawn frames against the WebSocket frames`);
  assert.ok(seen.size >= 5, `the drawn frame changed (${seen.size} distinct)`);
  assert.ok(new Set(firstPositions).size >= 3, 'joint positions in the scene change as frames arrive');
});

test('the charts gain points', async () => {
  const before = await hook(view.page, 'chartPoints');
  await sleep(1500);
  const later = await hook(view.page, 'chartPoints');
  for (const chart of ['motion', 'cyclic', 'com']) {
    assert.ok(later[chart] > before[chart] + 10, `${chart}: ${before[chart]} -> ${later[chart]} points`);
  }
  // The plots drew something: a canvas per chart with a size.
  const canvases = await view.page.$$eval('#charts canvas', (list) => list.map((c) => [c.width, c.height]));
  assert.equal(canvases.length, 3);
  for (const [width, height] of canvases) assert.ok(width > 100 && height > 60, `chart canvas ${width}x${height}`);
});

test('the preview image loads and switches channel', async () => {
  const first = await waitFor('overlay preview', async () => {
    const state = await hook(view.page, 'preview');
    return state.loaded && state.naturalWidth > 0 && state;
  });
  assert.equal(first.channel, 'overlay');
  assert.match(first.src, /^\/stream\/overlay\.mjpg\?/);
  await view.page.selectOption('#preview-channel', 'disparity');
  const disparity = await waitFor('disparity preview', async () => {
    const state = await hook(view.page, 'preview');
    return state.channel === 'disparity' && state.loaded && state.naturalWidth > 0 && state;
  });
  assert.match(disparity.src, /^\/stream\/disparity\.mjpg\?/);
  await view.page.selectOption('#preview-channel', 'overlay');
  await waitFor('overlay again', async () => (await hook(view.page, 'preview')).loaded);
});

test('capture-to-display latency on the bundled recording: median under 50 ms, p99 under 100 ms', async () => {
  const start = await view.page.evaluate(() => ({ samples: window.__smc.latencies().length, frames: window.__smc.frames() }));
  await sleep(8000);
  const end = await view.page.evaluate(() => ({ samples: window.__smc.latencies(), frames: window.__smc.frames() }));
  const samples = end.samples.slice(start.samples);
  const median = percentile(samples, 0.5);
  const p99 = percentile(samples, 0.99);
  const drawnFps = (end.frames.drawn - start.frames.drawn) / 8;
  const receivedFps = (end.frames.received - start.frames.received) / 8;
  console.log(`# latency capture->display over ${samples.length} frames: median ${median.toFixed(1)} ms, ` +
              `p99 ${p99.toFixed(1)} ms, max ${Math.max(...samples).toFixed(1)} ms ` +
              `(received ${receivedFps.toFixed(1)} frames/s, drew ${drawnFps.toFixed(1)}/s)`);
  assert.ok(samples.length >= 30, `${samples.length} frames drawn in 8 s`);
  assert.ok(samples.every((ms) => ms > 0), 'latencies are positive (same clock)');
  assert.ok(median < 50, `median ${median} ms`);
  // Under the sanitizers one slow frame in the ~70 drawn is the instrumentation's (p99 95-135 ms there, where
  // the release build's run asserts the product's tail); that build checks memory and behaviour, not speed.
  if (!process.env.SMC_SANITIZED) assert.ok(p99 < 100, `p99 ${p99} ms`);
  const shown = await view.page.textContent('#latency');
  assert.match(shown, /^\d+ ms \(\d+\)$/);
});

test('a session started in the page is listed over REST, stops, downloads its CSV and is deleted', async () => {
  const { page } = view;
  await page.click('#tab-sessions');
  await page.fill('#session-name', 'web test');
  await page.fill('#session-athlete', 'Ada');
  await page.fill('#session-notes', 'from the browser test');
  await page.click('#session-start');
  const started = await waitFor('the session over REST', async () => {
    const { json } = await api(server, 'GET', '/sessions');
    return json.sessions.find((s) => s.name === 'web test' && s.state === 'active');
  });
  assert.equal(started.athlete, 'Ada');
  assert.equal(started.notes, 'from the browser test');
  await waitFor('the status bar shows the session', async () => /web test/.test(await page.textContent('#session-status')));
  await sleep(1500);
  assert.equal(await page.isDisabled('#session-stop'), false);
  await page.click('#session-stop');
  const stopped = await waitFor('the session stopped', async () => {
    const { json } = await api(server, 'GET', `/sessions/${started.id}`);
    return json.state === 'finished' && json;
  });
  assert.ok(stopped.frames > 10, `${stopped.frames} frames recorded`);
  const item = page.locator(`#session-list li[data-id="${started.id}"]`);
  await waitFor('the summary in the list', async () => /m\/s/.test(await item.locator('.summary').textContent()));
  // The line shows the walking speed when the session has one, else the report's 5-frame speed, labelled.
  const s = stopped.summary;
  const speed = s.mean_walking_speed_mps > 0
    ? `walking ${s.mean_walking_speed_mps.toFixed(2)} m/s, max ${s.max_walking_speed_mps.toFixed(2)}`
    : `5-frame speed ${s.mean_speed_mps.toFixed(2)} m/s, max ${s.max_speed_mps.toFixed(2)}`;
  assert.ok((await item.locator('.summary').textContent()).includes(speed), `the line shows "${speed}"`);

  const [download] = await Promise.all([page.waitForEvent('download'), item.locator('a', { hasText: 'Download CSV' }).click()]);
  assert.match(download.suggestedFilename(), new RegExp(`^session-${started.id}-web-test\\.csv$`));
  const csv = fs.readFileSync(await download.path(), 'utf8').split('\n').filter(Boolean);
  assert.match(csv[0], /^frame,time_s,person,model_level,direction,/);
  assert.match(csv[0], /com_x,com_y,com_z,speed_mps,accel_mps2,cyclic_area_px/);
  assert.ok(csv.length > 10, `${csv.length - 1} rows`);

  // Delete asks first; Cancel keeps the session.
  await item.locator('button', { hasText: 'Delete' }).click();
  await page.click('#confirm-cancel');
  await sleep(300);
  assert.equal((await api(server, 'GET', `/sessions/${started.id}`)).status, 200);
  await item.locator('button', { hasText: 'Delete' }).click();
  assert.match(await page.textContent('#confirm-text'), /web test/);
  await page.click('#confirm-ok');
  await waitFor('the session deleted', async () => (await api(server, 'GET', `/sessions/${started.id}`)).status === 404);
  await waitFor('gone from the list', async () => (await item.count()) === 0);
  await page.click('#tab-controls');
});

test('the model level set in the page goes to the server and shows in the frames', async () => {
  const { page } = view;
  const select = page.locator('#gui .lil-controller', { hasText: 'model level' }).locator('select');
  await select.selectOption({ label: '3 neck' });
  await waitFor('model_level 3 in force', async () => (await api(server, 'GET', '/config')).json.pose.model_level === 3);
  await waitFor('frames at level 3 or below', async () => {
    const frame = await hook(page, 'drawnFrame');
    return frame?.people[0] && frame.people[0].model_level <= 3 && frame.people[0].model_level > 0;
  });
  await select.selectOption({ label: 'auto' });
  await waitFor('model_level auto', async () => (await api(server, 'GET', '/config')).json.pose.model_level === 0);
});

async function screenshotAt(width, height) {
  const { page } = view;
  await page.setViewportSize({ width, height });
  const before = (await hook(page, 'frames')).drawn;
  await waitFor('frames drawn at the new size', async () => (await hook(page, 'frames')).drawn > before + 5);
  await sleep(400);  // a chart redraw after the resize
  fs.mkdirSync(artifactsDir, { recursive: true });
  const file = path.join(artifactsDir, `viewer-${width}x${height}.png`);
  await page.screenshot({ path: file });
  console.log(`# screenshot ${file}`);
  const layout = await page.evaluate(() => {
    const box = (selector) => {
      const r = document.querySelector(selector).getBoundingClientRect();
      return { x: r.x, y: r.y, width: r.width, height: r.height };
    };
    return {
      scroll: [document.documentElement.scrollWidth, document.documentElement.scrollHeight],
      view: box('#view'), preview: box('#preview-img'), charts: box('#charts'), status: box('#statusbar'),
      fontPx: parseFloat(getComputedStyle(document.body).fontSize),
    };
  });
  assert.ok(layout.scroll[0] <= width && layout.scroll[1] <= height, `no page scrolling: ${layout.scroll}`);
  assert.ok(layout.view.width >= width * 0.6 && layout.view.height >= height * 0.45, `3D view ${JSON.stringify(layout.view)}`);
  assert.ok(layout.preview.width >= 280, `preview ${JSON.stringify(layout.preview)}`);
  assert.ok(layout.charts.height >= 150 && layout.charts.y + layout.charts.height <= height + 1, 'charts on screen');
  assert.ok(layout.fontPx >= 13, 'readable font');
  // The 3D area is a picture, not a blank canvas: many colours and contrast.
  const clip = { x: layout.view.x, y: layout.view.y, width: layout.view.width, height: layout.view.height };
  const stats = imageStats(decodePng(await page.screenshot({ clip })));
  console.log(`# ${width}x${height} 3D area: ${stats.colours} colours, luminance std ${stats.luminanceStd.toFixed(1)}`);
  assert.ok(stats.colours >= 20, `${stats.colours} distinct colours in the 3D view`);
  assert.ok(stats.luminanceStd >= 5, `luminance std ${stats.luminanceStd}`);
}

test('screenshots at 1280x800 and 1024x768 are not blank and fit the screen', async () => {
  await screenshotAt(1280, 800);
  await screenshotAt(1024, 768);
  await view.page.setViewportSize({ width: 1280, height: 800 });
});

test('the page logged no console error or warning', () => {
  assert.deepEqual(view.problems, []);
});

test('a refused configuration value shows the server\'s message and the panel returns to the value in force', async () => {
  const refused = await openPage(browser, { width: 1280, height: 800 });
  try {
    await refused.page.goto(`${server.base}/`);
    const input = refused.page.locator('#gui [data-key="stereo.num_disparities"] input');
    await input.waitFor();
    const inForce = (await api(server, 'GET', '/config')).json.stereo.num_disparities;
    await waitFor('the value in force', async () => Number(await input.inputValue()) === inForce);
    await input.fill('50');
    await input.press('Enter');
    const error = refused.page.locator('#config-error');
    await error.waitFor({ state: 'visible' });
    const expected = (await api(server, 'PATCH', '/config', { body: { stereo: { num_disparities: 50 } } })).json.error.message;
    assert.match(expected, /num_disparities/);
    assert.equal(await error.textContent(), expected);
    await waitFor('back to the value in force', async () => Number(await input.inputValue()) === inForce);
    assert.equal((await api(server, 'GET', '/config')).json.stereo.num_disparities, inForce);
    // The browser itself reports the refused request; nothing else may show up.
    const others = refused.problems.filter((p) => !/Failed to load resource: the server responded with a status of 400/.test(p));
    assert.deepEqual(others, []);
  } finally {
    await refused.context.close();
  }
});
