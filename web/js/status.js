// The status bar: connection state, server and client frames per second, capture-to-display latency, model
// level and movement direction of the first person, the active session with its elapsed time, and an alert
// when the server is away, the stream stalled or the source stopped. Also the latency record that the test hook
// reads (proto/ws frame.captured_unix_ms against this page's clock at the moment the frame was drawn).
import { kDirections } from './protocol.js';

const kWindowMs = 2000;
const kKeptSamples = 3000;

export function median(values) {
  if (!values.length) return NaN;
  const sorted = [...values].sort((a, b) => a - b);
  const middle = sorted.length >> 1;
  return sorted.length % 2 ? sorted[middle] : (sorted[middle - 1] + sorted[middle]) / 2;
}

function clock(seconds) {
  const s = Math.max(0, Math.floor(seconds));
  const h = Math.floor(s / 3600);
  const mm = String(Math.floor(s / 60) % 60).padStart(2, '0');
  const ss = String(s % 60).padStart(2, '0');
  return h ? `${h}:${mm}:${ss}` : `${mm}:${ss}`;
}

export class StatusBar {
  constructor(elements) {
    this.el = elements;
    this.draws = [];       // performance.now() of each frame drawn, last kWindowMs
    this.latencies = [];   // {at, ms, index}, last kKeptSamples
    this.serverFps = null;
    this.session = null;
  }

  setConnection(state, retryMs) {
    const text = { connecting: 'connecting', open: 'live', reconnecting: 'reconnecting', idle: 'idle' }[state] ?? state;
    this.el.conn.textContent = state === 'reconnecting' && retryMs ? `${text} in ${(retryMs / 1000).toFixed(1)} s` : text;
    this.el.dot.className = `dot ${state === 'open' ? 'open' : state === 'reconnecting' ? 'closed' : ''}`;
  }

  // A frame was drawn: its latency (ms) from capture to now.
  frameDrawn(frame, latencyMs, nowMs) {
    this.draws.push(nowMs);
    while (this.draws.length && this.draws[0] < nowMs - kWindowMs) this.draws.shift();
    this.latencies.push({ at: nowMs, ms: latencyMs, index: frame.index });
    if (this.latencies.length > kKeptSamples) this.latencies.splice(0, this.latencies.length - kKeptSamples);
    const person = frame.people[0];
    this.el.level.textContent = person ? String(person.model_level) : 'nobody';
    this.el.direction.textContent = person ? kDirections[person.direction] ?? person.direction : '-';
  }

  setServerFps(fps) {
    this.serverFps = fps;
  }

  setSession(session) {
    this.session = session;
  }

  setAlert(text, bad = false) {
    this.el.alert.hidden = !text;
    this.el.alert.textContent = text;
    this.el.alert.classList.toggle('bad', bad);
  }

  // Refreshes the numbers; called a few times a second.
  refresh(nowMs) {
    while (this.draws.length && this.draws[0] < nowMs - kWindowMs) this.draws.shift();
    this.el.fpsClient.textContent = (this.draws.length / (kWindowMs / 1000)).toFixed(1);
    this.el.fpsServer.textContent = this.serverFps == null ? '-' : this.serverFps.toFixed(1);
    const recent = this.latencies.filter((s) => s.at >= nowMs - kWindowMs).map((s) => s.ms);
    const last = this.latencies[this.latencies.length - 1];
    this.el.latency.textContent = recent.length
      ? `${median(recent).toFixed(0)} ms (${last.ms.toFixed(0)})` : '-';
    if (this.session) {
      const elapsed = (Date.now() - Date.parse(this.session.started_at)) / 1000;
      this.el.session.textContent = `${this.session.name} ${clock(elapsed)}`;
    } else {
      this.el.session.textContent = 'none';
    }
  }
}
