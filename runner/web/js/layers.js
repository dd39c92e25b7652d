// What the graph computed: the map cloud, the workspace voxels (a shade per padding level), the robot at the
// registered pose (the base frame's origin) and the seed hologram.
import * as THREE from 'three';

export const VOXEL_STRIDE = 5;
// The six faces in the order of the server's mask bits, and each one's corners (counter-clockwise seen from
// outside, so back faces are culled).
const FACES = [[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1]];
const QUADS = FACES.map((n) => {
  const a = Math.abs(n[0]) ? [0, 1, 0] : [1, 0, 0];
  const b = [n[1] * a[2] - n[2] * a[1], n[2] * a[0] - n[0] * a[2], n[0] * a[1] - n[1] * a[0]];  // n x a
  return [[-1, -1], [1, -1], [1, 1], [-1, 1]].map(([u, v]) => [0, 1, 2].map((k) => n[k] + u * a[k] + v * b[k]));
});
const BITS = Array.from({ length: 64 }, (_, m) => [0, 1, 2, 3, 4, 5].filter((k) => m & (1 << k)).length);

export const LEVEL_COLORS = [0xe8743b, 0xf2a65a, 0xf7cd8c, 0xfbe3bd, 0xfdf0dc];
// Unknown space grey, as OctoMap's viewers show it: the robot's magenta and the seed's cyan are no other layer's.
export const SPACE_COLORS = { free: 0x4fd1a0, unknown: 0xb4b9c2 };
export const ROBOT_COLOR = 0xff3dd8, SEED_COLOR = 0x39d0e0;
// Coverage: the unseen surface red, where to stand yellow (no other layer's colours).
export const UNSEEN_COLOR = 0xff2e2e, STANDPOINT_COLOR = 0xffe14d;
const UNSEEN_PIXELS = 7;  // an unseen cell's point, in pixels: readable at any distance
export const COLOR_MODES = ['height', 'source', 'distance'];  // of the map's points
export const MOVING_POINTS = 30_000;  // map points drawn while the camera moves (a software renderer's frame rate)
const MOVING_ROBOT = 1 / 3;  // the share of the robot's points drawn while moving
const GHOST_SHARE = 1 / 3;  // the share of them drawn faint over what hides the robot
const NEAR = 0.6;  // [m] distance to the robot beyond which the map's points are all one colour

// A fixed-seed shuffle of the map's rows, so that any prefix is an even sample of the cloud (drawn while moving).
function shuffled(n) {
  const order = new Uint32Array(n);
  for (let i = 0; i < n; ++i) order[i] = i;
  let r = 0x9e3779b9;
  for (let i = n - 1; i > 0; --i) {
    r ^= r << 13; r ^= r >>> 17; r ^= r << 5;
    const j = (r >>> 0) % (i + 1), t = order[i];
    order[i] = order[j];
    order[j] = t;
  }
  return order;
}

// The floor's height: the most populated 1 cm band of the map's heights (its largest level surface); null when
// no band holds 1% of the points.
function floorOf(xyz) {
  const n = xyz.length / 3;
  if (!n) return null;
  const bins = new Map();
  for (let i = 2; i < xyz.length; i += 3) { const k = Math.floor(xyz[i] * 100); bins.set(k, (bins.get(k) || 0) + 1); }
  let best = null, count = 0;
  for (const [k, c] of bins) if (c > count) { best = k; count = c; }
  return count >= n / 100 ? (best + 0.5) / 100 : null;
}

