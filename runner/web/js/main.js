// The cell editor: loads the served state, shows it, keeps the editable model (edits, zones, seed) with undo,
// and saves it back. window.cellmap is the page's handle for the browser tests and the benchmark.
import * as THREE from 'three';
import * as api from './api.js';
import { View } from './view.js';
import { Layers } from './layers.js';
import { ZoneLayer } from './zones.js';
import { Overlay } from './overlay.js';
import { Tools, TOOLS } from './tools.js';
import { History } from './history.js';
import * as panel from './panel.js';
import { setupAR } from './ar.js';
import { plyBytes, pointsInside } from './export.js';

const $ = (id) => document.getElementById(id);
const same = (a, b) => JSON.stringify(a) === JSON.stringify(b);
const r6 = (v) => Math.round(v * 1e6) / 1e6;
const SPACE = ['free', 'unknown'];  // layers of a ray-cast map, off by default

class App {
  constructor() {
    this.view = new View($('viewport'));
    this.layers = new Layers(this.view.cell, (obj) => this.view.setStill(obj));
    this.zones = new ZoneLayer(this.view.cell);
    this.overlay = new Overlay(this.view.cell);
    this.history = new History();
    this.tools = new Tools(this);
    this.versions = {};
    this.selected = null;
    this.state = null;
    this.baseline = null;  // the files as last loaded: only what differs from them is sent
    this.model = null;
    this.seedProxy = new THREE.Object3D();
    this.seedProxy.userData.isSeed = true;
    this.view.cell.add(this.seedProxy);
    this.timings = [];
    this.clip = null;
    this.view.onMoving = (on) => this.layers.setMoving(on);
    this.view.onCamera = (cam) => { this.tools.gizmo.camera = cam; };
    this.labelRobot();
  }

  // Labels at the robot's top: the registered pose with the referencing's doubt (σ of position and rotation,
  // amber when a banner says it is uncertain), and the seed.
  labelRobot() {
    // The robot's above its top, the seed's below its base: apart even when the seed is close.
    const at = (m, up) => {
      const b = this.layers.robotBox;
      if (!b || !$('show-robot').checked) return null;
      const p = new THREE.Vector3((b.min.x + b.max.x) / 2, (b.min.y + b.max.y) / 2, up ? b.max.z : b.min.z);
      return m ? p.applyMatrix4(m) : p;
    };
    this.robotLabel = document.createElement('div');
    this.seedLabel = document.createElement('div');
    this.view.addLabel(this.robotLabel, () => at(null, true));
    this.view.addLabel(this.seedLabel, () => (this.state?.seed_in_base ? at(this.layers.hologram.matrix, false) : null));
    this.seedLabel.textContent = 'seed';
  }

  leaf() { return this.state?.leaf ?? 0.05; }
  planeZ() { return Number($('plane-z').value) || 0; }
  boxHeight() { return Math.max(0.01, Number($('box-height').value) || 0.2); }
  dirty() { return !!this.model && (!same(this.model.edits, this.baseline.edits) || !same(this.model.zones, this.baseline.zones) || !same(this.model.seed, this.baseline.seed)); }

