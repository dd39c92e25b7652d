// The pointer tools: add/remove a voxel, fill/clear a box, measure, clip, select and move zones, drag the seed.
// Each is one entry of TOOLS; the toolbar, the keys and the legend's key list are made from it.
// Every position is snapped to the map's grid (voxel centres at (k + 1/2) * leaf, as OctoMap keys them).
import * as THREE from 'three';
import { TransformControls } from 'three/addons/controls/TransformControls.js';
import { levelOf } from './layers.js';

const round6 = (v) => Math.round(v * 1e6) / 1e6;
export const snapCentre = (v, leaf) => round6((Math.floor(v / leaf) + 0.5) * leaf);
const snapDown = (v, leaf) => round6(Math.floor(v / leaf + 1e-6) * leaf);
const snapUp = (v, leaf) => round6(Math.ceil(v / leaf - 1e-6) * leaf);

const aboveFloor = (p, floor) => (floor === null ? 'no floor found' : `${(p.z - floor).toFixed(3)} m above the floor`);

// Distance, its components, the angle of the line above the horizontal, and each end's height above the floor
// (the map's most populated 1 cm height: its floor).
export function measureText(a, b, floor) {
  const d = a.distanceTo(b), flat = Math.hypot(b.x - a.x, b.y - a.y);
  const angle = d > 0 ? (Math.atan2(Math.abs(b.z - a.z), flat) * 180) / Math.PI : 0;
  const h = floor === null ? 'no floor found' : `heights above the floor ${(a.z - floor).toFixed(3)} and ${(b.z - floor).toFixed(3)} m`;
  return `distance ${d.toFixed(3)} m  (dx ${(b.x - a.x).toFixed(3)}, dy ${(b.y - a.y).toFixed(3)}, dz ${(b.z - a.z).toFixed(3)}) · ` +
    `angle ${angle.toFixed(1)}° above the horizontal · ${h}`;
}

const boxDrag = (op) => (t, box) => t.app.addEdit({ op, min: box.min, max: box.max });

// One entry per tool, in toolbar order: `name` (the button's data-tool, what Tools.tool holds), `label` and
// `title` (its button), `key` (its shortcut), `legend` (its word in the legend's key list) and its handlers, each
// given the Tools object (t.app is the page):
//   activate(t)    when it is chosen (the readout and previews of the tool before are cleared already);
//   deactivate(t)  when another is chosen;
//   click(t, ray)  a click (a press and release that moved under 4 px) in the view;
//   drag: {fill, done(t, box)}  a drag on the work plane instead of an orbit: the box is previewed (green when
//                  `fill`, else red) and handed to done() snapped to the grid, from the plane up by `box height`;
//   gizmo          true when the tool holds the move gizmo itself (a selected zone does not take it).
export const TOOLS = [
  { name: 'orbit', label: 'Select', key: 'o', legend: 'select', title: 'Look around; click a zone to select it',
    click: (t, rc) => t.app.selectZone(t.app.zones.pick(rc)) },
  { name: 'add', label: '+ Voxel', key: 'a', legend: 'add', title: 'Add a voxel: click a voxel face or the work plane',
    click(t, rc) {
      const leaf = t.app.leaf(), v = t.voxelHit(rc, false, true);
      let p = null;
      if (v) p = v.point.clone().addScaledVector(v.normal, leaf * 0.5);
      else {
        p = t.planeHit(rc);
        if (p) p.z += leaf * 0.5;
      }
      if (p) t.app.addEdit({ op: 'add', at: [snapCentre(p.x, leaf), snapCentre(p.y, leaf), snapCentre(p.z, leaf)] });
    } },
  { name: 'remove', label: '− Voxel', key: 'r', legend: 'remove', title: 'Remove a voxel: click it',
    click(t, rc) {
      const leaf = t.app.leaf(), v = t.voxelHit(rc, true);
      if (!v) return;
      if (v.padding) return t.app.hint('Only padding there: it follows the voxels it pads. Remove those.');
      const p = v.point.clone().addScaledVector(v.normal, -leaf * 0.25);
      t.app.addEdit({ op: 'remove', at: [snapCentre(p.x, leaf), snapCentre(p.y, leaf), snapCentre(p.z, leaf)] });
    } },
  { name: 'fill', label: 'Fill box', key: 'f', legend: 'fill', title: 'Fill a box: drag on the work plane',
    drag: { fill: true, done: boxDrag('fill_box') } },
  { name: 'clear', label: 'Clear box', key: 'c', legend: 'clear', title: 'Clear a box: drag on the work plane',
    drag: { fill: false, done: boxDrag('clear_box') } },
  { name: 'measure', label: 'Measure', key: 'm', legend: 'measure', title: 'Measure: click two points: distance, angle, heights above the floor',
    activate: (t) => { t.measurePoints = []; },
    deactivate: (t) => { t.measurePoints = []; t.app.overlay.showMeasure([]); },
    click(t, rc) {
      const v = t.voxelHit(rc);
      let p = v && !v.padding ? v.point : null;
      const map = t.app.layers.map;
      if (!p && map && map.visible) { const h = rc.intersectObject(map, false)[0]; if (h) p = h.point; }
      if (!p) p = t.planeHit(rc);
      if (!p) return;
      if (t.measurePoints.length === 2) t.measurePoints = [];
      t.measurePoints.push(p.clone());
      t.app.overlay.showMeasure(t.measurePoints);
      if (t.measurePoints.length === 2) t.app.readout(measureText(...t.measurePoints, t.app.layers.floorZ));
      else t.app.readout(`from ${p.x.toFixed(3)} ${p.y.toFixed(3)} ${p.z.toFixed(3)}, ${aboveFloor(p, t.app.layers.floorZ)}: pick the second point`);
      t.app.view.requestRender();
    } },
  { name: 'clip', label: 'Clip', key: 'b', legend: 'clip', title: 'Clip box: drag on the work plane; only what is inside is shown',
    drag: { fill: false, done: (t, box) => t.app.setClip(box) } },
  { name: 'seed', label: 'Seed', key: 'h', legend: 'seed', title: 'Drag the seed hologram, then save to re-run referencing', gizmo: true,
    activate: (t) => t.app.attachSeed(),
    deactivate: (t) => { if (t.gizmo.object?.userData.isSeed) t.gizmo.detach(); } },
];
export const toolNamed = (name) => TOOLS.find((x) => x.name === name);

