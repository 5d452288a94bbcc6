// The access token of DESIGN section 5. A server on a non-loopback address wants it with every request; it then
// serves this page itself with status 401, so the page knows to ask. The token comes from the ?token= of the URL
// the server prints, or from the dialog, and is kept in sessionStorage for this tab only. It goes out as a Bearer
// header with fetch and as ?token= on WebSocket, MJPEG and download URLs, which cannot carry headers.
const kStorageKey = 'stereomocap.token';

let token = '';

// Takes the token from the address bar (removing it there, so it is not copied around with the URL) or from
// the tab's storage.
export function initToken() {
  const url = new URL(window.location.href);
  const fromUrl = url.searchParams.get('token');
  if (fromUrl) {
    sessionStorage.setItem(kStorageKey, fromUrl);
    url.searchParams.delete('token');
    window.history.replaceState(null, '', url);
  }
  token = sessionStorage.getItem(kStorageKey) ?? '';
}

export const currentToken = () => token;

export function setToken(value) {
  token = value;
  if (value) sessionStorage.setItem(kStorageKey, value);
  else sessionStorage.removeItem(kStorageKey);
}

// A same-origin path or ws:// URL with the token added as a query parameter, when there is one.
export function withToken(url) {
  if (!token) return url;
  return `${url}${url.includes('?') ? '&' : '?'}token=${encodeURIComponent(token)}`;
}

export function authHeaders(extra = {}) {
  return token ? { ...extra, Authorization: `Bearer ${token}` } : { ...extra };
}

// True when the server answered this page with 401: it needs a token that the page load did not carry.
export function pageWasRefused() {
  const [navigation] = performance.getEntriesByType('navigation');
  return navigation?.responseStatus === 401;
}

// Shows the token dialog until the user submits a non-empty token; resolves with it.
export function askForToken(message = '') {
  const dialog = document.getElementById('token-dialog');
  const form = document.getElementById('token-form');
  const input = document.getElementById('token-input');
  const error = document.getElementById('token-error');
  error.textContent = message;
  error.hidden = !message;
  input.value = '';
  return new Promise((resolve) => {
    const onSubmit = (event) => {
      event.preventDefault();
      const value = input.value.trim();
      if (!value) return;
      form.removeEventListener('submit', onSubmit);
      dialog.close();
      resolve(value);
    };
    form.addEventListener('submit', onSubmit);
    // Escape would close the dialog and leave the page without access: keep it open.
    dialog.addEventListener('cancel', (event) => event.preventDefault(), { once: true });
    if (!dialog.open) dialog.showModal();
    input.focus();
  });
}