  // keepHistory: after this page's own save, undo still goes back across it.
  async load(state, keepHistory = false) {
    const t0 = performance.now();
    const prev = this.state, drawn = this.model, versions = { ...this.versions };
    this.state = state;
    const bufs = state.buffers || {};
    for (const name of SPACE) $('show-' + name).parentElement.hidden = !bufs[name];
    $('show-unseen').parentElement.hidden = !bufs.unseen && !bufs.standpoints;
    await this.fetchBuffers();
    // A newer state came in while the buffers came (cellmap live sends several a second): its own load draws the
    // panels, and this one must not draw its older figures over them.
    if (this.state !== state) return this.lastSave;
    const fetched = Object.keys(this.versions).filter((n) => this.versions[n] !== versions[n]);
    if (state.seed_in_base) this.layers.setHologram(new THREE.Matrix4().fromArray(state.seed_in_base));
    // The map's z is gravity's up (the pipelines' z-up map): seen from the base, the registered turn's third column.
    if (state.register?.map_to_base)
      this.view.setUp(new THREE.Vector3().setFromMatrixColumn(new THREE.Matrix4().fromArray(state.register.map_to_base), 2));
    const f = state.files || {};
    this.baseline = {
      edits: f.edits?.doc ?? null,
      zones: f.zones?.doc ?? null,
    };
    // The seed as the graph's seed reader read it (whatever form its file has); written back only once moved.
    this.baseline.seed = state.seed && f.seed ? { position: state.seed.position.map(r6), orientation: state.seed.orientation.map(r6) } : null;
    this.model = { edits: structuredClone(this.baseline.edits), zones: structuredClone(this.baseline.zones), seed: structuredClone(this.baseline.seed) };
    if (this.model.edits && !this.model.edits.edits) this.model.edits.edits = [];
    if (this.model.zones && !this.model.zones.zones) this.model.zones.zones = [];
    if (keepHistory) this.history.push(this.model);
    else this.history.reset(this.model);
    // When only voxels changed (a voxel edit saved: the zones, edits and seed on screen are what the files now
    // hold), the next frame redraws only the screen around the changed voxels.
    this.region = prev && drawn && fetched.length === 1 && fetched[0] === 'voxels' && this.layers.changed &&
      same(drawn.edits, this.model.edits) && same(drawn.zones, this.model.zones) && same(prev.seed_in_base, state.seed_in_base) &&
      same(prev.register?.map_to_base, state.register?.map_to_base) ? this.layers.changed : null;
    const doubt = panel.showFigures(state.figures);
    panel.banner(state.run && !state.run.ok ? 'The last run failed: ' + state.run.error : doubt, state.run && !state.run.ok);
    const sigma = panel.doubtText(state.figures);
    this.robotLabel.textContent = 'robot, registered' + (sigma ? ` · σ ${sigma}` : '');
    this.robotLabel.classList.add(doubt ? 'doubt' : 'robot');
    this.robotLabel.classList.remove(doubt ? 'robot' : 'doubt');
    this.seedLabel.classList.add('seed');
    // The newest state's: a load that a newer state overtook while fetching (cellmap live pushes several a
    // second) must not put older figures back over the newer ones.
    panel.showCoverage(this.state.coverage, this.state.buffers?.standpoints?.count ?? 0);
    panel.showLive(this.state.live);
    $('color-mode').querySelector('[value=source]').disabled = !bufs.map_colors;
    panel.legend(state, this.layers);
    this.refresh();
    this.timings.push({ revision: state.revision, ms: performance.now() - t0 });
  }

  // The buffers whose version is new; free and unknown space only while shown (a save changes them each time,
  // and most saves are made with them hidden).
  async fetchBuffers() {
    const state = this.state, bufs = state.buffers || {};
    this.inflight ??= {};
    await Promise.all(Object.entries(bufs).filter(([name, b]) => this.versions[name] !== b.version && name !== 'map_colors' &&
      this.inflight[name] !== b.version && (!SPACE.includes(name) || $('show-' + name).checked)).map(async ([name, b]) => {
      this.inflight[name] = b.version;  // a state that follows soon (cellmap live's marks, five a second) fetches it once
      const [data, colors] = await Promise.all([api.getBuffer(b), name === 'map' && bufs.map_colors ? api.getBuffer(bufs.map_colors) : null]);
      if (this.inflight[name] === b.version) delete this.inflight[name];
      // Dropped only when this buffer changed again meanwhile: a newer state that changed others still shows it.
      if (this.state.buffers?.[name]?.version !== b.version) return;
      if (name === 'map') this.layers.setMap(data, colors);
      if (name === 'voxels') this.layers.setVoxels(data, this.leaf());
      if (name === 'marks') this.layers.setMarks(data, this.leaf());
      if (name === 'robot') this.layers.setRobot(data, state.seed_in_base);
      if (name === 'robot_mesh') this.layers.setRobotMesh(data, state.seed_in_base);
      if (SPACE.includes(name)) this.layers.setSpace(name, data, this.leaf());
      if (name === 'unseen') this.layers.setUnseen(data);
      if (name === 'standpoints') this.layers.setStandpoints(data);
      this.versions[name] = b.version;
    }));
  }

  zoneList() { return this.model?.zones?.zones ?? []; }
  zone(name) { return this.zoneList().find((z) => z.name === name); }

