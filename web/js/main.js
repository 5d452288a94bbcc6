// Wires the viewer together: access (token), the WebSocket connection, the 3D stage with skeleton and trail,
// charts, preview, sessions, controls and the status bar. Messages only update state; one animation loop draws
// the newest frame, so the page never queues work behind a slow renderer.
import { ApiError, api, setUnauthorizedHandler } from './api.js';
import { askForToken, currentToken, initToken, pageWasRefused, setToken, withToken } from './auth.js';
import { Charts } from './charts.js';
import { LiveConnection } from './connection.js';
import { Controls } from './controls.js';
import { Preview } from './preview.js';
import { has3d, nowUnixMs, worldFromCamera } from './protocol.js';
import { Stage } from './scene.js';
import { Sessions } from './sessions.js';
import { SkeletonView } from './skeleton.js';
import { StatusBar } from './status.js';
import { installTestHook } from './test_hook.js';
import { Trail } from './trail.js';

const $ = (id) => document.getElementById(id);
const kStallMs = 2000;
const kStatusPollMs = 2000;
const kFloorWindow = 150;  // frames of lowest-foot heights the floor is the minimum of
const kJointRadiusM = 0.045;

initToken();

const status = new StatusBar({
  conn: $('conn'), dot: $('conn-dot'), fpsServer: $('fps-server'), fpsClient: $('fps-client'), latency: $('latency'),
  level: $('level'), direction: $('direction'), session: $('session-status'), alert: $('alert'),
});

function createStage() {
  try {
    return new Stage($('view-canvas'));
  } catch (error) {
    const message = $('view-message');
    message.textContent = `The 3D view needs WebGL, which this browser refused (${error.message}).`;
    message.hidden = false;
    return null;
  }
}

const stage = createStage();
const skeleton = stage ? new SkeletonView(stage) : null;
const trail = stage ? new Trail(stage) : null;
const charts = new Charts({ motion: $('chart-motion'), cyclic: $('chart-cyclic'), com: $('chart-com') });
const preview = new Preview({
  figure: $('preview'), img: $('preview-img'), select: $('preview-channel'), state: $('preview-state'),
  view: $('view'), side: $('side'),
});
const sessions = new Sessions({
  form: $('session-form'), name: $('session-name'), athlete: $('session-athlete'), notes: $('session-notes'),
  start: $('session-start'), stop: $('session-stop'), error: $('session-error'), list: $('session-list'),
  confirm: { dialog: $('confirm-dialog'), text: $('confirm-text') },
});
sessions.onActiveChange = (session) => status.setSession(session);
const stub = { setLength() {}, setShowBox() {}, dirty: false };  // stands in for the 3D parts without WebGL
const controls = new Controls($('gui'), $('config-error'),
                              { preview, trail: trail ?? stub, skeleton: skeleton ?? stub, stage: stage ?? stub });

// --- Access ---------------------------------------------------------------------------------------------------

let asking = null;

async function probeAccess() {
  try {
    await api.health();
    return 'ok';
  } catch (error) {
    return error instanceof ApiError && error.status === 401 ? 'unauthorized' : 'unreachable';
  }
}

// Asks for the token until the server takes one; one dialog at a time however many requests were refused.
function reauthorize(message) {
  asking ??= (async () => {
    status.setAlert('waiting for the access token', true);
    for (let text = message; ;) {
      setToken(await askForToken(text));
      if (await probeAccess() !== 'unauthorized') break;
      text = 'The server refused that token.';
    }
    status.setAlert('');
    asking = null;
    connection.restart();
  })();
  return asking;
}

setUnauthorizedHandler(() => reauthorize('The server asks for its access token.'));

// At start: a page served as 401 needs a token; a token kept from before is tried first.
async function ensureAccess() {
  if (!currentToken() && !pageWasRefused()) return;
  if (!currentToken()) {
    await reauthorize('');
    return;
  }
  if (await probeAccess() === 'unauthorized') {
    setToken('');
    await reauthorize('The token kept for this tab was refused.');
  }
}

// --- Live data -------------------------------------------------------------------------------------------------

let hello = null;
const footHeights = [];

function onHello(message) {
  hello = message;
  stage?.setRig(message.calibration);
  controls.setLevels(Object.keys(message.bones));
  sessions.setActive(message.session);
  preview.open();
  sessions.refresh();
  controls.load();
  pollStatus();
}

function updateFloor(person) {
  let lowest = Infinity;
  for (const name of ['foot_left', 'foot_right', 'lower_end']) {
    const point = person.joints[name];
    if (has3d(point)) lowest = Math.min(lowest, -point.y);
  }
  if (!Number.isFinite(lowest)) return;
  footHeights.push(lowest);
  if (footHeights.length > kFloorWindow) footHeights.shift();
  stage.setFloor(Math.min(...footHeights) - kJointRadiusM);
}

