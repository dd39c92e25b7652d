// The renderer, the camera and its orbit controls, grid and axes, the standard views. Renders on demand.
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';

export class View {
  constructor(container) {
    this.container = container;
    this.renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
    this.renderer.setPixelRatio(window.devicePixelRatio);
    this.renderer.setClearColor(0x1b1e23);
    container.appendChild(this.renderer.domElement);
    this.scene = new THREE.Scene();
    this.cell = new THREE.Group();  // everything in the robot base frame (z up); placed as a whole in AR
    this.scene.add(this.cell);
    this.camera = new THREE.PerspectiveCamera(50, 1, 0.01, 200);
    this.camera.up.set(0, 0, 1);
    this.camera.position.set(2.9, -2.4, 2.3);  // in front of the robot, to its right, looking at the table
    this.controls = new OrbitControls(this.camera, this.renderer.domElement);
    this.controls.target.set(0.5, 0.1, 0.55);
    this.controls.addEventListener('change', () => this.requestRender());
    this.scene.add(new THREE.HemisphereLight(0xffffff, 0x404650, 2.2));
    const sun = new THREE.DirectionalLight(0xffffff, 1.4);
    sun.position.set(2, -3, 5);
    this.scene.add(sun);
    const grid = new THREE.GridHelper(6, 60, 0x556070, 0x30363f);
    grid.rotation.x = Math.PI / 2;  // GridHelper lies in xz; the cell's floor is xy
    this.cell.add(grid);
    this.cell.add(new THREE.AxesHelper(0.5));
    this.pending = false;
    new ResizeObserver(() => this.resize()).observe(container);
    this.resize();
  }

  resize() {
    const w = this.container.clientWidth || 800, h = this.container.clientHeight || 600;
    this.renderer.setSize(w, h);
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
    this.requestRender();
  }

  requestRender() {
    if (this.pending || this.renderer.xr.isPresenting) return;
    this.pending = true;
    requestAnimationFrame(() => { this.pending = false; this.render(); });
  }

  render() { this.renderer.render(this.scene, this.camera); }

  // Top, front (looking along +x, as from in front of the robot's working side) and side (along +y).
  setView(name) {
    const t = this.controls.target, d = 4.5;
    const dirs = { top: [0, -0.001, 1], front: [-1, 0, 0.25], side: [0, -1, 0.25] };
    const v = new THREE.Vector3(...dirs[name]).normalize().multiplyScalar(d);
    this.camera.position.copy(t).add(v);
    this.controls.update();
    this.requestRender();
  }

  // Pixel coordinates (CSS px, page) of a base-frame point.
  project(x, y, z) {
    const p = new THREE.Vector3(x, y, z).applyMatrix4(this.cell.matrixWorld).project(this.camera);
    const r = this.renderer.domElement.getBoundingClientRect();
    return { x: r.left + (p.x + 1) / 2 * r.width, y: r.top + (1 - p.y) / 2 * r.height };
  }

  // A raycaster through the pointer event's position.
  ray(event) {
    const r = this.renderer.domElement.getBoundingClientRect();
    const ndc = new THREE.Vector2(((event.clientX - r.left) / r.width) * 2 - 1, -((event.clientY - r.top) / r.height) * 2 + 1);
    const rc = new THREE.Raycaster();
    rc.setFromCamera(ndc, this.camera);
    rc.params.Points.threshold = 0.015;
    return rc;
  }
}