  refresh() {
    if (!this.model) return;
    this.zones.build(this.zoneList(), this.selected);
    this.overlay.showEdits(this.model.edits?.edits ?? [], this.leaf());
    panel.showStatus(this.state, this.dirty());
    panel.zoneList(this.zoneList(), this.selected, (n) => this.selectZone(n));
    panel.zoneForm(this.zone(this.selected), (mutate) => {
      const z = this.zone(this.selected);
      mutate(z);
      this.selected = z.name;  // a rename keeps the zone selected
      this.commit();
    }, () => this.deleteZone(), (text) => this.hint(text));
    panel.editList(this.model.edits?.edits ?? [], (i) => { this.model.edits.edits.splice(i, 1); this.commit(); });
    const obj = this.selected && this.zones.objects.get(this.selected);
    if (!this.tools.current.gizmo) {
      if (obj && this.zone(this.selected).shape !== 'half_space') this.tools.gizmo.attach(obj);
      else this.tools.gizmo.detach();
    }
    $('undo').disabled = !this.history.canUndo();
    $('redo').disabled = !this.history.canRedo();
    for (const [id, layer] of [['show-map', this.layers.map], ['show-voxels', this.layers.voxels], ['show-voxels', this.layers.marks], ['show-zones', this.zones.group]])
      if (layer) layer.visible = $(id).checked;
    this.layers.showRobot($('show-robot').checked);
    this.layers.showCoverage($('show-unseen').checked);
    for (const name of SPACE) if (this.layers.space[name]) this.layers.space[name].visible = $('show-' + name).checked;
    this.layers.showPadding($('show-padding').checked);
    this.view.requestRender(this.region);
    this.region = null;
  }

  commit() { this.history.push(this.model); this.refresh(); }

  addEdit(e) {
    if (!this.model.edits) return this.hint('This graph reads no edits file.');
    this.model.edits.edits.push(e);
    this.commit();
  }

  selectZone(name) {
    this.selected = name || null;
    if (this.tools.current.gizmo) this.tools.setTool('orbit');  // the zone takes the gizmo
    this.refresh();
  }

  addZone(shape) {
    if (!this.model.zones) return this.hint('This graph reads no zone file.');
    const t = this.view.controls.target, leaf = this.leaf();
    const at = [t.x, t.y, Math.max(t.z, 0.3)].map((v) => r6(Math.round(v / leaf) * leaf));
    let i = 1;
    while (this.zone(`zone_${i}`)) ++i;
    const z = { name: `zone_${i}`, kind: 'keep_out', shape };
    if (shape === 'half_space') Object.assign(z, { normal: [0, 0, 1], offset: 0 });
    else z.position = at;
    if (shape === 'box') z.size = [0.3, 0.3, 0.3];
    if (shape === 'cylinder') Object.assign(z, { radius: 0.2, height: 0.5 });
    if (shape === 'sphere') z.radius = 0.2;
    if (shape === 'prism') Object.assign(z, { polygon: [[-0.2, -0.2], [0.2, -0.2], [0.2, 0.2], [-0.2, 0.2]], z_min: -0.2, z_max: 0.2 });
    this.model.zones.zones.push(z);
    this.selected = z.name;
    this.commit();
  }

  deleteZone() {
    this.model.zones.zones = this.zoneList().filter((z) => z.name !== this.selected);
    this.selected = null;
    this.commit();
  }

  attachSeed() {
    if (!this.state?.seed_in_base || !this.state.files?.seed) { this.hint('This graph reads no seed file.'); return; }
    const m = this.layers.hologram.matrix;
    m.decompose(this.seedProxy.position, this.seedProxy.quaternion, this.seedProxy.scale);
    this.tools.gizmo.attach(this.seedProxy);
    this.tools.gizmo.setMode('translate');
  }

  // Live while the gizmo drags: the zone object or the hologram follows; the model records it.
  gizmoMoved() {
    const obj = this.tools.gizmo.object;
    if (!obj) return;
    if (obj.userData.isSeed) {
      obj.updateMatrix();
      this.layers.setHologram(obj.matrix);
      // The seed file holds base -> map: S = (map -> base)^-1 * H, with H the hologram's pose in the base frame.
      const R = new THREE.Matrix4().fromArray(this.state.register.map_to_base);
      const S = R.invert().multiply(obj.matrix);
      const p = new THREE.Vector3(), q = new THREE.Quaternion(), s = new THREE.Vector3();
      S.decompose(p, q, s);
      this.model.seed = { position: p.toArray().map(r6), orientation: [q.x, q.y, q.z, q.w].map(r6) };
      return;
    }
    const z = this.zone(obj.userData.zone);
    if (!z) return;
    z.position = obj.position.toArray().map(r6);
    if (this.tools.gizmo.mode === 'rotate') { z.orientation = [obj.quaternion.x, obj.quaternion.y, obj.quaternion.z, obj.quaternion.w].map(r6); delete z.rpy; }
  }

