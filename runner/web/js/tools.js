// The pointer tools: add/remove a voxel, fill/clear a box, measure, select and move zones, drag the seed.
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

export class Tools {
  constructor(app) {
    this.app = app;
    this.tool = 'orbit';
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
    this.tool = name;
    this.measurePoints = [];
    this.app.overlay.showMeasure([]);
    this.app.overlay.showBox(null);
    this.app.readout(null);  // a measure's or a hint's text belongs to the tool it came from
    if (name === 'seed') this.app.attachSeed();
    else if (this.gizmo.object && this.gizmo.object.userData.isSeed) this.gizmo.detach();
    this.app.view.requestRender();
  }

  planeHit(rc) {
    const z = this.app.planeZ();
    const p = new THREE.Vector3();
    return rc.ray.intersectPlane(new THREE.Plane(new THREE.Vector3(0, 0, 1), -z), p) ? p : null;
  }

  // The first voxel face under the ray; own: the first of the map's own voxels (through the padding around it).
  voxelHit(rc, own = false) {
    const v = this.app.layers.voxels, leaf = this.app.leaf();
    if (!v || !v.visible) return null;
    const hits = rc.intersectObject(v, false);
    const h = own ? hits.find((x) => levelOf(this.app.layers.voxelSize(x), leaf) === 0) : hits[0];
    if (!h) return hits.length ? { padding: true } : null;
    // The work plane in front of the voxel wins: the click was meant for the plane.
    const p = this.planeHit(rc);
    if (p && this.tool === 'add' && p.distanceTo(rc.ray.origin) < h.distance) return null;
    const size = this.app.layers.voxelSize(h);
    return { point: h.point, normal: h.face.normal.clone(), size };
  }

  down(e) {
    document.activeElement?.blur?.();  // keys go back to the view after typing in the panel
    if (e.button !== 0 || this.gizmo.dragging) return;
    this.pressed = { x: e.clientX, y: e.clientY };
    if (this.tool === 'fill' || this.tool === 'clear' || this.tool === 'clip') {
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
    this.app.overlay.showBox(box.min, box.max, this.tool === 'fill');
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
      if (!(box.max[0] - box.min[0] > 1e-6 && box.max[1] - box.min[1] > 1e-6)) return;
      if (this.tool === 'clip') this.app.setClip(box);
      else this.app.addEdit({ op: this.tool === 'fill' ? 'fill_box' : 'clear_box', min: box.min, max: box.max });
      return;
    }
    if (!this.pressed || e.button !== 0) return;
    const moved = Math.hypot(e.clientX - this.pressed.x, e.clientY - this.pressed.y);
    this.pressed = null;
    if (moved > 4 || this.gizmo.dragging) return;  // an orbit, not a click
    this.click(this.app.view.ray(e));
  }

  click(rc) {
    const leaf = this.app.leaf();
    if (this.tool === 'add') {
      const v = this.voxelHit(rc);
      let p = null;
      if (v) p = v.point.clone().addScaledVector(v.normal, leaf * 0.5);
      else {
        p = this.planeHit(rc);
        if (p) p.z += leaf * 0.5;
      }
      if (!p) return;
      this.app.addEdit({ op: 'add', at: [snapCentre(p.x, leaf), snapCentre(p.y, leaf), snapCentre(p.z, leaf)] });
    } else if (this.tool === 'remove') {
      const v = this.voxelHit(rc, true);
      if (!v) return;
      if (v.padding) return this.app.hint('Only padding there: it follows the voxels it pads. Remove those.');
      const p = v.point.clone().addScaledVector(v.normal, -leaf * 0.25);
      this.app.addEdit({ op: 'remove', at: [snapCentre(p.x, leaf), snapCentre(p.y, leaf), snapCentre(p.z, leaf)] });
    } else if (this.tool === 'measure') {
      const v = this.voxelHit(rc);
      let p = v && !v.padding ? v.point : null;
      const map = this.app.layers.map;
      if (!p && map && map.visible) { const h = rc.intersectObject(map, false)[0]; if (h) p = h.point; }
      if (!p) p = this.planeHit(rc);
      if (!p) return;
      if (this.measurePoints.length === 2) this.measurePoints = [];
      this.measurePoints.push(p.clone());
      this.app.overlay.showMeasure(this.measurePoints);
      if (this.measurePoints.length === 2) {
        this.app.readout(measureText(...this.measurePoints, this.app.layers.floorZ));
      } else this.app.readout(`from ${p.x.toFixed(3)} ${p.y.toFixed(3)} ${p.z.toFixed(3)}, ${aboveFloor(p, this.app.layers.floorZ)}: pick the second point`);
      this.app.view.requestRender();
    } else if (this.tool === 'orbit') {
      const name = this.app.zones.pick(rc);
      this.app.selectZone(name);
    }
  }
}