// For each map point, its distance to the nearest robot point, clamped at `far`: the robot's points on a grid of
// `cell`, each grid cell's nearest robot point propagated in two sweeps (forward and backward over the 13
// neighbours before and after it), then the exact distance to that point. About a cell off at worst.
export function robotDistances(map, robot, far = NEAR, cell = 0.025) {
  const out = new Float32Array(map.length / 3).fill(far);
  if (!robot || robot.length < 3) return out;
  const lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
  for (let i = 0; i < robot.length; i += 3) for (let k = 0; k < 3; ++k) { lo[k] = Math.min(lo[k], robot[i + k] - far); hi[k] = Math.max(hi[k], robot[i + k] + far); }
  const n = [0, 1, 2].map((k) => Math.ceil((hi[k] - lo[k]) / cell) + 1);
  const site = new Int32Array(n[0] * n[1] * n[2]).fill(-1);
  const at = (x, y, z) => (z * n[1] + y) * n[0] + x;
  const d2 = (s, x, y, z) => {
    const px = lo[0] + (x + 0.5) * cell - robot[s * 3], py = lo[1] + (y + 0.5) * cell - robot[s * 3 + 1], pz = lo[2] + (z + 0.5) * cell - robot[s * 3 + 2];
    return px * px + py * py + pz * pz;
  };
  for (let i = 0; i < robot.length / 3; ++i) {
    const c = at(...[0, 1, 2].map((k) => Math.floor((robot[i * 3 + k] - lo[k]) / cell)));
    site[c] = i;
  }
  const before = [];
  for (let dz = -1; dz <= 1; ++dz) for (let dy = -1; dy <= 1; ++dy) for (let dx = -1; dx <= 1; ++dx)
    if (dz * 9 + dy * 3 + dx < 0) before.push([dx, dy, dz]);
  const sweep = (sign) => {
    const [z0, z1] = sign > 0 ? [0, n[2]] : [n[2] - 1, -1];
    const [y0, y1] = sign > 0 ? [0, n[1]] : [n[1] - 1, -1];
    const [x0, x1] = sign > 0 ? [0, n[0]] : [n[0] - 1, -1];
    for (let z = z0; z !== z1; z += sign) for (let y = y0; y !== y1; y += sign) for (let x = x0; x !== x1; x += sign) {
      const c = at(x, y, z);
      let best = site[c], bd = best >= 0 ? d2(best, x, y, z) : Infinity;
      for (const [dx, dy, dz] of before) {
        const X = x + sign * dx, Y = y + sign * dy, Z = z + sign * dz;
        if (X < 0 || Y < 0 || Z < 0 || X >= n[0] || Y >= n[1] || Z >= n[2]) continue;
        const s = site[at(X, Y, Z)];
        if (s < 0 || s === best) continue;
        const d = d2(s, x, y, z);
        if (d < bd) { bd = d; best = s; }
      }
      site[c] = best;
    }
  };
  sweep(1);
  sweep(-1);
  for (let i = 0; i < out.length; ++i) {
    const x = Math.floor((map[i * 3] - lo[0]) / cell), y = Math.floor((map[i * 3 + 1] - lo[1]) / cell), z = Math.floor((map[i * 3 + 2] - lo[2]) / cell);
    if (x < 0 || y < 0 || z < 0 || x >= n[0] || y >= n[1] || z >= n[2]) continue;
    const s = site[at(x, y, z)];
    if (s < 0) continue;
    out[i] = Math.min(far, Math.hypot(map[i * 3] - robot[s * 3], map[i * 3 + 1] - robot[s * 3 + 1], map[i * 3 + 2] - robot[s * 3 + 2]));
  }
  return out;
}

// Padding level of a leaf: 0 for the map's own voxels (pruned ones may be larger), k for leaf / 2^k.
export function levelOf(size, leaf) {
  if (size >= leaf * 0.99) return 0;
  return Math.min(LEVEL_COLORS.length - 1, Math.round(Math.log2(leaf / size)));
}

// A sphere around rows of `stride` floats starting x y z (plus `pad`), without a per-row object.
function sphereOf(a, stride, pad = 0) {
  const lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
  for (let i = 0; i + 2 < a.length; i += stride)
    for (let k = 0; k < 3; ++k) { const v = a[i + k]; if (v < lo[k]) lo[k] = v; if (v > hi[k]) hi[k] = v; }
  if (lo[0] > hi[0]) return new THREE.Sphere(new THREE.Vector3(), 0);
  const box = new THREE.Box3(new THREE.Vector3(...lo), new THREE.Vector3(...hi));
  return new THREE.Sphere(box.getCenter(new THREE.Vector3()), box.getSize(new THREE.Vector3()).length() / 2 + pad);
}