export class Tools {
  constructor(app) {
    this.app = app;
    this.tool = 'orbit';
    this.current = toolNamed('orbit');
    this.measurePoints = [];
    this.drag = null;
    const view = app.view;
    this.gizmo = new TransformControls(view.camera, view.renderer.domElement);
    this.gizmo.setSize(0.8);
    this.gizmoHelper = this.gizmo.getHelper ? this.gizmo.getHelper() : this.gizmo;
    view.scene.add(this.gizmoHelper);
    this.gizmo.addEventListener('change', () => view.requestRender());
    this.gizmo.addEventListener('dragging-changed', (e) => {
      view.controls.enabled = !e.value;
      if (!e.value) this.app.gizmoDone();
    });
    this.gizmo.addEventListener('objectChange', () => this.app.gizmoMoved());
    const el = view.renderer.domElement;
    el.addEventListener('pointerdown', (e) => this.down(e));
    el.addEventListener('pointermove', (e) => this.move(e));
    el.addEventListener('pointerup', (e) => this.up(e));
  }

  setTool(name) {
    this.current.deactivate?.(this);
    this.tool = name;
    this.current = toolNamed(name);
    this.app.overlay.showBox(null);
    this.app.readout(null);  // a measure's or a hint's text belongs to the tool it came from
    this.current.activate?.(this);
    this.app.view.requestRender();
  }

  planeHit(rc) {
    const z = this.app.planeZ();
    const p = new THREE.Vector3();
    return rc.ray.intersectPlane(new THREE.Plane(new THREE.Vector3(0, 0, 1), -z), p) ? p : null;
  }

  // The first voxel face under the ray; own: the first of the map's own voxels (through the padding around it);
  // planeFirst: the work plane in front of the voxel wins (the click was meant for the plane).
  voxelHit(rc, own = false, planeFirst = false) {
    const v = this.app.layers.voxels, leaf = this.app.leaf();
    if (!v || !v.visible) return null;
    const hits = rc.intersectObject(v, false);
    const h = own ? hits.find((x) => levelOf(this.app.layers.voxelSize(x), leaf) === 0) : hits[0];
    if (!h) return hits.length ? { padding: true } : null;
    const p = planeFirst && this.planeHit(rc);
    if (p && p.distanceTo(rc.ray.origin) < h.distance) return null;
    const size = this.app.layers.voxelSize(h);
    return { point: h.point, normal: h.face.normal.clone(), size };
  }

  down(e) {
    document.activeElement?.blur?.();  // keys go back to the view after typing in the panel
    if (e.button !== 0 || this.gizmo.dragging) return;
    this.pressed = { x: e.clientX, y: e.clientY };
    if (this.current.drag) {
      const p = this.planeHit(this.app.view.ray(e));
      if (!p) return;
      this.app.view.controls.enabled = false;
      this.drag = { a: p, b: p.clone() };
    }
  }

  move(e) {
    if (!this.drag) return;
    const p = this.planeHit(this.app.view.ray(e));
    if (p) this.drag.b = p;
    const box = this.dragBox();
    this.app.overlay.showBox(box.min, box.max, this.current.drag.fill);
    this.app.view.requestRender();
  }

  dragBox() {
    const leaf = this.app.leaf(), z0 = this.app.planeZ(), h = this.app.boxHeight();
    const { a, b } = this.drag;
    return {
      min: [snapDown(Math.min(a.x, b.x), leaf), snapDown(Math.min(a.y, b.y), leaf), round6(z0)],
      max: [snapUp(Math.max(a.x, b.x), leaf), snapUp(Math.max(a.y, b.y), leaf), round6(z0 + h)],
    };
  }

  up(e) {
    if (this.drag) {
      const box = this.dragBox();
      this.drag = null;
      this.app.view.controls.enabled = true;
      this.app.overlay.showBox(null);
      if (box.max[0] - box.min[0] > 1e-6 && box.max[1] - box.min[1] > 1e-6) this.current.drag.done(this, box);
      return;
    }
    if (!this.pressed || e.button !== 0) return;
    const moved = Math.hypot(e.clientX - this.pressed.x, e.clientY - this.pressed.y);
    this.pressed = null;
    if (moved > 4 || this.gizmo.dragging) return;  // an orbit, not a click
    this.current.click?.(this, this.app.view.ray(e));
  }
}
