// The REST client of the page (proto/openapi.yaml): JSON in and out, the token on every request, errors as
// ApiError carrying the server's {"error": {"code", "message"}} so the page can show the message as it is.
import { authHeaders } from './auth.js';

export class ApiError extends Error {
  constructor(status, code, message) {
    super(message);
    this.name = 'ApiError';
    this.status = status;
    this.code = code;
  }
}

const kPrefix = '/api/v1';
const kTimeoutMs = 8000;

let onUnauthorized = () => {};
// Called on any 401, e.g. when the server restarted with a new token.
export function setUnauthorizedHandler(handler) {
  onUnauthorized = handler;
}

async function errorOf(response) {
  try {
    const body = await response.json();
    if (body?.error?.message) return new ApiError(response.status, body.error.code, body.error.message);
  } catch {
    // not JSON: fall through to the status text
  }
  return new ApiError(response.status, 'http_error', `${response.status} ${response.statusText}`);
}

export async function request(method, path, body) {
  const init = { method, headers: authHeaders(), signal: AbortSignal.timeout(kTimeoutMs) };
  if (body !== undefined) {
    init.headers['Content-Type'] = 'application/json';
    init.body = JSON.stringify(body);
  }
  const response = await fetch(`${kPrefix}${path}`, init);
  if (response.status === 401) onUnauthorized();
  if (!response.ok) throw await errorOf(response);
  if (response.status === 204) return null;
  return response.json();
}

export const api = {
  health: () => request('GET', '/health'),
  status: () => request('GET', '/status'),
  config: () => request('GET', '/config'),
  patchConfig: (patch) => request('PATCH', '/config', patch),
  sessions: () => request('GET', '/sessions').then((body) => body.sessions),
  startSession: (fields) => request('POST', '/sessions', fields),
  stopSession: (id) => request('POST', `/sessions/${id}/stop`),
  deleteSession: (id) => request('DELETE', `/sessions/${id}`),
};
