// The renderer, the camera and its orbit controls, grid and axes, the standard views. Renders on demand.
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';

// Whether WebGL runs on the CPU (SwiftShader, llvmpipe: CI, virtual machines, remote desktops). There,
// multisampling costs about half of every frame, so it is left off.
export function softwareGL() {
  const gl = document.createElement('canvas').getContext('webgl2');
  const info = gl && gl.getExtension('WEBGL_debug_renderer_info');
  const name = info ? gl.getParameter(info.UNMASKED_RENDERER_WEBGL) : '';
  gl?.getExtension('WEBGL_lose_context')?.loseContext();
  return /swiftshader|llvmpipe|software/i.test(name);
}

// A full-screen quad that writes a target's colour and depth back, so that what is drawn after it is hidden
// behind the still layers as if they had been drawn in the same pass.
function copyPass() {
  const material = new THREE.ShaderMaterial({
    uniforms: { tColor: { value: null }, tDepth: { value: null } },
    vertexShader: 'varying vec2 vUv;\nvoid main() { vUv = uv; gl_Position = vec4(position.xy, 0.0, 1.0); }',
    fragmentShader: 'uniform sampler2D tColor;\nuniform sampler2D tDepth;\nvarying vec2 vUv;\nvoid main() {\n' +
      '  gl_FragColor = texture2D(tColor, vUv);\n  gl_FragDepth = texture2D(tDepth, vUv).x;\n  #include <colorspace_fragment>\n}',
    depthTest: false, depthWrite: true });
  const scene = new THREE.Scene();
  const quad = new THREE.Mesh(new THREE.PlaneGeometry(2, 2), material);
  quad.frustumCulled = false;
  scene.add(quad);
  return { scene, camera: new THREE.OrthographicCamera(-1, 1, 1, -1, 0, 1), material };
}

export const MOVING_RESOLUTION = 0.5;

export class View {
  constructor(container) {
    this.container = container;
    this.software = softwareGL();
    this.renderer = new THREE.WebGLRenderer({ antialias: !this.software, preserveDrawingBuffer: true });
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
    // While the camera moves, frames are drawn lighter (View.moving): a software renderer keeps up.
    this.controls.addEventListener('start', () => this.setMoving(true));
    this.controls.addEventListener('end', () => this.setMoving(false));
    this.moving = false;
    this.onMoving = () => {};
    this.labels = [];
    this.frames = 0;
    this.scene.add(new THREE.HemisphereLight(0xffffff, 0x404650, 2.2));
    const sun = new THREE.DirectionalLight(0xffffff, 1.4);
    sun.position.set(2, -3, 5);
    this.scene.add(sun);
    const grid = new THREE.GridHelper(6, 60, 0x556070, 0x30363f);
    grid.rotation.x = Math.PI / 2;  // GridHelper lies in xz; the cell's floor is xy
    const axes = new THREE.AxesHelper(0.5);
    this.cell.add(grid, axes);
    this.camera.layers.enableAll();
    this.still = new Set();
    this.stillVersion = 0;
    this.setStill(grid, true);
    this.setStill(axes, true);
    this.pending = false;
    new ResizeObserver(() => this.resize()).observe(container);
    this.resize();
  }

  resize() {
    const w = this.container.clientWidth || 800, h = this.container.clientHeight || 600;
    this.renderer.setSize(w, h);
    this.aspect = w / h;
    this.frame(this.camera);
    this.requestRender();
  }

  // The camera's frustum for the canvas's aspect (an orthographic one keeps its half height).
  frame(cam) {
    if (cam.isPerspectiveCamera) cam.aspect = this.aspect;
    else Object.assign(cam, { left: -this.half * this.aspect, right: this.half * this.aspect, top: this.half, bottom: -this.half });
    cam.updateProjectionMatrix();
  }

  // Moving starts at once; it ends a moment after the last input (a wheel gives start and end per notch), with a
  // whole frame.
  setMoving(on) {
    clearTimeout(this.stopTimer);
    if (!on) { this.stopTimer = setTimeout(() => this.applyMoving(false), 150); return; }
    this.applyMoving(true);
  }
  // On a software renderer a moving frame is also drawn at half the resolution (a quarter of the pixels: the
  // translucent zones and the voxels' faces cost by the pixel), the browser scaling it up.
  applyMoving(on) {
    if (this.moving === on) return;
    this.moving = on;
    this.onMoving(on);
    if (this.software) this.renderer.setPixelRatio(window.devicePixelRatio * (on ? MOVING_RESOLUTION : 1));
    if (!on) this.stillChanged();
  }