// The box (world, base frame) around the rows that differ between two buffers: what a save changed, so the
// view redraws only that part of the screen; null when nothing changed. Rows come larger leaves first and, within
// a size, in the tree's order, so an edit changes a run of each size's rows: rows equal from either end of a
// size's rows are the same, what lies between is taken as changed (a superset, which is safe), in one pass.
function changedBox(before, after) {
  const S = VOXEL_STRIDE, box = new THREE.Box3(), v = new THREE.Vector3();
  const add = (a, o) => { const h = a[o + 3] / 2; box.expandByPoint(v.set(a[o] - h, a[o + 1] - h, a[o + 2] - h)); box.expandByPoint(v.set(a[o] + h, a[o + 1] + h, a[o + 2] + h)); };
  const same = (o, q) => before[o] === after[q] && before[o + 1] === after[q + 1] && before[o + 2] === after[q + 2] && before[o + 3] === after[q + 3] && before[o + 4] === after[q + 4];
  let i = 0, j = 0;
  while (i < before.length || j < after.length) {
    const size = Math.max(i < before.length ? before[i + 3] : -1, j < after.length ? after[j + 3] : -1);
    let ie = i, je = j;
    while (ie < before.length && before[ie + 3] === size) ie += S;
    while (je < after.length && after[je + 3] === size) je += S;
    let p = 0, q = 0;
    while (i + p < ie && j + p < je && same(i + p, j + p)) p += S;
    while (ie - q - S >= i + p && je - q - S >= j + p && same(ie - q - S, je - q - S)) q += S;
    for (let o = i + p; o < ie - q; o += S) add(before, o);
    for (let o = j + p; o < je - q; o += S) add(after, o);
    i = ie;
    j = je;
  }
  return box.isEmpty() ? null : box;
}

export class Layers {
  // still(obj): marks what a save leaves alone, for the view to draw once per camera pose (View.setStill).
  constructor(root, still = () => {}) {
    this.root = root;
    this.still = still;
    this.map = null;
    this.voxels = null;
    this.voxelData = null;
    this.robot = null;
    this.space = {};  // "free", "unknown": only for a ray-cast map
    this.coverage = new THREE.Group();  // the unseen cells and the standpoints, of a graph that measures coverage
    this.coverage.name = 'coverage';
    this.unseen = null;
    this.standpoints = null;
    root.add(this.coverage);
    this.hologram = new THREE.Group();
    this.hologram.matrixAutoUpdate = false;
    root.add(this.hologram);
    still(this.hologram);
  }

  // Coloured by height in the vertex shader: no per-point work in JavaScript, whatever the cloud's size. The rows
  // are shuffled once, so that the first MOVING_POINTS of them, drawn while the camera moves, are an even sample.
  // `colors` (0xRRGGBB per point, as floats) is the cloud's own colour where it has one: the "source" mode.
  setMap(xyz, colors = null) {
    if (this.map) { this.root.remove(this.map); this.map.geometry.dispose(); }
    const n = xyz.length / 3, order = shuffled(n), pos = new Float32Array(xyz.length);
    let zmin = Infinity, zmax = -Infinity;
    for (let i = 0; i < n; ++i) {
      const o = order[i] * 3;
      pos[i * 3] = xyz[o]; pos[i * 3 + 1] = xyz[o + 1]; pos[i * 3 + 2] = xyz[o + 2];
      if (xyz[o + 2] < zmin) zmin = xyz[o + 2];
      if (xyz[o + 2] > zmax) zmax = xyz[o + 2];
    }
    this.mapOrder = order;
    this.mapColors = colors;
    this.floorZ = floorOf(xyz);
    const g = new THREE.BufferGeometry();
    g.setAttribute('position', new THREE.BufferAttribute(pos, 3));
    g.setAttribute('tint', new THREE.BufferAttribute(new Uint8Array(n * 3), 3, true));
    g.boundingSphere = sphereOf(pos, 3);
    const mat = new THREE.PointsMaterial({ size: 0.007 * (this.pointScale ?? 1) });
    const uniforms = { zRange: { value: new THREE.Vector2(zmin, 1 / Math.max(1e-6, zmax - zmin)) }, tinted: { value: 0 } };
    mat.userData.uniforms = uniforms;
    mat.onBeforeCompile = (sh) => {  // blue-grey by height: apart from the voxels' warm shades
      Object.assign(sh.uniforms, uniforms);
      sh.vertexShader = 'uniform vec2 zRange;\nuniform float tinted;\nattribute vec3 tint;\nvarying vec3 vHeight;\n' + sh.vertexShader.replace('#include <begin_vertex>',
        '#include <begin_vertex>\nfloat t = clamp((position.z - zRange.x) * zRange.y, 0.0, 1.0);\n' +
        'vHeight = mix(vec3(0.35, 0.45, 0.62) + t * vec3(0.3, 0.35, 0.35), tint, tinted);');
      sh.fragmentShader = 'varying vec3 vHeight;\n' + sh.fragmentShader.replace('vec4 diffuseColor = vec4( diffuse, opacity );',
        'vec4 diffuseColor = vec4( vHeight, opacity );');
    };
    mat.clippingPlanes = this.clipPlanes ?? null;
    this.map = new THREE.Points(g, mat);
    this.map.name = 'map';
    this.map.visible = this.mapVisible ?? true;
    this.root.add(this.map);
    this.setColorMode(this.colorMode ?? 'height');
    this.still(this.map);
  }

