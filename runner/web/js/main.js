// The cell editor: loads the served state, shows it, keeps the editable model (edits, zones, seed) with undo,
// and saves it back. window.cellmap is the page's handle for the browser tests and the benchmark.
import * as THREE from 'three';
import * as api from './api.js';
import { View } from './view.js';
import { Layers } from './layers.js';
import { ZoneLayer } from './zones.js';
import { Overlay } from './overlay.js';
import { Tools } from './tools.js';
import { History } from './history.js';
import * as panel from './panel.js';
import { setupAR } from './ar.js';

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
    await this.fetchBuffers();
    const fetched = Object.keys(this.versions).filter((n) => this.versions[n] !== versions[n]);
    if (state.seed_in_base) this.layers.setHologram(new THREE.Matrix4().fromArray(state.seed_in_base));
    const f = state.files || {};
    this.baseline = {
      edits: f.edits?.doc ?? null,
      zones: f.zones?.doc ?? null,
    };
    // The seed as robot.seed read it (whatever form its file has); written back only once moved.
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
    const doubt = panel.showFigures(state.register);
    panel.banner(state.run && !state.run.ok ? 'The last run failed: ' + state.run.error : doubt, state.run && !state.run.ok);
    this.refresh();
    this.timings.push({ revision: state.revision, ms: performance.now() - t0 });
  }

  // The buffers whose version is new; free and unknown space only while shown (a save changes them each time,
  // and most saves are made with them hidden).
  async fetchBuffers() {
    const state = this.state, bufs = state.buffers || {};
    await Promise.all(Object.entries(bufs).filter(([name, b]) => this.versions[name] !== b.version &&
      (!SPACE.includes(name) || $('show-' + name).checked)).map(async ([name, b]) => {
      const data = await api.getBuffer(b);
      if (state !== this.state) return;  // a newer state came in meanwhile; its own fetch applies it
      if (name === 'map') this.layers.setMap(data);
      if (name === 'voxels') this.layers.setVoxels(data, this.leaf());
      if (name === 'robot') this.layers.setRobot(data, state.seed_in_base);
      if (SPACE.includes(name)) this.layers.setSpace(name, data, this.leaf());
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
    panel.zoneForm(this.zone(this.selected), (mutate) => { mutate(this.zone(this.selected)); this.selected = this.zone(this.selected)?.name ?? this.selected; this.commit(); },
      () => this.deleteZone());
    panel.editList(this.model.edits?.edits ?? [], (i) => { this.model.edits.edits.splice(i, 1); this.commit(); });
    const obj = this.selected && this.zones.objects.get(this.selected);
    if (this.tools.tool !== 'seed') {
      if (obj && this.zone(this.selected).shape !== 'half_space') this.tools.gizmo.attach(obj);
      else this.tools.gizmo.detach();
    }
    $('undo').disabled = !this.history.canUndo();
    $('redo').disabled = !this.history.canRedo();
    for (const [id, layer] of [['show-map', this.layers.map], ['show-voxels', this.layers.voxels], ['show-robot', this.layers.robot], ['show-zones', this.zones.group]])
      if (layer) layer.visible = $(id).checked;
    this.layers.hologram.visible = $('show-robot').checked;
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
    if (this.tools.tool === 'seed') this.tools.setTool('orbit');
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
    if (this.tools.tool === 'seed') this.attachSeed();
    this.refresh();
  }
  seedMatrix(seed) {
    const S = new THREE.Matrix4().compose(new THREE.Vector3(...seed.position), new THREE.Quaternion(...seed.orientation), new THREE.Vector3(1, 1, 1));
    return new THREE.Matrix4().fromArray(this.state.register.map_to_base).multiply(S);
  }

  async save() {
    const body = { revision: this.state.revision };
    if (this.model.edits && !same(this.model.edits, this.baseline.edits)) body.edits = this.model.edits;
    if (this.model.zones && !same(this.model.zones, this.baseline.zones)) body.zones = this.model.zones;
    if (this.model.seed && !same(this.model.seed, this.baseline.seed)) body.seed = this.model.seed;
    const t0 = performance.now();
    $('save').disabled = true;
    panel.banner('Saving and running the graph…');
    const r = await api.save(body);
    $('save').disabled = false;
    this.lastSave = { status: r.status, error: r.body.error, revision: r.body.revision };
    if (r.status === 200) {
      await this.load(r.body, true);
      this.lastSave.ms = performance.now() - t0;
      panel.banner(null);
      const doubt = panel.showFigures(r.body.register);
      if (doubt) panel.banner(doubt);
    } else if (r.status === 409) {
      panel.banner('The cell was saved from elsewhere since this page loaded it: reloading. ' + (r.body.error || ''), true);
      setTimeout(() => location.reload(), 1500);
    } else {
      panel.banner(`Not saved (${r.status}): ${r.body.error}`, true);
    }
    return this.lastSave;
  }

  hint(text) { this.readout(text); }
  readout(text) {
    let el = $('readout');
    if (!el) { el = document.createElement('div'); el.id = 'readout'; document.body.appendChild(el); }
    el.textContent = text;
  }
}

function wire(app) {
  const setTool = (name) => {
    app.tools.setTool(name);
    for (const b of document.querySelectorAll('#tools button')) b.classList.toggle('active', b.dataset.tool === name);
  };
  for (const b of document.querySelectorAll('#tools button')) b.onclick = () => setTool(b.dataset.tool);
  setTool('orbit');
  for (const v of ['top', 'front', 'side']) $('view-' + v).onclick = () => app.view.setView(v);
  $('undo').onclick = () => app.undo();
  $('redo').onclick = () => app.redo();
  $('save').onclick = () => app.save();
  $('zone-add').onclick = () => app.addZone($('zone-shape').value);
  // View settings may come in the URL (?padding=0&zones=0), e.g. for a lighter page on a slow machine.
  const q = new URLSearchParams(location.search);
  for (const k of ['map', 'voxels', 'padding', 'zones', 'robot']) if (q.get(k) === '0') $('show-' + k).checked = false;
  for (const k of SPACE) if (q.get(k) === '1') $('show-' + k).checked = true;
  for (const id of ['show-map', 'show-voxels', 'show-padding', 'show-zones', 'show-robot']) $(id).onchange = () => app.refresh();
  for (const k of SPACE) $('show-' + k).onchange = async () => { await app.fetchBuffers(); app.refresh(); };
  const keys = { o: 'orbit', a: 'add', r: 'remove', f: 'fill', c: 'clear', m: 'measure', h: 'seed' };
  window.addEventListener('keydown', (e) => {
    if (e.target.matches('input, select, textarea')) return;
    const k = e.key.toLowerCase();
    if ((e.ctrlKey || e.metaKey) && k === 'z') { e.preventDefault(); e.shiftKey ? app.redo() : app.undo(); return; }
    if ((e.ctrlKey || e.metaKey) && k === 'y') { e.preventDefault(); app.redo(); return; }
    if ((e.ctrlKey || e.metaKey) && k === 's') { e.preventDefault(); app.save(); return; }
    if (e.ctrlKey || e.metaKey || e.altKey) return;
    if (app.tools.gizmo.object && { w: 1, e: 1, s: 1 }[k]) {
      app.tools.gizmo.setMode({ w: 'translate', e: 'rotate', s: 'scale' }[k]);
      return;
    }
    if (keys[k]) setTool(keys[k]);
  });
}

const app = new App();
window.cellmap = { app, ready: false, project: (x, y, z) => app.view.project(x, y, z) };
wire(app);
panel.legend();
try {
  await app.load(await api.getState());
  app.tools.gizmo.setTranslationSnap(app.leaf());
  app.tools.gizmo.setRotationSnap(THREE.MathUtils.degToRad(5));
  api.onState((s) => {
    if (s.revision <= app.state.revision) return;
    if (app.dirty()) panel.banner('The cell was saved from another page; saving here will be refused. Reload to see it.', true);
    else app.load(s);
  });
  setupAR(app).finally(() => { window.cellmap.arChecked = true; });
  window.cellmap.ready = true;
} catch (e) {
  panel.banner('Cannot load the cell: ' + e.message, true);
  throw e;
}
