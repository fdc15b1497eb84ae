// The peer page of the page-weight and first-frame budgets: three.js showing one lit airplane-like mesh
// with axes, as the slerp demo does (WebGLRenderer; three's default).
import { AmbientLight, AxesHelper, BoxGeometry, ConeGeometry, DirectionalLight, Group, Mesh, MeshLambertMaterial, PerspectiveCamera, Quaternion, Scene, WebGLRenderer } from 'three';

const renderer = new WebGLRenderer({ antialias: true });
renderer.setSize(window.innerWidth, window.innerHeight);
document.body.append(renderer.domElement);
const scene = new Scene();
const camera = new PerspectiveCamera(40, window.innerWidth / window.innerHeight, 0.05, 200);
camera.position.set(3.6, 2.2, 4.4);
camera.lookAt(0, 0, 0);
scene.add(new AmbientLight(0xffffff, 0.4));
const sun = new DirectionalLight(0xffffff, 1.2);
sun.position.set(0.45, 0.8, 0.55);
scene.add(sun);
const plane = new Group();
const part = (w, h, d, x, y, z, color) => {
  const m = new Mesh(new BoxGeometry(w, h, d), new MeshLambertMaterial({ color }));
  m.position.set(x, y, z);
  plane.add(m);
};
part(0.26, 0.26, 1.8, 0, 0, -0.1, 0xc8ccd6);
part(2.1, 0.06, 0.5, 0, 0, 0.03, 0x8c99ad);
part(0.9, 0.05, 0.28, 0, 0, -0.86, 0x8c99ad);
part(0.05, 0.49, 0.34, 0, 0.37, -0.83, 0xf2b30d);
const nose = new Mesh(new ConeGeometry(0.13, 0.45, 4), new MeshLambertMaterial({ color: 0xf26605 }));
nose.rotation.x = Math.PI / 2;
nose.position.z = 1.02;
plane.add(nose);
plane.add(new AxesHelper(1.7));
plane.quaternion.copy(new Quaternion().setFromAxisAngle({ x: 0, y: 1, z: 0 }, 0.6));
scene.add(plane);
scene.add(new AxesHelper(2.4));
renderer.render(scene, camera);
performance.mark('first-frame');
document.body.dataset.ready = 'true';