  // height: in the shader; source: the cloud's own colours; distance: to the nearest robot point, red at the robot
  // through yellow to the height colours' blue-grey at NEAR and beyond. Returns false for a mode this map lacks.
  setColorMode(mode) {
    this.colorMode = mode;
    if (!this.map) return true;
    const g = this.map.geometry, tint = g.attributes.tint, u = this.map.material.userData.uniforms;
    const n = tint.count, c = tint.array;
    if (mode === 'source' && this.mapColors) {
      for (let i = 0; i < n; ++i) {
        const v = this.mapColors[this.mapOrder[i]];
        c[i * 3] = (v >> 16) & 255; c[i * 3 + 1] = (v >> 8) & 255; c[i * 3 + 2] = v & 255;
      }
    } else if (mode === 'distance' && this.robotXyz) {
      const d = robotDistances(g.attributes.position.array, this.robotXyz);
      const ramp = [[230, 40, 40], [250, 210, 60], [110, 135, 170]];  // at the robot, half way, NEAR
      for (let i = 0; i < n; ++i) {
        const t = (d[i] / NEAR) * 2, k = Math.min(1, Math.floor(t)), f = Math.min(1, t - k);
        for (let j = 0; j < 3; ++j) c[i * 3 + j] = ramp[k][j] + (ramp[k + 1][j] - ramp[k][j]) * f;
      }
    } else {
      u.tinted.value = 0;
      this.still(this.map);
      return mode === 'height';
    }
    tint.needsUpdate = true;
    u.tinted.value = 1;
    this.still(this.map);
    return true;
  }

  setPointScale(scale) {
    this.pointScale = scale;
    if (this.map) { this.map.material.size = 0.007 * scale; this.still(this.map); }
  }

  // While the camera moves only a sample of the map is drawn, its points larger to cover the same surface, a third
  // of the robot's points (both shuffled: a first part is an even sample), and the voxels without their padding
  // (most of their faces).
  setMoving(on) {
    this.moving = on;
    if (this.map) {
      const n = this.map.geometry.attributes.position.count, m = Math.min(n, MOVING_POINTS);
      this.map.geometry.setDrawRange(0, on ? m : Infinity);
      this.map.material.size = 0.007 * (this.pointScale ?? 1) * (on ? Math.min(2, Math.sqrt(n / m)) : 1);
    }
    if (this.robot?.isPoints) {
      const n = this.robot.geometry.attributes.position.count;
      this.robot.geometry.setDrawRange(0, on ? Math.ceil(n * MOVING_ROBOT) : Infinity);
    }
    this.showPadding(this.padding ?? true);
  }

  // The clip box's planes (null: none) on what it limits: the map, the voxels and free and unknown space.
  setClip(planes) {
    this.clipPlanes = planes;
    for (const o of [this.map, this.voxels, ...Object.values(this.space)]) if (o) { o.material.clippingPlanes = planes; o.material.needsUpdate = true; }
    if (this.boxMaterial) { this.boxMaterial.clippingPlanes = planes; this.boxMaterial.needsUpdate = true; }
    if (this.map) this.still(this.map);
  }