  gizmoDone() {
    const obj = this.tools.gizmo.object;
    if (obj && !obj.userData.isSeed) {
      const z = this.zone(obj.userData.zone), s = obj.scale;
      if (z && this.tools.gizmo.mode === 'scale') {
        if (z.shape === 'box') z.size = z.size.map((v, i) => r6(Math.max(0.01, v * s.getComponent(i))));
        if (z.shape === 'sphere') z.radius = r6(z.radius * Math.max(s.x, s.y, s.z));
        if (z.shape === 'cylinder') { z.radius = r6(z.radius * Math.max(s.x, s.y)); z.height = r6(z.height * s.z); }
        if (z.shape === 'prism') {  // the polygon about the zone's origin, the height range along its z
          z.polygon = z.polygon.map(([x, y]) => [r6(x * s.x), r6(y * s.y)]);
          z.z_min = r6(z.z_min * s.z);
          z.z_max = r6(z.z_max * s.z);
        }
        obj.scale.set(1, 1, 1);
      }
    }
    this.commit();
  }

  undo() { const m = this.history.undo(); if (m) { this.model = m; this.afterHistory(); } }
  redo() { const m = this.history.redo(); if (m) { this.model = m; this.afterHistory(); } }
  afterHistory() {
    if (this.selected && !this.zone(this.selected)) this.selected = null;
    if (this.model.seed && this.state.register) this.layers.setHologram(this.seedMatrix(this.model.seed));
    if (this.tools.current.gizmo) this.tools.current.activate(this.tools);  // the gizmo to the model's place
    this.refresh();
  }
  seedMatrix(seed) {
    const S = new THREE.Matrix4().compose(new THREE.Vector3(...seed.position), new THREE.Quaternion(...seed.orientation), new THREE.Vector3(1, 1, 1));
    return new THREE.Matrix4().fromArray(this.state.register.map_to_base).multiply(S);
  }

  async save() {
    if (this.saving) return this.lastSave;
    const body = { revision: this.state.revision };
    if (this.model.edits && !same(this.model.edits, this.baseline.edits)) body.edits = this.model.edits;
    if (this.model.zones && !same(this.model.zones, this.baseline.zones)) body.zones = this.model.zones;
    if (this.model.seed && !same(this.model.seed, this.baseline.seed)) body.seed = this.model.seed;
    const t0 = performance.now();
    this.saving = true;
    $('save').disabled = true;
    panel.banner('Saving and running the graph…');
    let r;
    try {
      r = await api.save(body);
    } catch (e) {  // no answer at all: the server is gone or the network is
      r = { status: 0, body: { error: `the server did not answer (${e.message}). Is cellmap serve still running? Your changes are still here.` } };
    } finally {
      this.saving = false;
      $('save').disabled = false;
    }
    this.lastSave = { status: r.status, error: r.body.error, revision: r.body.revision };
    if (r.status === 200) {
      await this.load(r.body, true);
      this.lastSave.ms = performance.now() - t0;
      panel.banner(null);
      const doubt = panel.showFigures(r.body.figures);
      if (doubt) panel.banner(doubt);
    } else if (r.status === 409) {
      panel.banner('The cell was saved from elsewhere since this page loaded it: reloading. ' + (r.body.error || ''), true);
      setTimeout(() => location.reload(), 1500);
    } else {
      panel.banner(r.status ? `Not saved (${r.status}): ${r.body.error}` : `Not saved: ${r.body.error}`, true);
    }
    // A state pushed while the save ran is this save's own (its reply brought it) unless it is newer.
    const pushed = this.pushedDuringSave;
    this.pushedDuringSave = null;
    if (pushed) this.pushed(pushed);
    return this.lastSave;
  }