  // Perspective or orthographic, the same view either way: the orthographic half height is what the perspective
  // camera sees at the orbit's target.
  setOrtho(on) {
    const old = this.camera;
    if (!!old.isOrthographicCamera === on) return;
    const t = this.controls.target, d = old.position.distanceTo(t);
    let cam;
    if (on) {
      this.half = d * Math.tan(THREE.MathUtils.degToRad(old.fov / 2));
      cam = new THREE.OrthographicCamera(-1, 1, 1, -1, 0.01, 200);
    } else {
      cam = new THREE.PerspectiveCamera(50, this.aspect, 0.01, 200);
      // The same scale at the target: the orthographic zoom moves the camera in or out.
      const dir = old.position.clone().sub(t).normalize();
      old.position.copy(t).addScaledVector(dir, d / old.zoom);
    }
    cam.position.copy(old.position);
    cam.quaternion.copy(old.quaternion);
    cam.up.copy(old.up);
    cam.layers.enableAll();
    this.frame(cam);
    this.camera = cam;
    this.controls.object = cam;
    this.controls.update();
    this.onCamera?.(cam);
    this.stillChanged();
  }

  // The world's up in the base frame: the camera's, and the vertical of the start's and the named views'
  // directions. A robot hanging from a ceiling has its base z down, one on a wall across; the cell is shown as it
  // stands. Only a turn of more than 0.1 rad (5.7 degrees) moves it: a new registration turns it by a fraction of a
  // degree, which would creep the view run by run, and a mount tilted less is shown level.
  setUp(up) {
    const u = up.clone().normalize();
    if (u.angleTo(this.camera.up) < 0.1) return;
    // The views' level directions: the base's x and y as near as they go, square to the up. The named views still
    // look from the sides of the robot they are named for.
    const level = (v) => v.addScaledVector(u, -v.dot(u));
    let e1 = level(new THREE.Vector3(1, 0, 0));
    if (e1.lengthSq() < 1e-6) e1 = level(new THREE.Vector3(0, 1, 0));
    e1.normalize();
    let e2 = level(new THREE.Vector3(0, 1, 0));
    e2.addScaledVector(e1, -e2.dot(e1));
    if (e2.lengthSq() < 1e-6) e2 = u.clone().cross(e1);
    e2.normalize();
    const t = this.controls.target, o = this.camera.position.clone().sub(t);
    const c = this.axes ? this.axes.map((a) => o.dot(a)) : o.toArray();
    this.axes = [e1, e2, u];
    this.camera.position.copy(t).add(this.turned(...c));
    this.camera.up.copy(u);
    // OrbitControls takes its orbit's up from the camera once, when it is made.
    this.controls._quat.setFromUnitVectors(u, new THREE.Vector3(0, 1, 0));
    this.controls._quatInverse.copy(this.controls._quat).invert();
    this.controls.update();
    this.requestRender();
  }
  // A direction given in the base's x, y and z as the views' level axes and the up (the base's own when upright).
  turned(x, y, z) {
    if (!this.axes) return new THREE.Vector3(x, y, z);
    const [e1, e2, u] = this.axes;
    return new THREE.Vector3().addScaledVector(e1, x).addScaledVector(e2, y).addScaledVector(u, z);
  }

  // The camera looking at `sphere` (base frame) from the start's direction, the sphere filling the view.
  fit(sphere) {
    const dir = this.turned(2.4, -2.5, 1.75).normalize();
    const cam = this.camera, fov = THREE.MathUtils.degToRad(50) / 2;
    const r = Math.max(sphere.radius, 0.05), fit = Math.min(fov, Math.atan(Math.tan(fov) * this.aspect));
    this.controls.target.copy(sphere.center);
    cam.position.copy(sphere.center).addScaledVector(dir, r / Math.sin(fit));
    if (cam.isOrthographicCamera) { this.half = r / Math.min(1, this.aspect); cam.zoom = 1; this.frame(cam); }
    this.controls.update();
    this.requestRender();
  }

  // A page element kept over a base-frame point (where(): a Vector3, or null to hide it) after every frame.
  addLabel(el, where) {
    el.className = 'label';
    this.container.appendChild(el);
    this.labels.push({ el, where });
  }
  placeLabels() {
    const v = new THREE.Vector3();
    for (const { el, where } of this.labels) {
      const p = where();
      let show = !!p;
      if (p) {
        v.copy(p).applyMatrix4(this.cell.matrixWorld).applyMatrix4(this.camera.matrixWorldInverse);
        show = v.z < 0;
        v.applyMatrix4(this.camera.projectionMatrix);
        el.style.left = `${((v.x + 1) / 2) * this.container.clientWidth}px`;
        el.style.top = `${((1 - v.y) / 2) * this.container.clientHeight}px`;
      }
      el.hidden = !show;
    }
  }

  // region: a box (base frame) outside of which nothing changed since the last frame, so that only its part of
  // the screen is drawn again (a save's changed voxels); without one, the next frame is drawn whole.
  requestRender(region = null) {
    if (!region) this.region = 'whole';  // a whole frame asked for wins over any region
    else if (this.region !== 'whole') this.region = this.region ? this.region.clone().union(region) : region.clone();
    if (this.pending || this.renderer.xr.isPresenting) return;
    this.pending = true;
    requestAnimationFrame(() => {
      const box = this.region === 'whole' ? null : this.region;
      this.pending = false;
      this.region = null;
      this.render(box);
    });
  }

