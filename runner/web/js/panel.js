// The side panel: run status, referencing figures, the zone list and the selected zone's fields, the edit list.
import { KIND_COLORS, KINDS } from './zones.js';
import { LEVEL_COLORS, ROBOT_COLOR, SEED_COLOR, SPACE_COLORS, STANDPOINT_COLOR, UNSEEN_COLOR } from './layers.js';
import { TOOLS } from './tools.js';

const $ = (id) => document.getElementById(id);
const hex = (c) => '#' + c.toString(16).padStart(6, '0');
const esc = (s) => String(s).replace(/[&<>"]/g, (c) => ({ '&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;' }[c]));
const fmt = (v, d = 3) => (typeof v === 'number' ? v.toFixed(d) : v ?? '–');

export function showStatus(state, dirty) {
  const run = state.run || {};
  $('status').innerHTML = `<div><b>revision ${state.revision}</b> · ${dirty ? '<span class="bad">unsaved changes</span>' : 'saved'}</div>
    <div class="${run.ok ? 'ok' : 'bad'}">last run ${run.ok ? 'ok' : 'failed'}: ${fmt(run.ms, 0)} ms, ${run.cached ?? 0} of ${run.nodes ?? 0} nodes from the cache</div>
    <div>${Object.values(state.files || {}).map((f) => esc(f.file)).join(' · ')}</div>
    <div>map ${state.map_points ?? 0} points (${state.buffers?.map?.count ?? 0} shown) · ${state.buffers?.voxels?.total ?? 0} voxels (${state.buffers?.voxels?.count ?? 0} not enclosed) · leaf ${state.leaf} m</div>`;
}

// The coverage of the robot's reach (state.coverage, from the node that declares the unseen share): the share and
// the counts, "cell done" under the node's limit, else how many places to stand the view shows. Hidden when the
// graph measures none.
export function showCoverage(cov, standpoints = 0) {
  const el = $('coverage');
  el.hidden = !cov;
  if (!cov) return;
  const pct = (v) => (typeof v === 'number' ? (v * 100).toFixed(1) + '%' : '–');
  const done = cov.done
    ? `<div class="done" id="coverage-state">cell done: under ${pct(cov.done_below)} unseen</div>`
    : `<div class="todo" id="coverage-state">not done: ${standpoints ? `stand where the ${standpoints === 1 ? 'yellow arrow is' : `${standpoints} yellow arrows are`} and look their way` : 'walk on'} (done under ${pct(cov.done_below)})</div>`;
  $('coverage-figures').innerHTML = `<div class="row"><label>unseen</label><span id="coverage-share">${pct(cov.share)}</span>&nbsp;of the surface within reach</div>
    <div class="row"><label>cells</label><span id="coverage-counts">${cov.unseen ?? '–'} unseen of ${cov.reachable ?? '–'}</span></div>${done}`;
}

// What `cellmap live` says of the walk (state.live): frames received and integrated, scheduled passes, whether the
// walk ended, where the range bias comes from, the schedule's period. Hidden without it (`cellmap serve`).
export function showLive(live) {
  const el = $('live');
  el.hidden = !live;
  if (!live) return;
  const parts = [`${live.frames ?? 0} frames`, `${live.integrated ?? 0} integrated`, `${live.passes ?? 0} passes`,
    `range calibration: ${live.range_calibration ?? '–'}`, `every ${fmt(live.period_s, 1)} s`];
  el.innerHTML = `<b>${live.ended ? 'walk ended' : 'live'}</b> · ${esc(parts.join(' · '))}`;
}

// A figure in its unit, as the node declared it: "4.3 mm", "0.34°" (a unit that is a sign follows without a space).
const figureText = (f) =>
  (typeof f.value === 'number' ? f.value.toFixed(f.decimals) : '–') + (f.unit ? (/^\w/.test(f.unit) ? ' ' : '') + f.unit : '');

// The doubts (standard deviations of the referencing) as the robot's label shows them: "1.2 mm, 0.34°"; '' for none.
export const doubtText = (figures = []) =>
  figures.some((f) => f.limit !== undefined && typeof f.value === 'number')
    ? figures.filter((f) => f.limit !== undefined).map(figureText).join(', ') : '';

// The figures the graph's nodes declare for a person to read (figures of one label share a row), and, when a
// doubt is above its limit, the banner that says so.
export function showFigures(figures = []) {
  const rows = new Map();
  for (const f of figures) rows.set(f.label, [...(rows.get(f.label) || []), figureText(f)]);
  $('figures').innerHTML = figures.length
    ? [...rows].map(([label, texts]) => `<div class="row"><label>${esc(label)}</label>${texts.join(', ')}</div>`).join('')
    : 'no referencing figures in this graph';
  if (!figures.some((f) => f.limit !== undefined && f.value > f.limit)) return null;
  return `Referencing is uncertain (σ ${doubtText(figures)}): check the robot against the map, move the seed and save.`;
}

export function zoneList(zones, selected, onSelect) {
  const el = $('zone-list');
  el.innerHTML = '';
  for (const z of zones) {
    const d = document.createElement('div');
    d.className = 'zone-item' + (z.name === selected ? ' selected' : '');
    d.dataset.zone = z.name;
    d.innerHTML = `<span class="swatch" style="background:${hex(KIND_COLORS[z.kind] ?? 0x999999)}"></span>${esc(z.name)} <small>${esc(z.shape)} · ${esc(z.kind)}</small>`;
    d.onclick = () => onSelect(z.name);
    el.appendChild(d);
  }
}

function numberRow(label, id, value, step = 0.05) {
  return `<div class="row"><label>${label}</label><input id="${id}" type="number" step="${step}" value="${value ?? ''}"></div>`;
}

// "x y; x y; ..." as [[x, y], ...]; null unless every vertex is two numbers and there are at least three.
// Convexity is the zones reader's to check: a concave polygon is refused at save with its line.
export function parsePolygon(text) {
  const poly = text.split(';').map((v) => v.trim()).filter(Boolean).map((v) => v.split(/[\s,]+/).map(Number));
  return poly.length >= 3 && poly.every((v) => v.length === 2 && v.every(Number.isFinite)) ? poly : null;
}

// The selected zone's fields; onChange(mutate) applies one change to the zone and records it for undo; refuse(text)
// says why a value was not taken.
export function zoneForm(zone, onChange, onDelete, refuse = () => {}) {
  const el = $('zone-form');
  if (!zone) { el.innerHTML = '<small>Select a zone (click it or its name). Gizmo: W move · E rotate · S resize.</small>'; return; }
  const p = zone.position || [0, 0, 0];
  let html = `<div class="row"><label>name</label><input id="zone-name" type="text" value="${esc(zone.name)}"></div>
    <div class="row"><label>kind</label><select id="zone-kind">${KINDS.map((k) => `<option${k === zone.kind ? ' selected' : ''}>${k}</option>`).join('')}</select></div>`;
  if (zone.kind === 'reduced_speed') html += numberRow('speed m/s', 'zone-speed', zone.speed_limit ?? 0.25, 0.05);
  if (zone.shape !== 'half_space') html += ['x', 'y', 'z'].map((a, i) => numberRow('position ' + a, 'zone-p' + a, p[i])).join('');
  if (zone.shape === 'box') html += ['x', 'y', 'z'].map((a, i) => numberRow('size ' + a, 'zone-s' + a, zone.size[i])).join('');
  if (zone.shape === 'cylinder' || zone.shape === 'sphere') html += numberRow('radius', 'zone-radius', zone.radius);
  if (zone.shape === 'cylinder') html += numberRow('height', 'zone-height', zone.height);
  if (zone.shape === 'prism') {
    const poly = (zone.polygon || []).map((v) => v.join(' ')).join('; ');
    html += `<div class="row"><label title="convex, x y per vertex in the zone's frame, ; between vertices">polygon</label><input id="zone-polygon" type="text" value="${esc(poly)}"></div>` +
      numberRow('z min', 'zone-zmin', zone.z_min) + numberRow('z max', 'zone-zmax', zone.z_max);
  }
  if (zone.shape === 'half_space') html += numberRow('offset', 'zone-offset', zone.offset);
  html += '<div class="row"><button id="zone-delete">Delete zone</button></div>';
  el.innerHTML = html;
  const bind = (id, apply) => { const i = $(id); if (i) i.onchange = () => onChange((z) => apply(z, i)); };
  const num = (i) => Number(i.value);
  // A size, radius, height or speed must be a number above 0: anything else is refused and the field shows the
  // zone's value again (the zones reader would refuse it at save; clamping it would save another zone than typed).
  const positive = (id, apply) => {
    const i = $(id);
    if (!i) return;
    i.onchange = () => {
      const v = num(i);
      if (i.value.trim() !== '' && Number.isFinite(v) && v > 0) return onChange((z) => apply(z, v));
      refuse(`${i.closest('.row').querySelector('label').textContent} must be a number above 0 (not ${i.value || 'empty'}): kept ${i.defaultValue}`);
      i.value = i.defaultValue;
    };
  };
  bind('zone-name', (z, i) => { z.name = i.value.trim() || z.name; });
  bind('zone-kind', (z, i) => { z.kind = i.value; if (z.kind !== 'reduced_speed') delete z.speed_limit; else z.speed_limit ??= 0.25; });
  positive('zone-speed', (z, v) => { z.speed_limit = v; });
  ['x', 'y', 'z'].forEach((a, k) => {
    bind('zone-p' + a, (z, i) => { z.position = [...(z.position || [0, 0, 0])]; z.position[k] = num(i); });
    positive('zone-s' + a, (z, v) => { z.size[k] = v; });
  });
  positive('zone-radius', (z, v) => { z.radius = v; });
  positive('zone-height', (z, v) => { z.height = v; });
  bind('zone-polygon', (z, i) => {
    const poly = parsePolygon(i.value);
    if (poly) z.polygon = poly;
    else i.value = (z.polygon || []).map((v) => v.join(' ')).join('; ');  // not 3+ vertices of two numbers: kept
  });
  bind('zone-zmin', (z, i) => { z.z_min = num(i); });
  bind('zone-zmax', (z, i) => { z.z_max = num(i); });
  bind('zone-offset', (z, i) => { z.offset = num(i); });
  $('zone-delete').onclick = onDelete;
}

export function editList(edits, onDelete) {
  const el = $('edit-list');
  el.innerHTML = edits.length ? '' : '<small>none</small>';
  edits.forEach((e, i) => {
    const d = document.createElement('div');
    d.className = 'edit-item';
    const where = e.at ? e.at.join(' ') : e.min ? `${e.min.join(' ')} → ${e.max.join(' ')}` : `${e.from} → ${e.to}`;
    d.innerHTML = `<span>${esc(e.op)} ${esc(where)}</span><button title="Delete this edit">✕</button>`;
    d.querySelector('button').onclick = () => onDelete(i);
    el.appendChild(d);
  });
}

// What the map on screen holds: the voxel levels it has, the layers of a ray-cast map only when it is one.
export function legend(state, layers) {
  const row = (c, text) => `<div class="row"><span class="swatch" style="background:${hex(c)}"></span>${text}</div>`;
  const levels = [...(layers.levels ?? [0])].sort();
  $('legend').innerHTML = '<h3>Legend</h3>' +
    levels.map((i) => row(LEVEL_COLORS[i], i ? 'padding level ' + i : 'occupied voxel')).join('') +
    KINDS.map((k) => row(KIND_COLORS[k], k)).join('') +
    (state.buffers?.robot || state.buffers?.robot_mesh ? row(ROBOT_COLOR, `robot, registered (${state.buffers.robot_mesh ? 'its surface' : 'its points'}; faint where hidden)`) : '') +
    (state.seed_in_base ? row(SEED_COLOR, 'seed hologram') : '') +
    (state.buffers?.unseen ? row(UNSEEN_COLOR, 'unseen surface within reach') : '') +
    (state.buffers?.standpoints ? row(STANDPOINT_COLOR, 'where to stand, and the way to look') : '') +
    Object.entries(SPACE_COLORS).filter(([k]) => state.buffers?.[k]).map(([k, c]) => row(c, `${k} space (ray-cast map)`)).join('') +
    `<small>Keys: ${TOOLS.map((t) => `${t.key.toUpperCase()} ${t.legend}`).join(' · ')} · Space home · P ortho · ` +
    'Ctrl-Z / Ctrl-Shift-Z · Ctrl-S save</small>';
}

export function banner(text, error) {
  const b = $('banner');
  b.hidden = !text;
  b.textContent = text || '';
  b.className = error ? 'error' : '';
}