function onFrame(frame) {
  charts.add(frame);
  const person = frame.people[0];
  if (!stage || !person) return;
  const com = person.metrics.com;
  if (has3d(com)) trail.push(frame.time_s, worldFromCamera(com.x, com.y, com.z));
  updateFloor(person);
}

const connection = new LiveConnection(() => withToken(`${location.protocol === 'https:' ? 'wss' : 'ws'}://${location.host}/ws`), {
  hello: onHello,
  frame: onFrame,
  session: (message) => sessions.onEvent(message),
  state: (state, retryMs) => status.setConnection(state, retryMs),
  // An attempt that never opened: the server is away, or it wants a (new) token.
  failed: async () => {
    if (!asking && await probeAccess() === 'unauthorized') reauthorize('The server asks for its access token.');
  },
});

let statusTimer = 0;
let sourceAlert = '';

async function pollStatus() {
  clearTimeout(statusTimer);
  if (connection.state !== 'open') return;  // polling a server that is away only fills the console
  try {
    const body = await api.status();
    status.setServerFps(body.fps);
    const source = body.source;
    sourceAlert = source.state === 'running' || source.state === 'starting' ? ''
      : `source ${source.state}${source.error ? `: ${source.error}` : ''}`;
  } catch {
    // the connection's state tells the story
  }
  statusTimer = setTimeout(pollStatus, kStatusPollMs);
}

// Alerts in order of importance: server away, source stopped, stream stalled.
function refreshAlert(nowMs) {
  if (asking) return;
  if (connection.state === 'reconnecting' || connection.state === 'connecting') {
    status.setAlert(hello ? 'server unreachable, reconnecting…' : 'connecting to the server…', true);
  } else if (sourceAlert) {
    status.setAlert(`${sourceAlert} (source disconnected)`, true);
  } else if (connection.state === 'open' && nowMs - (connection.lastFrameAt || nowMs) > kStallMs) {
    status.setAlert(`stream stalled: no frame for ${((nowMs - connection.lastFrameAt) / 1000).toFixed(0)} s`);
  } else {
    status.setAlert('');
  }
}

setInterval(() => {
  const now = performance.now();
  status.refresh(now);
  refreshAlert(now);
}, 250);

// --- Drawing ---------------------------------------------------------------------------------------------------

let drawn = null;
let framesDrawn = 0;

function frameLoop() {
  const frame = connection.latest;
  const fresh = frame !== null && frame !== drawn;
  if (fresh) {
    skeleton.update(frame);
    const com = frame.people[0]?.metrics.com;
    if (has3d(com)) {
      const point = worldFromCamera(com.x, com.y, com.z);
      stage.frameOnce(point);
      stage.setFocus(point);
    }
    stage.dirty = true;
  }
  if (trail.update()) stage.dirty = true;
  const drew = stage.render();
  if (fresh && drew) {
    drawn = frame;
    framesDrawn += 1;
    status.frameDrawn(frame, nowUnixMs() - frame.captured_unix_ms, performance.now());
  }
  charts.tick(performance.now());
}

if (stage) {
  stage.renderer.setAnimationLoop(frameLoop);
} else {
  // No 3D view: the charts and the status still run.
  const chartsOnly = () => {
    const frame = connection.latest;
    if (frame && frame !== drawn) {
      drawn = frame;
      framesDrawn += 1;
      status.frameDrawn(frame, nowUnixMs() - frame.captured_unix_ms, performance.now());
    }
    charts.tick(performance.now());
    requestAnimationFrame(chartsOnly);
  };
  requestAnimationFrame(chartsOnly);
}

// --- Page controls ----------------------------------------------------------------------------------------------

for (const button of document.querySelectorAll('.view-buttons [data-view]')) {
  button.addEventListener('click', () => stage?.setView(button.dataset.view));
}
$('follow').addEventListener('change', (event) => stage?.setFollow(event.target.checked));
for (const tab of document.querySelectorAll('.tabs [role=tab]')) {
  tab.addEventListener('click', () => {
    for (const other of document.querySelectorAll('.tabs [role=tab]')) {
      const selected = other === tab;
      other.setAttribute('aria-selected', String(selected));
      $(other.dataset.panel).hidden = !selected;
    }
  });
}

installTestHook({
  connection, skeleton, charts, preview, status, controls, sessions,
  drawn: () => drawn, framesDrawn: () => framesDrawn, hello: () => hello, asking: () => asking !== null,
});

await ensureAccess();
connection.start();