  // The canvas rectangle (three's scissor units: CSS px from the lower left) that holds `box` on screen, a few
  // pixels wider; null when the box is partly behind the camera.
  screenRect(box) {
    const r = this.renderer.domElement.getBoundingClientRect(), v = new THREE.Vector3();
    let x0 = Infinity, y0 = Infinity, x1 = -Infinity, y1 = -Infinity;
    for (let i = 0; i < 8; ++i) {
      v.set(i & 1 ? box.max.x : box.min.x, i & 2 ? box.max.y : box.min.y, i & 4 ? box.max.z : box.min.z).applyMatrix4(this.cell.matrixWorld);
      if (v.clone().applyMatrix4(this.camera.matrixWorldInverse).z > -this.camera.near) return null;
      v.project(this.camera);
      x0 = Math.min(x0, v.x); x1 = Math.max(x1, v.x); y0 = Math.min(y0, v.y); y1 = Math.max(y1, v.y);
    }
    const px = (t, n) => Math.min(n, Math.max(0, (t + 1) / 2 * n));
    const a = [Math.floor(px(x0, r.width)) - 3, Math.floor(px(y0, r.height)) - 3], b = [Math.ceil(px(x1, r.width)) + 3, Math.ceil(px(y1, r.height)) + 3];
    return [Math.max(0, a[0]), Math.max(0, a[1]), Math.min(r.width, b[0]) - Math.max(0, a[0]), Math.min(r.height, b[1]) - Math.max(0, a[1])];
  }

  // What a save does not change (the map, the robot and its hologram, grid and axes) is "still": on a software
  // renderer it is drawn once per camera pose into a colour and depth target, and each later frame copies that
  // back and draws only the rest (the voxels, zones, edits). A voxel edit then costs the voxels' draw alone.
  setStill(obj, on = true) {
    if (!obj) return;
    obj.traverse((o) => (on ? o.layers.set(1) : o.layers.set(0)));
    if (on) this.still.add(obj); else this.still.delete(obj);
    this.stillChanged();
  }
  stillChanged() { ++this.stillVersion; this.requestRender(); }

  render(region = null) {
    const r = this.renderer, cam = this.camera;
    ++this.frames;
    cam.layers.enableAll();
    this.placeLabels();
    // While moving every frame has a new pose: drawing the still layers into their target first would only add
    // the copy back.
    if (!this.software || r.xr.isPresenting || this.moving) return r.render(this.scene, cam);
    this.scene.updateMatrixWorld();
    const size = r.getDrawingBufferSize(new THREE.Vector2());
    const key = [...cam.matrixWorld.elements, ...cam.projectionMatrix.elements, size.x, size.y, this.stillVersion,
      ...[...this.still].map((o) => o.visible && o.parent !== null)].join(',');
    if (!this.stillTarget || this.stillTarget.width !== size.x || this.stillTarget.height !== size.y) {
      this.stillTarget?.dispose();
      this.stillTarget = new THREE.WebGLRenderTarget(size.x, size.y, { colorSpace: THREE.SRGBColorSpace,
        depthTexture: new THREE.DepthTexture(size.x, size.y) });
      this.copy ??= copyPass();
      this.stillKey = null;
    }
    // Only the changed part of the screen, when the still layers are as last drawn: the canvas keeps the rest
    // (preserveDrawingBuffer), and a software renderer's full-screen copy and translucent zones cost by the pixel.
    const rect = region && key === this.stillKey ? this.screenRect(region) : null;
    if (key !== this.stillKey) {
      cam.layers.set(1);
      r.setRenderTarget(this.stillTarget);
      r.render(this.scene, cam);
      r.setRenderTarget(null);
      this.stillKey = key;
    }
    this.copy.material.uniforms.tColor.value = this.stillTarget.texture;
    this.copy.material.uniforms.tDepth.value = this.stillTarget.depthTexture;
    if (rect) {
      r.setScissor(...rect);
      r.setScissorTest(true);
    }
    r.render(this.copy.scene, this.copy.camera);
    cam.layers.set(0);
    const auto = r.autoClear;
    r.autoClear = false;
    r.render(this.scene, cam);
    r.autoClear = auto;
    r.setScissorTest(false);
    cam.layers.enableAll();
    this.lastRect = rect;
  }

  // Top, front (looking along +x, as from in front of the robot's working side) and side (along +y).
  setView(name) {
    const t = this.controls.target, d = 4.5;
    const dirs = { top: [0, -0.001, 1], front: [-1, 0, 0.25], side: [0, -1, 0.25] };
    const v = this.turned(...dirs[name]).normalize().multiplyScalar(d);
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
    rc.layers.enableAll();
    rc.params.Points.threshold = 0.015;
    return rc;
  }
}