  // Rows of x y z size faces (a mask of the faces that can be seen, bit k: FACES[k]), the larger leaves first
  // (the server sends them so): the map's own voxels, then each padding level, so hiding the padding is a
  // shorter draw range. Only the visible faces are drawn, one quad each, into buffers that are kept and
  // rewritten in place (remade only when the voxels outgrow them): a software renderer's time goes by the
  // vertex, and the thin padding shells show one face in six.
  setVoxels(rows, leaf) {
    this.changed = this.voxelData ? changedBox(this.voxelData, rows) : null;
    const n = rows.length / VOXEL_STRIDE;
    let faces = 0;
    for (let i = 0; i < n; ++i) faces += BITS[rows[i * VOXEL_STRIDE + 4] & 63];
    let mesh = this.voxels;
    if (!mesh || mesh.userData.capacity < faces) {
      if (mesh) { this.root.remove(mesh); mesh.geometry.dispose(); }
      const cap = Math.max(64, Math.ceil(faces * 1.25)), g = new THREE.BufferGeometry();
      for (const name of ['position', 'normal', 'color'])
        g.setAttribute(name, new THREE.BufferAttribute(new Float32Array(cap * 12), 3).setUsage(THREE.DynamicDrawUsage));
      const idx = new Uint32Array(cap * 6);
      for (let f = 0; f < cap; ++f) idx.set([f * 4, f * 4 + 1, f * 4 + 2, f * 4, f * 4 + 2, f * 4 + 3], f * 6);
      g.setIndex(new THREE.BufferAttribute(idx, 1));
      mesh = new THREE.Mesh(g, this.boxMaterial ??= new THREE.MeshLambertMaterial({ vertexColors: true, clippingPlanes: this.clipPlanes ?? null }));
      mesh.name = 'voxels';
      mesh.userData.capacity = cap;
      mesh.visible = this.voxels ? this.voxels.visible : true;
      this.root.add(mesh);
      this.voxels = mesh;
    }
    const g = mesh.geometry, P = g.attributes.position.array, N = g.attributes.normal.array, C = g.attributes.color.array;
    const rgb = LEVEL_COLORS.map((h) => new THREE.Color().setHex(h).toArray());
    this.faceVoxel = new Uint32Array(faces);
    let f = 0, own = 0;
    this.levels = new Set();
    for (let i = 0; i < n; ++i) {
      const o = i * VOXEL_STRIDE, x = rows[o], y = rows[o + 1], z = rows[o + 2], size = rows[o + 3], mask = rows[o + 4];
      const h = size * 0.47;  // a small gap shows each voxel's extent
      const col = rgb[levelOf(size, leaf)];
      this.levels.add(levelOf(size, leaf));
      for (let k = 0; k < 6; ++k) {
        if (!(mask & (1 << k))) continue;
        const q = QUADS[k], nrm = FACES[k];
        for (let c = 0; c < 4; ++c) {
          const v = (f * 4 + c) * 3;
          P[v] = x + q[c][0] * h; P[v + 1] = y + q[c][1] * h; P[v + 2] = z + q[c][2] * h;
          N[v] = nrm[0]; N[v + 1] = nrm[1]; N[v + 2] = nrm[2];
          C[v] = col[0]; C[v + 1] = col[1]; C[v + 2] = col[2];
        }
        this.faceVoxel[f++] = i;
      }
      if (levelOf(size, leaf) === 0) own = f;
    }
    for (const name of ['position', 'normal', 'color']) {
      const a = g.attributes[name];
      a.clearUpdateRanges();
      a.addUpdateRange(0, faces * 12);
      a.needsUpdate = true;
    }
    g.boundingSphere = sphereOf(rows, VOXEL_STRIDE, 0.05);
    g.boundingBox = null;
    this.faces = faces;
    this.ownFaces = own;
    this.voxelData = rows;
    this.showPadding(this.padding ?? true);
  }

  showPadding(on) {
    this.padding = on;
    if (this.voxels) this.voxels.geometry.setDrawRange(0, (on && !this.moving ? this.faces : this.ownFaces) * 6);
  }

  // The voxel a ray hit on the voxel mesh: its row's size.
  voxelSize(hit) { return this.voxelData[this.faceVoxel[Math.floor(hit.faceIndex / 2)] * VOXEL_STRIDE + 3]; }

