// The edits as the file holds them (added voxels and filled boxes green, removed and cleared red), the box being
// dragged, and the measuring line.
import * as THREE from 'three';

const ADD = 0x5be37d, REMOVE = 0xff5a5a, CLIP = 0xe0e6ee;

function wireBox(min, max, color, fill) {
  const size = new THREE.Vector3(...max).sub(new THREE.Vector3(...min));
  const g = new THREE.BoxGeometry(Math.max(size.x, 1e-3), Math.max(size.y, 1e-3), Math.max(size.z, 1e-3));
  const obj = new THREE.Group();
  obj.add(new THREE.LineSegments(new THREE.EdgesGeometry(g), new THREE.LineBasicMaterial({ color })));
  if (fill) obj.add(new THREE.Mesh(g, new THREE.MeshBasicMaterial({ color, transparent: true, opacity: 0.25, depthWrite: false })));
  obj.position.set(...new THREE.Vector3(...min).add(size.clone().multiplyScalar(0.5)).toArray());
  return obj;
}

export class Overlay {
  constructor(root) {
    this.edits = new THREE.Group();
    this.edits.name = 'edits';
    this.preview = new THREE.Group();
    this.measure = new THREE.Group();
    this.clip = new THREE.Group();
    root.add(this.edits, this.preview, this.measure, this.clip);
  }

  showEdits(edits, leaf) {
    this.edits.clear();
    const h = leaf / 2;
    for (const e of edits) {
      if (e.op === 'add' || e.op === 'remove') {
        const [x, y, z] = e.at;
        this.edits.add(wireBox([x - h, y - h, z - h], [x + h, y + h, z + h], e.op === 'add' ? ADD : REMOVE, e.op === 'add'));
      } else if (e.op === 'fill_box' || e.op === 'clear_box') {
        this.edits.add(wireBox(e.min, e.max, e.op === 'fill_box' ? ADD : REMOVE, false));
      } else if (e.op === 'move') {
        this.edits.add(wireBox(e.to.map((v) => v - h), e.to.map((v) => v + h), ADD, true));
      }
    }
  }

  showBox(min, max, fill) {
    this.preview.clear();
    if (min) this.preview.add(wireBox(min, max, fill ? ADD : REMOVE, true));
  }

  showClip(box) {
    this.clip.clear();
    if (box) this.clip.add(wireBox(box.min, box.max, CLIP, false));
  }

  showMeasure(points) {
    this.measure.clear();
    const mat = new THREE.MeshBasicMaterial({ color: 0xffee58 });
    for (const p of points) {
      const s = new THREE.Mesh(new THREE.SphereGeometry(0.012, 12, 8), mat);
      s.position.copy(p);
      this.measure.add(s);
    }
    if (points.length === 2)
      this.measure.add(new THREE.Line(new THREE.BufferGeometry().setFromPoints(points), new THREE.LineBasicMaterial({ color: 0xffee58 })));
  }
}