  // A state another save (this page's or another's) pushed over /api/events.
  pushed(s) {
    if (this.saving) { this.pushedDuringSave = s; return; }
    if (s.revision <= this.state.revision) return;
    if (this.dirty()) panel.banner('The cell was saved from another page; saving here will be refused. Reload to see it.', true);
    else this.load(s);
  }

  // The clip box ({min, max} in the base frame, or null): the map, the voxels and free and unknown space are drawn
  // only inside it; the panel offers it as a fill_box or clear_box edit.
  setClip(box) {
    this.clip = box;
    const planes = box && [0, 1, 2].flatMap((k) => {
      const n = new THREE.Vector3().setComponent(k, 1);
      return [new THREE.Plane(n.clone(), -box.min[k]), new THREE.Plane(n.clone().negate(), box.max[k])];
    });
    this.view.renderer.localClippingEnabled = !!box;
    this.layers.setClip(planes || null);
    this.overlay.showClip(box);
    $('clip').hidden = !box;
    if (box) $('clip-box').textContent = `${box.min.join(' ')} → ${box.max.join(' ')}`;
    // Kept in the page's address (?clip=min x,y,z,max x,y,z), so that a reload or a bookmark keeps it.
    const url = new URL(location.href);
    if (box) url.searchParams.set('clip', [...box.min, ...box.max].join(','));
    else url.searchParams.delete('clip');
    history.replaceState(history.state, '', url);
    this.view.stillChanged();
  }

  // The clip box the address names, if it is six numbers with each min below its max.
  clipFromAddress() {
    const text = new URLSearchParams(location.search).get('clip');
    if (!text) return;
    const v = text.split(',').map(Number);
    if (v.length !== 6 || !v.every(Number.isFinite) || ![0, 1, 2].every((k) => v[k] < v[k + 3]))
      return this.hint(`The clip box in the address (clip=${text}) is not min x,y,z,max x,y,z: not applied.`);
    this.setClip({ min: v.slice(0, 3), max: v.slice(3) });
  }

  // The map's points shown inside the clip box (the map as sent: at most --max-map-points of it), as a binary PLY.
  exportClip() {
    if (!this.clip || !this.layers.map) return;
    const pts = pointsInside(this.layers.map.geometry.attributes.position.array, this.clip);
    const n = pts.length / 3, rev = this.state?.revision ?? 0;
    const bytes = plyBytes(pts, `cellmap editor, revision ${rev}: the map's points shown inside the clip box ` +
      `${this.clip.min.join(' ')} to ${this.clip.max.join(' ')}, in the frame ${this.state?.frame ?? 'map'}`);
    const url = URL.createObjectURL(new Blob([bytes], { type: 'application/octet-stream' }));
    download(url, `cellmap-clip-revision-${rev}.ply`);
    setTimeout(() => URL.revokeObjectURL(url), 10000);
    this.hint(`${n} points inside the clip box exported` + (this.state?.map_points > this.layers.map.geometry.attributes.position.count
      ? ' (of the map as shown: raise --max-map-points for all of it)' : ''));
  }
  clipEdit(op) { if (this.clip) this.addEdit({ op, min: [...this.clip.min], max: [...this.clip.max] }); }

  // Map, voxels and robot (the cell), fitted in view.
  home() {
    const box = new THREE.Box3();
    for (const o of [this.layers.voxels, this.layers.robot]) if (o?.geometry.boundingSphere) box.union(new THREE.Box3().setFromCenterAndSize(
      o.geometry.boundingSphere.center, new THREE.Vector3().setScalar(o.geometry.boundingSphere.radius * 2)));
    if (box.isEmpty() && this.layers.map) box.setFromObject(this.layers.map);
    if (!box.isEmpty()) this.view.fit(box.getBoundingSphere(new THREE.Sphere()));
  }

  // The view as a PNG file, drawn whole first.
  screenshot() {
    this.view.render();
    download(this.view.renderer.domElement.toDataURL('image/png'), `cellmap-revision-${this.state?.revision ?? 0}.png`);
  }

  hint(text) { this.readout(text); }
  readout(text) {
    let el = $('readout');
    if (!el) { el = document.createElement('div'); el.id = 'readout'; document.body.appendChild(el); }
    el.textContent = text || '';
    el.hidden = !text;
  }
}

function download(href, name) {
  const a = document.createElement('a');
  a.download = name;
  a.href = href;
  a.click();
}