  // Free or unknown cells of a ray-cast map (x y z of cell centres at the map's leaf) as translucent points
  // about a cell wide: one vertex per cell, drawn without depth writes so what is behind still shows.
  // cellmap live: the cells the walk's frames reached since the last pass, which the next pass's workspace will
  // hold (cleaned and padded): drawn as bright points over the voxels, shown and hidden with them.
  setMarks(xyz, leaf) {
    const old = this.marks;
    if (old) { this.root.remove(old); old.geometry.dispose(); }
    this.marks = null;
    if (!xyz.length) return;
    const g = new THREE.BufferGeometry();
    g.setAttribute('position', new THREE.BufferAttribute(xyz, 3));
    g.boundingSphere = sphereOf(xyz, 3, leaf);
    const pts = new THREE.Points(g, new THREE.PointsMaterial({ size: leaf * 0.8, color: 0x40e0c0, clippingPlanes: this.clipPlanes ?? null }));
    pts.name = 'marks';
    pts.visible = this.voxels ? this.voxels.visible : true;
    this.marks = pts;
    this.root.add(pts);
  }

  setSpace(name, xyz, leaf) {
    const old = this.space[name];
    if (old) { this.root.remove(old); old.geometry.dispose(); }
    const g = new THREE.BufferGeometry();
    g.setAttribute('position', new THREE.BufferAttribute(xyz, 3));
    g.boundingSphere = sphereOf(xyz, 3, leaf);
    const mat = new THREE.PointsMaterial({ size: leaf * 0.6, color: SPACE_COLORS[name], transparent: true, opacity: 0.3, depthWrite: false,
      clippingPlanes: this.clipPlanes ?? null });
    const pts = new THREE.Points(g, mat);
    pts.name = name;
    pts.visible = old ? old.visible : false;
    this.space[name] = pts;
    this.root.add(pts);
  }

  // The unseen surface cells (x y z of their centres, base frame) as red points a fixed number of pixels wide,
  // drawn over everything: what is unseen is mostly behind something (the far side of a box, under the table).
  setUnseen(xyz) {
    if (this.unseen) { this.coverage.remove(this.unseen); this.unseen.geometry.dispose(); }
    const g = new THREE.BufferGeometry();
    g.setAttribute('position', new THREE.BufferAttribute(xyz, 3));
    g.boundingSphere = sphereOf(xyz, 3, 0.1);
    this.unseen = new THREE.Points(g, new THREE.PointsMaterial({ size: UNSEEN_PIXELS, sizeAttenuation: false, color: UNSEEN_COLOR,
      depthTest: false, depthWrite: false }));
    this.unseen.renderOrder = 10;
    this.unseen.name = 'unseen';
    this.coverage.add(this.unseen);
  }

  // Where to stand (rows x y z of the eye, then the unit direction to look): an arrow from the eye the way to
  // look, and a line down from the eye to the floor of the base frame (z 0), where the person stands.
  setStandpoints(rows) {
    if (this.standpoints) {
      this.coverage.remove(this.standpoints);
      this.standpoints.traverse((o) => { o.geometry?.dispose(); o.material?.dispose(); });
    }
    this.standpoints = new THREE.Group();
    this.standpoints.name = 'standpoints';
    const stands = [];
    for (let i = 0; i + 5 < rows.length; i += 6) {
      const eye = new THREE.Vector3(rows[i], rows[i + 1], rows[i + 2]);
      const dir = new THREE.Vector3(rows[i + 3], rows[i + 4], rows[i + 5]).normalize();
      this.standpoints.add(new THREE.ArrowHelper(dir, eye, 0.6, STANDPOINT_COLOR, 0.18, 0.12));
      stands.push(eye.x, eye.y, eye.z, eye.x, eye.y, 0);
    }
    const legs = new THREE.BufferGeometry();
    legs.setAttribute('position', new THREE.BufferAttribute(new Float32Array(stands), 3));
    this.standpoints.add(new THREE.LineSegments(legs, new THREE.LineBasicMaterial({ color: STANDPOINT_COLOR })));
    this.coverage.add(this.standpoints);
  }

  showCoverage(on) { this.coverage.visible = on; }

  // The robot at the registered pose, drawn twice: where nothing is in front of it, solid; and over everything,
  // faint (the voxels it stands in or behind hide it otherwise: the paper's AR view is the robot over the voxels).
  // Its surface (setRobotMesh: the model's triangles) when the graph wires the model into the registration, else
  // its sampled points (setRobot), a fixed number of pixels wide so that they read at any distance. The seed
  // hologram is the same in cyan, translucent, where the seed file put the robot. The points are kept either way:
  // the map's "distance to the robot" colours are measured to them.
  setRobot(xyz, seedInBase) {
    this.robotXyz = xyz;
    this.robotPoints = null;
    if (xyz) {
      const order = shuffled(xyz.length / 3), pos = new Float32Array(xyz.length);
      for (let i = 0; i < order.length; ++i) pos.set(xyz.subarray(order[i] * 3, order[i] * 3 + 3), i * 3);
      const g = new THREE.BufferGeometry();
      g.setAttribute('position', new THREE.BufferAttribute(pos, 3));
      this.robotPoints = g;
    }
    this.buildRobot(seedInBase);
    if (this.colorMode === 'distance') this.setColorMode('distance');
  }

