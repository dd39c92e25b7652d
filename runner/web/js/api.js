// The server's API: state, binary buffers, save, and the pushed state after each save (server-sent events).
const token = new URLSearchParams(location.search).get('token');

export async function getState() {
  const r = await fetch('/api/state', { cache: 'no-store' });
  if (!r.ok) throw new Error(`GET /api/state: ${r.status}`);
  return r.json();
}

// Little-endian float32 rows, as the server writes them.
export async function getBuffer(desc) {
  const r = await fetch(desc.url);
  if (!r.ok) throw new Error(`GET ${desc.url}: ${r.status}`);
  return new Float32Array(await r.arrayBuffer());
}

export async function save(body) {
  const headers = { 'Content-Type': 'application/json' };
  if (token) headers['X-Cellmap-Token'] = token;
  const r = await fetch('/api/save', { method: 'POST', headers, body: JSON.stringify(body) });
  let json = {};
  try { json = await r.json(); } catch (e) { json = { error: `HTTP ${r.status}` }; }
  return { status: r.status, body: json };
}

export function onState(callback) {
  const es = new EventSource('/api/events');
  es.addEventListener('state', (e) => callback(JSON.parse(e.data)));
  return es;
}
