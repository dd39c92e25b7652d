// Zones as translucent shapes coloured by kind, built from the zone file's own fields (the zones format of docs/editor.md).
import * as THREE from 'three';

export const KIND_COLORS = { keep_out: 0xe53935, reduced_speed: 0xfb8c00, allowed_contact: 0x43a047, monitoring: 0x1e88e5 };
export const KINDS = Object.keys(KIND_COLORS);

function geometryOf(z) {
  switch (z.shape) {
    case 'box': return new THREE.BoxGeometry(...(z.size || [0.2, 0.2, 0.2]));
    case 'sphere': return new THREE.SphereGeometry(z.radius || 0.1, 24, 16);
    case 'cylinder': return new THREE.CylinderGeometry(z.radius || 0.1, z.radius || 0.1, z.height || 0.2, 32).rotateX(Math.PI / 2);
    case 'prism': {
      const s = new THREE.Shape((z.polygon || []).map(([x, y]) => new THREE.Vector2(x, y)));
      const g = new THREE.ExtrudeGeometry(s, { depth: (z.z_max ?? 1) - (z.z_min ?? 0), bevelEnabled: false });
      return g.translate(0, 0, z.z_min ?? 0);
    }
    case 'half_space': return new THREE.PlaneGeometry(4, 4);
    default: return null;
  }
}

// The half-space's plane at normal * offset, facing along the normal.
function placeHalfSpace(obj, z) {
  const n = new THREE.Vector3(...(z.normal || [0, 0, 1])).normalize();
  obj.quaternion.setFromUnitVectors(new THREE.Vector3(0, 0, 1), n);
  obj.position.copy(n.clone().multiplyScalar(z.offset || 0));
}

export class ZoneLayer {
  constructor(root) {
    this.group = new THREE.Group();
    this.group.name = 'zones';
    root.add(this.group);
    this.objects = new Map();  // name -> Object3D
  }

  build(zones, selected) {
    for (const o of this.objects.values()) o.traverse((c) => c.geometry && c.geometry.dispose());
    this.group.clear();
    this.objects.clear();
    for (const z of zones) {
      const g = geometryOf(z);
      if (!g) continue;
      const color = KIND_COLORS[z.kind] ?? 0x999999;
      const big = z.kind === 'monitoring' || z.shape === 'half_space';
      const sel = z.name === selected;
      const mesh = new THREE.Mesh(g, new THREE.MeshBasicMaterial({ color, transparent: true, opacity: sel ? 0.35 : big ? 0.06 : 0.2,
        depthWrite: false, side: THREE.DoubleSide }));
      mesh.add(new THREE.LineSegments(new THREE.EdgesGeometry(g), new THREE.LineBasicMaterial({ color: sel ? 0xffffff : color })));
      const obj = new THREE.Group();
      obj.add(mesh);
      obj.userData.zone = z.name;
      mesh.userData.zone = z.name;
      if (z.shape === 'half_space') placeHalfSpace(obj, z);
      else {
        obj.position.set(...(z.position || [0, 0, 0]));
        if (z.orientation) obj.quaternion.set(...z.orientation);
      }
      this.group.add(obj);
      this.objects.set(z.name, obj);
    }
  }

  // The zone under the ray, preferring small ones over the cell area around everything.
  pick(raycaster) {
    const hits = raycaster.intersectObjects(this.group.children, true).filter((h) => h.object.isMesh);
    if (!hits.length) return null;
    hits.sort((a, b) => (a.object.geometry.boundingSphere?.radius ?? 0) - (b.object.geometry.boundingSphere?.radius ?? 0));
    return hits[0].object.userData.zone;
  }
}