  // Rows of 9 floats: a triangle's three corners in the base frame. null: no model, the points are drawn.
  setRobotMesh(tris, seedInBase) {
    this.robotTriangles = null;
    if (tris && tris.length) {
      const g = new THREE.BufferGeometry();
      g.setAttribute('position', new THREE.BufferAttribute(tris, 3));
      g.computeVertexNormals();  // unindexed: each triangle's own normal, the shapes' edges kept sharp
      this.robotTriangles = g;
    }
    this.buildRobot(seedInBase);
  }

  buildRobot(seedInBase) {
    for (const o of [this.robot, this.robotGhost]) if (o) this.root.remove(o);
    this.hologram.clear();
    this.robot = this.robotGhost = null;
    const g = this.robotTriangles ?? this.robotPoints;
    if (!g) return;
    g.computeBoundingBox();
    g.computeBoundingSphere();
    this.robotBox = g.boundingBox.clone();
    // The faint copy is drawn in every frame (after the voxels, not with the still layers).
    const ghost = new THREE.BufferGeometry();
    ghost.setAttribute('position', g.attributes.position);
    if (g.attributes.normal) ghost.setAttribute('normal', g.attributes.normal);
    ghost.boundingSphere = g.boundingSphere;
    const faint = { transparent: true, depthTest: false, depthWrite: false };
    if (this.robotTriangles) {
      // Lit, with a glow of its own colour so that no side of it turns dark; the seed's surface seen through.
      const lit = (o) => new THREE.MeshLambertMaterial({ color: ROBOT_COLOR, emissive: ROBOT_COLOR, emissiveIntensity: 0.35, side: THREE.DoubleSide, ...o });
      this.robot = new THREE.Mesh(g, lit({}));
      this.robotGhost = new THREE.Mesh(ghost, lit({ ...faint, opacity: 0.55, side: THREE.FrontSide }));
      this.hologram.add(new THREE.Mesh(g, new THREE.MeshLambertMaterial({ color: SEED_COLOR, emissive: SEED_COLOR, emissiveIntensity: 0.3,
        transparent: true, opacity: 0.35, depthWrite: false })));
    } else {
      // A third of the points (shuffled, an even sample) keeps the faint copy's cost off a voxel edit's frame.
      ghost.setDrawRange(0, Math.ceil(g.attributes.position.count * GHOST_SHARE));
      this.robot = new THREE.Points(g, new THREE.PointsMaterial({ size: 3, sizeAttenuation: false, color: ROBOT_COLOR }));
      this.robotGhost = new THREE.Points(ghost, new THREE.PointsMaterial({ size: 2, sizeAttenuation: false, color: ROBOT_COLOR, ...faint, opacity: 0.45 }));
      this.hologram.add(new THREE.Points(g, new THREE.PointsMaterial({ size: 2, sizeAttenuation: false, color: SEED_COLOR, transparent: true, opacity: 0.6 })));
    }
    this.robot.name = 'robot';
    this.robotGhost.name = 'robot (through the voxels)';
    this.robotGhost.renderOrder = 10;  // after the voxels and zones
    this.robot.visible = this.robotGhost.visible = this.hologram.visible;
    this.root.add(this.robot, this.robotGhost);
    this.still(this.robot);
    this.still(this.hologram);
    if (seedInBase) this.setHologram(new THREE.Matrix4().fromArray(seedInBase));
  }

  showRobot(on) {
    for (const o of [this.robot, this.robotGhost, this.hologram]) if (o) o.visible = on;
  }

  setHologram(matrix) {
    if (this.hologram.matrix.equals(matrix)) return;
    this.hologram.matrix.copy(matrix);
    this.hologram.matrixWorldNeedsUpdate = true;
    this.still(this.hologram);
  }
}
