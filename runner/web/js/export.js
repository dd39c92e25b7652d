// The map's points inside the clip box as a PLY file the page makes itself (no server round trip): binary
// little-endian float32 x y z in the robot base frame, as PCL's pcl_ply2pcd and cellmap's own cloud reader read it.

// The points of xyz (x y z rows) inside box ({min, max}, faces included).
export function pointsInside(xyz, box) {
  const keep = [];
  for (let i = 0; i + 2 < xyz.length; i += 3) {
    let inside = true;
    for (let k = 0; k < 3 && inside; ++k) inside = xyz[i + k] >= box.min[k] && xyz[i + k] <= box.max[k];
    if (inside) keep.push(xyz[i], xyz[i + 1], xyz[i + 2]);
  }
  return new Float32Array(keep);
}

// A binary little-endian PLY of x y z rows; `comment` goes into the header (one line).
export function plyBytes(xyz, comment) {
  const n = xyz.length / 3;
  const header = new TextEncoder().encode(['ply', 'format binary_little_endian 1.0', `comment ${comment.replace(/\s+/g, ' ')}`,
    `element vertex ${n}`, 'property float x', 'property float y', 'property float z', 'end_header', ''].join('\n'));
  const out = new Uint8Array(header.length + n * 12), data = new DataView(out.buffer, header.length);
  out.set(header);
  for (let i = 0; i < xyz.length; ++i) data.setFloat32(i * 4, xyz[i], true);
  return out;
}
