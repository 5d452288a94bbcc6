// Sessions (REST /api/v1/sessions): start one with a name, athlete and notes, stop it, list the past ones with
// their summaries (duration, distance, mean and max walking speed, steps and gait cycles), download each one's CSV and
// delete one after a confirmation. The list follows the WebSocket's session events, so sessions started or
// stopped elsewhere (curl, another tablet) show too.
import { ApiError, api } from './api.js';
import { withToken } from './auth.js';

const fixed = (value, digits) => (value == null ? '-' : Number(value).toFixed(digits));

function element(tag, props = {}, children = []) {
  const node = Object.assign(document.createElement(tag), props);
  node.append(...children);
  return node;
}

// "3 min 12 s" / "12.4 s"
export function formatDuration(seconds) {
  if (!(seconds >= 0)) return '-';
  if (seconds < 60) return `${seconds.toFixed(1)} s`;
  const minutes = Math.floor(seconds / 60);
  return `${minutes} min ${Math.round(seconds - minutes * 60)} s`;
}

// The walking speed (along the tracked path) is what a coach reads: the report's 5-frame speed swings
// +-0.3 m/s with every step, so its maximum overstates a steady walk. Sessions stored before the walking speed
// have none (0) and show the 5-frame values, labelled as such.
function speedText(s) {
  if (s.mean_walking_speed_mps > 0) {
    return `walking ${fixed(s.mean_walking_speed_mps, 2)} m/s, max ${fixed(s.max_walking_speed_mps, 2)}`;
  }
  return `5-frame speed ${fixed(s.mean_speed_mps, 2)} m/s, max ${fixed(s.max_speed_mps, 2)}`;
}

function summaryText(session) {
  const s = session.summary;
  if (!s) return session.state === 'active' ? 'recording…' : 'no summary';
  return `${formatDuration(s.duration_s)} · ${fixed(s.distance_m, 2)} m · ${speedText(s)} · ` +
    `${s.steps} steps, ${s.gait_cycles} cycles`;
}

// The 5-frame values on hover, for whoever compares with the report.
function summaryTitle(session) {
  const s = session.summary;
  if (!s) return '';
  return `report's 5-frame speed: mean ${fixed(s.mean_speed_mps, 2)} m/s, max ${fixed(s.max_speed_mps, 2)} m/s`;
}

export class Sessions {
  constructor({ form, name, athlete, notes, start, stop, error, list, confirm }) {
    Object.assign(this, { form, name, athlete, notes, start, stop, error, list, confirm });
    this.active = null;
    this.onActiveChange = () => {};
    form.addEventListener('submit', (event) => {
      event.preventDefault();
      this.startSession();
    });
    stop.addEventListener('click', () => this.stopSession());
  }

  showError(message) {
    this.error.textContent = message;
    this.error.hidden = !message;
  }

  setActive(session) {
    this.active = session;
    this.start.disabled = session != null;
    this.stop.disabled = session == null;
    this.onActiveChange(session);
  }

  async startSession() {
    this.showError('');
    const fields = { name: this.name.value.trim() || 'session' };
    if (this.athlete.value.trim()) fields.athlete = this.athlete.value.trim();
    if (this.notes.value.trim()) fields.notes = this.notes.value.trim();
    this.start.disabled = true;
    try {
      this.setActive(await api.startSession(fields));
      await this.refresh();
    } catch (error) {
      this.showError(error.message);
      this.start.disabled = this.active != null;
    }
  }

  async stopSession() {
    if (!this.active) return;
    this.showError('');
    try {
      await api.stopSession(this.active.id);
      this.setActive(null);
      await this.refresh();
    } catch (error) {
      this.showError(error.message);
    }
  }

  async deleteSession(session) {
    if (!(await this.confirmDelete(session))) return;
    try {
      await api.deleteSession(session.id);
      await this.refresh();
    } catch (error) {
      this.showError(error.message);
    }
  }

  // An in-page dialog rather than window.confirm, which would stop the 3D view and the charts.
  confirmDelete(session) {
    const { dialog, text } = this.confirm;
    text.textContent = `Delete session ${session.id} "${session.name}" and its frames? This cannot be undone.`;
    return new Promise((resolve) => {
      dialog.addEventListener('close', () => resolve(dialog.returnValue === 'ok'), { once: true });
      dialog.returnValue = '';
      dialog.showModal();
    });
  }

  // A session event from the WebSocket (started, stopped, deleted).
  onEvent(message) {
    if (message.event === 'started') this.setActive(message.session);
    else if (this.active && message.session.id === this.active.id) this.setActive(null);
    this.refresh();
  }

  async refresh() {
    try {
      const sessions = await api.sessions();
      this.render(sessions.reverse());  // newest first
    } catch (error) {
      if (error instanceof ApiError) this.showError(error.message);  // else the server is away: keep the list
    }
  }

  render(sessions) {
    this.list.replaceChildren(...sessions.map((session) => this.item(session)));
  }

  item(session) {
    const started = new Date(session.started_at);
    const title = element('div', { className: 'title' }, [
      element('b', { textContent: `${session.id} · ${session.name}`, title: session.notes || session.name }),
      element('span', { className: 'meta', textContent: session.state }),
    ]);
    const who = [session.athlete, started.toLocaleString()].filter(Boolean).join(' · ');
    const csv = element('a', { href: withToken(session.links.csv), textContent: 'Download CSV', download: '' });
    const remove = element('button', { type: 'button', textContent: 'Delete', disabled: session.state === 'active' });
    remove.addEventListener('click', () => this.deleteSession(session));
    const item = element('li', { className: session.state === 'active' ? 'active' : '' }, [
      title,
      element('div', { className: 'meta', textContent: who }),
      element('div', { className: 'meta summary', textContent: summaryText(session), title: summaryTitle(session) }),
      element('div', { className: 'actions' }, [csv, remove]),
    ]);
    item.dataset.id = session.id;
    return item;
  }
}
