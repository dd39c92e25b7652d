// "Enter AR" where the browser offers immersive-ar (the HoloLens 2's Edge does): tap to put the robot's base
// where the hit test finds a surface; each further tap there turns the cell by the hand's twist since the last
// tap. The desktop page is the product; this is an addition.
import * as THREE from 'three';

export async function setupAR(app) {
  if (!navigator.xr || !(await navigator.xr.isSessionSupported('immersive-ar').catch(() => false))) return;
  const button = document.getElementById('enter-ar');
  button.hidden = false;
  const { renderer, scene, camera, cell } = app.view;
  button.onclick = async () => {
    const session = await navigator.xr.requestSession('immersive-ar', { requiredFeatures: ['hit-test'], optionalFeatures: ['local-floor'] });
    renderer.xr.enabled = true;
    renderer.xr.setReferenceSpaceType('local');
    await renderer.xr.setSession(session);
    const viewer = await session.requestReferenceSpace('viewer');
    const source = await session.requestHitTestSource({ space: viewer });
    const base = new THREE.Matrix4().makeRotationX(-Math.PI / 2);  // the cell is z up, WebXR y up
    cell.matrixAutoUpdate = false;
    cell.matrix.copy(base);
    let hit = null, yaw = 0, lastYaw = null;
    const controller = renderer.xr.getController(0);
    scene.add(controller);
    controller.addEventListener('select', () => {
      const e = new THREE.Euler().setFromQuaternion(controller.quaternion, 'YXZ');
      if (lastYaw !== null) yaw += e.y - lastYaw;
      lastYaw = e.y;
      if (!hit) return;
      const place = new THREE.Matrix4().setPosition(new THREE.Vector3().setFromMatrixPosition(hit));
      cell.matrix.copy(place.multiply(new THREE.Matrix4().makeRotationY(yaw)).multiply(base));
      cell.matrixWorldNeedsUpdate = true;
    });
    renderer.setAnimationLoop((t, frame) => {
      const hits = frame ? frame.getHitTestResults(source) : [];
      const ref = renderer.xr.getReferenceSpace();
      if (hits.length) hit = new THREE.Matrix4().fromArray(hits[0].getPose(ref).transform.matrix);
      renderer.render(scene, camera);
    });
    session.addEventListener('end', () => {
      renderer.setAnimationLoop(null);
      renderer.xr.enabled = false;
      cell.matrixAutoUpdate = true;
      cell.matrix.identity();
      app.view.resize();
    });
  };
}
