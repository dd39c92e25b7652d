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
export const SPACE_COLORS = { free: 0x4fd1a0, unknown: 0xb07ae0 };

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
    this.hologram = new THREE.Group();
    this.hologram.matrixAutoUpdate = false;
    root.add(this.hologram);
    still(this.hologram);
  }

  // Coloured by height in the vertex shader: no per-point work in JavaScript, whatever the cloud's size.
  setMap(xyz) {
    if (this.map) { this.root.remove(this.map); this.map.geometry.dispose(); }
    let zmin = Infinity, zmax = -Infinity;
    for (let i = 2; i < xyz.length; i += 3) { const z = xyz[i]; if (z < zmin) zmin = z; if (z > zmax) zmax = z; }
    const g = new THREE.BufferGeometry();
    g.setAttribute('position', new THREE.BufferAttribute(xyz, 3));
    g.boundingSphere = sphereOf(xyz, 3);
    const mat = new THREE.PointsMaterial({ size: 0.007 });
    mat.onBeforeCompile = (sh) => {  // blue-grey by height: apart from the voxels' warm shades
      sh.uniforms.zRange = { value: new THREE.Vector2(zmin, 1 / Math.max(1e-6, zmax - zmin)) };
      sh.vertexShader = 'uniform vec2 zRange;\nvarying vec3 vHeight;\n' + sh.vertexShader.replace('#include <begin_vertex>',
        '#include <begin_vertex>\nfloat t = clamp((position.z - zRange.x) * zRange.y, 0.0, 1.0);\nvHeight = vec3(0.35, 0.45, 0.62) + t * vec3(0.3, 0.35, 0.35);');
      sh.fragmentShader = 'varying vec3 vHeight;\n' + sh.fragmentShader.replace('vec4 diffuseColor = vec4( diffuse, opacity );',
        'vec4 diffuseColor = vec4( vHeight, opacity );');
    };
    this.map = new THREE.Points(g, mat);
    this.map.name = 'map';
    this.root.add(this.map);
    this.still(this.map);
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
      mesh = new THREE.Mesh(g, this.boxMaterial ??= new THREE.MeshLambertMaterial({ vertexColors: true }));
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
    for (let i = 0; i < n; ++i) {
      const o = i * VOXEL_STRIDE, x = rows[o], y = rows[o + 1], z = rows[o + 2], size = rows[o + 3], mask = rows[o + 4];
      const h = size * 0.47;  // a small gap shows each voxel's extent
      const col = rgb[levelOf(size, leaf)];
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
    if (this.voxels) this.voxels.geometry.setDrawRange(0, (on ? this.faces : this.ownFaces) * 6);
  }

  // The voxel a ray hit on the voxel mesh: its row's size.
  voxelSize(hit) { return this.voxelData[this.faceVoxel[Math.floor(hit.faceIndex / 2)] * VOXEL_STRIDE + 3]; }

  // Free or unknown cells of a ray-cast map (x y z of cell centres at the map's leaf) as translucent points
  // about a cell wide: one vertex per cell, drawn without depth writes so what is behind still shows.
  setSpace(name, xyz, leaf) {
    const old = this.space[name];
    if (old) { this.root.remove(old); old.geometry.dispose(); }
    const g = new THREE.BufferGeometry();
    g.setAttribute('position', new THREE.BufferAttribute(xyz, 3));
    g.boundingSphere = sphereOf(xyz, 3, leaf);
    const mat = new THREE.PointsMaterial({ size: leaf * 0.6, color: SPACE_COLORS[name], transparent: true, opacity: 0.3, depthWrite: false });
    const pts = new THREE.Points(g, mat);
    pts.name = name;
    pts.visible = old ? old.visible : false;
    this.space[name] = pts;
    this.root.add(pts);
  }

  // The robot's sampled surface at the registered pose, and a copy as the seed hologram.
  setRobot(xyz, seedInBase) {
    if (this.robot) { this.root.remove(this.robot); this.robot.geometry.dispose(); }
    this.hologram.clear();
    if (!xyz) return;
    const g = new THREE.BufferGeometry();
    g.setAttribute('position', new THREE.BufferAttribute(xyz, 3));
    this.robot = new THREE.Points(g, new THREE.PointsMaterial({ size: 0.012, color: 0xb98cff }));
    this.robot.name = 'robot';
    this.root.add(this.robot);
    this.still(this.robot);
    this.hologram.add(new THREE.Points(g, new THREE.PointsMaterial({ size: 0.008, color: 0x39d0e0, transparent: true, opacity: 0.55 })));
    this.still(this.hologram);
    if (seedInBase) this.setHologram(new THREE.Matrix4().fromArray(seedInBase));
  }

  setHologram(matrix) {
    if (this.hologram.matrix.equals(matrix)) return;
    this.hologram.matrix.copy(matrix);
    this.hologram.matrixWorldNeedsUpdate = true;
    this.still(this.hologram);
  }
}