function wire(app) {
  const setTool = (name) => {
    app.tools.setTool(name);
    for (const b of document.querySelectorAll('#tools button')) b.classList.toggle('active', b.dataset.tool === name);
  };
  // The toolbar and the keys from the one table of tools.
  for (const t of TOOLS) {
    const b = document.createElement('button');
    b.dataset.tool = t.name;
    b.textContent = t.label;
    b.title = `${t.title} (${t.key.toUpperCase()})`;
    b.onclick = () => setTool(t.name);
    $('tools').appendChild(b);
  }
  const keys = Object.fromEntries(TOOLS.map((t) => [t.key, t.name]));
  setTool('orbit');
  for (const v of ['top', 'front', 'side']) $('view-' + v).onclick = () => app.view.setView(v);
  $('view-home').onclick = () => app.home();
  const ortho = (on) => { app.view.setOrtho(on); $('view-ortho').classList.toggle('active', on); };
  $('view-ortho').onclick = () => ortho(!app.view.camera.isOrthographicCamera);
  $('screenshot').onclick = () => app.screenshot();
  $('point-size').oninput = () => app.layers.setPointScale(Number($('point-size').value));
  $('color-mode').onchange = () => app.layers.setColorMode($('color-mode').value);
  $('clip-fill').onclick = () => app.clipEdit('fill_box');
  $('clip-clear').onclick = () => app.clipEdit('clear_box');
  $('clip-off').onclick = () => { app.setClip(null); app.refresh(); };
  $('clip-export').onclick = () => app.exportClip();
  $('undo').onclick = () => app.undo();
  $('redo').onclick = () => app.redo();
  $('save').onclick = () => app.save();
  $('zone-add').onclick = () => app.addZone($('zone-shape').value);
  // View settings may come in the URL (?padding=0&zones=0), e.g. for a lighter page on a slow machine.
  const q = new URLSearchParams(location.search);
  for (const k of ['map', 'voxels', 'padding', 'zones', 'robot', 'unseen']) if (q.get(k) === '0') $('show-' + k).checked = false;
  for (const k of SPACE) if (q.get(k) === '1') $('show-' + k).checked = true;
  for (const id of ['show-map', 'show-voxels', 'show-padding', 'show-zones', 'show-robot', 'show-unseen']) $(id).onchange = () => app.refresh();
  for (const k of SPACE) $('show-' + k).onchange = async () => { await app.fetchBuffers(); app.refresh(); };
  window.addEventListener('keydown', (e) => {
    // Typing in a field is not a shortcut; a layer checkbox or a button keeps the focus but takes no letters.
    if (e.target.matches('input:not([type=checkbox]):not([type=range]), select, textarea')) return;
    const k = e.key.toLowerCase();
    if ((e.ctrlKey || e.metaKey) && k === 'z') { e.preventDefault(); e.shiftKey ? app.redo() : app.undo(); return; }
    if ((e.ctrlKey || e.metaKey) && k === 'y') { e.preventDefault(); app.redo(); return; }
    if ((e.ctrlKey || e.metaKey) && k === 's') { e.preventDefault(); app.save(); return; }
    if (e.ctrlKey || e.metaKey || e.altKey) return;
    if (app.tools.gizmo.object && { w: 1, e: 1, s: 1 }[k]) {
      app.tools.gizmo.setMode({ w: 'translate', e: 'rotate', s: 'scale' }[k]);
      return;
    }
    if (k === ' ') { e.preventDefault(); app.home(); return; }
    if (k === 'p') { ortho(!app.view.camera.isOrthographicCamera); return; }
    if (keys[k]) setTool(keys[k]);
  });
}

const app = new App();
window.cellmap = { app, ready: false, project: (x, y, z) => app.view.project(x, y, z) };
wire(app);
try {
  await app.load(await api.getState());
  app.clipFromAddress();
  app.tools.gizmo.setTranslationSnap(app.leaf());
  app.tools.gizmo.setRotationSnap(THREE.MathUtils.degToRad(5));
  api.onState((s) => app.pushed(s));
  setupAR(app).finally(() => { window.cellmap.arChecked = true; });
  window.cellmap.ready = true;
} catch (e) {
  panel.banner('Cannot load the cell: ' + e.message, true);
  throw e;
}
