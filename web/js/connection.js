// The WebSocket to /ws (proto/ws/README.md). Reconnects by itself with exponential backoff and jitter when the
// server goes away or restarts, and reports its state. Frame messages only replace `latest`: the animation loop
// draws the newest one, so a slow device skips frames instead of falling behind.
import { parseMessage } from './protocol.js';

const kFirstRetryMs = 500;
const kMaxRetryMs = 8000;

export class LiveConnection {
  // url: () => the ws:// URL (called per attempt, so a new token is used); handlers: hello, frame, session,
  // error (message objects), state(state, detail), failed() when an attempt closed before it opened.
  constructor(url, handlers) {
    this.url = url;
    this.handlers = handlers;
    this.socket = null;
    this.retries = 0;
    this.timer = 0;
    this.state = 'idle';
    this.latest = null;
    this.framesReceived = 0;
    this.lastFrameAt = 0;
  }

  start() {
    clearTimeout(this.timer);
    this.timer = 0;
    this.setState('connecting');
    const socket = new WebSocket(this.url());
    socket.binaryType = 'arraybuffer';
    let opened = false;
    socket.onopen = () => {
      opened = true;
      this.setState('open');
    };
    socket.onmessage = (event) => this.receive(event.data);
    // onerror always comes with onclose, which decides what to do.
    socket.onerror = () => {};
    socket.onclose = () => {
      if (this.socket !== socket) return;
      this.socket = null;
      if (!opened) this.handlers.failed?.();
      this.scheduleRetry();
    };
    this.socket = socket;
  }

  // Closes now and connects again at once (e.g. with a new token).
  restart() {
    const socket = this.socket;
    this.socket = null;
    socket?.close();
    this.retries = 0;
    this.start();
  }

  receive(data) {
    if (typeof data !== 'string') return;  // binary previews: this page watches MJPEG instead
    const message = parseMessage(data);
    if (!message) return;
    if (message.type === 'frame') {
      this.latest = message;
      this.framesReceived += 1;
      this.lastFrameAt = performance.now();
      this.handlers.frame?.(message);
    } else if (message.type === 'hello') {
      this.retries = 0;  // a server that says hello is back: the next outage starts the backoff anew
      this.handlers.hello?.(message);
    } else if (message.type === 'session') {
      this.handlers.session?.(message);
    } else if (message.type === 'error') {
      this.handlers.error?.(message);
    }
  }

  scheduleRetry() {
    const base = Math.min(kMaxRetryMs, kFirstRetryMs * 2 ** this.retries);
    const delay = Math.round(base * (0.8 + 0.4 * Math.random()));  // jitter: clients do not return in step
    this.retries += 1;
    this.setState('reconnecting', delay);
    this.timer = setTimeout(() => this.start(), delay);
  }

  setState(state, detail) {
    this.state = state;
    this.handlers.state?.(state, detail);
  }
}
