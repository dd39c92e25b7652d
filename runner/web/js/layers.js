// What the graph computed: the map cloud, the workspace voxels (a shade per padding level), the robot at the
// registered pose (the base frame's origin) and the seed hologram.
import * as THREE from 'three';

export const LEVEL_COLORS = [0xe8743b, 0xf2a65a, 0xf7cd8c, 0xfbe3bd, 0xfdf0dc];

// Padding level of a leaf: 0 for the map's own voxels (pruned ones may be larger), k for leaf / 2^k.
export function levelOf(size, leaf) {
  if (size >= leaf * 0.99) return 0;
  return Math.min(LEVEL_COLORS.length - 1, Math.round(Math.log2(leaf / size)));
}

export class Layers {
  constructor(root) {
    this.root = root;
    this.map = null;
    this.voxels = null;
    this.voxelData = null;
    this.robot = null;
    this.hologram = new THREE.Group();
    this.hologram.matrixAutoUpdate = false;
    root.add(this.hologram);
  }

  setMap(xyz) {
    if (this.map) { this.root.remove(this.map); this.map.geometry.dispose(); }
    const n = xyz.length / 3;
    let zmin = Infinity, zmax = -Infinity;
    for (let i = 2; i < xyz.length; i += 3) { zmin = Math.min(zmin, xyz[i]); zmax = Math.max(zmax, xyz[i]); }
    const span = Math.max(1e-6, zmax - zmin);
    const col = new Float32Array(n * 3);
    for (let i = 0; i < n; ++i) {  // blue-grey by height: apart from the voxels' warm shades
      const t = (xyz[i * 3 + 2] - zmin) / span;
      col[i * 3] = 0.35 + 0.3 * t; col[i * 3 + 1] = 0.45 + 0.35 * t; col[i * 3 + 2] = 0.62 + 0.35 * t;
    }
    const g = new THREE.BufferGeometry();
    g.setAttribute('position', new THREE.BufferAttribute(xyz, 3));
    g.setAttribute('color', new THREE.BufferAttribute(col, 3));
    this.map = new THREE.Points(g, new THREE.PointsMaterial({ size: 0.007, vertexColors: true }));
    this.map.name = 'map';
    this.root.add(this.map);
  }

  // rows of x y z size
  setVoxels(rows, leaf) {
    if (this.voxels) { this.root.remove(this.voxels); this.voxels.geometry.dispose(); this.voxels.dispose(); }
    // The map's own voxels first, then the padding, so that hiding the padding is a shorter instance count.
    const n = rows.length / 4;
    const order = [...Array(n).keys()].sort((a, b) => rows[b * 4 + 3] - rows[a * 4 + 3]);
    const sorted = new Float32Array(rows.length);
    order.forEach((k, i) => sorted.set(rows.subarray(k * 4, k * 4 + 4), i * 4));
    rows = sorted;
    this.ownVoxels = order.filter((k, i) => levelOf(rows[i * 4 + 3], leaf) === 0).length;
    const mesh = new THREE.InstancedMesh(new THREE.BoxGeometry(1, 1, 1), new THREE.MeshLambertMaterial(), Math.max(1, n));
    mesh.count = n;
    const m = new THREE.Matrix4(), c = new THREE.Color(), q = new THREE.Quaternion();
    const p = new THREE.Vector3(), s = new THREE.Vector3();
    for (let i = 0; i < n; ++i) {
      const size = rows[i * 4 + 3];
      p.set(rows[i * 4], rows[i * 4 + 1], rows[i * 4 + 2]);
      s.setScalar(size * 0.94);  // a small gap shows each voxel's extent
      mesh.setMatrixAt(i, m.compose(p, q, s));
      mesh.setColorAt(i, c.setHex(LEVEL_COLORS[levelOf(size, leaf)]));
    }
    mesh.instanceMatrix.needsUpdate = true;
    if (mesh.instanceColor) mesh.instanceColor.needsUpdate = true;
    mesh.computeBoundingSphere();
    mesh.name = 'voxels';
    this.voxels = mesh;
    this.voxelData = rows;
    this.root.add(mesh);
  }

  showPadding(on) { if (this.voxels) this.voxels.count = on ? this.voxelData.length / 4 : this.ownVoxels; }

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
    this.hologram.add(new THREE.Points(g, new THREE.PointsMaterial({ size: 0.008, color: 0x39d0e0, transparent: true, opacity: 0.55 })));
    if (seedInBase) this.setHologram(new THREE.Matrix4().fromArray(seedInBase));
  }

  setHologram(matrix) {
    this.hologram.matrix.copy(matrix);
    this.hologram.matrixWorldNeedsUpdate = true;
  }
}
