// The three.js stage: renderer, perspective camera with orbit controls, lights, the floor grid, the stereo
// camera rig drawn at its place (the left camera is the world origin, see protocol.js), preset views (camera,
// side, top) and a follow mode that keeps the athlete in the middle. Renders only when something changed, so an
// idle page costs nothing.
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';

const kBackground = 0x6b7580;  // mid grey: the black and the white end of the trail both show
const kDefaultDepthM = 3.5;     // where the athlete is assumed until one is seen
const kDefaultFloorM = -1.2;    // floor height below the camera until the feet are seen
const kFrustumDepthM = 0.6;

export class Stage {
  constructor(container) {
    this.container = container;
    this.renderer = new THREE.WebGLRenderer({ antialias: true, powerPreference: 'high-performance' });
    this.renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, 2));
    container.append(this.renderer.domElement);

    this.scene = new THREE.Scene();
    this.scene.background = new THREE.Color(kBackground);
    this.camera = new THREE.PerspectiveCamera(50, 1, 0.05, 100);
    this.controls = new OrbitControls(this.camera, this.renderer.domElement);
    this.controls.enableDamping = false;
    this.controls.addEventListener('change', () => { this.dirty = true; });
    this.controls.addEventListener('start', () => { this.userMoved = true; });
    this.userMoved = false;
    this.framed = false;

    this.scene.add(new THREE.HemisphereLight(0xffffff, 0x404040, 2.2));
    const sun = new THREE.DirectionalLight(0xffffff, 1.6);
    sun.position.set(2, 5, 3);
    this.scene.add(sun);

    this.floorY = kDefaultFloorM;
    this.grid = new THREE.GridHelper(20, 40, 0x2b3036, 0x4d5560);  // 0.5 m squares
    this.grid.position.set(0, this.floorY, -kDefaultDepthM);
    this.scene.add(this.grid);

    this.rig = new THREE.Group();
    this.scene.add(this.rig);
    this.follow = false;
    this.followPoint = new THREE.Vector3(0, this.floorY + 0.9, -kDefaultDepthM);
    this.dirty = true;

    this.resizeObserver = new ResizeObserver(() => this.resize());
    this.resizeObserver.observe(container);
    this.resize();
    this.setView('three-quarter');
    this.framed = false;
  }

  resize() {
    const width = Math.max(1, this.container.clientWidth);
    const height = Math.max(1, this.container.clientHeight);
    this.renderer.setSize(width, height, false);
    this.camera.aspect = width / height;
    this.camera.updateProjectionMatrix();
    this.dirty = true;
  }

  // The stereo camera from hello.calibration: a body spanning the baseline, two lenses, and the left camera's
  // viewing frustum out to kFrustumDepthM.
  setRig(calibration) {
    for (const child of [...this.rig.children]) {
      this.rig.remove(child);
      child.geometry?.dispose();
      child.material?.dispose();
    }
    const baseline = calibration.baseline_m;
    const body = new THREE.Mesh(new THREE.BoxGeometry(baseline + 0.06, 0.04, 0.035),
                                new THREE.MeshLambertMaterial({ color: 0x20242a }));
    body.position.set(baseline / 2, 0, 0.02);
    this.rig.add(body);
    const lensGeometry = new THREE.CylinderGeometry(0.014, 0.014, 0.02, 16).rotateX(Math.PI / 2);
    for (const x of [0, baseline]) {
      const lens = new THREE.Mesh(lensGeometry, new THREE.MeshLambertMaterial({ color: 0x8fd3ff }));
      lens.position.set(x, 0, -0.005);
      this.rig.add(lens);
    }
    const [width, height] = calibration.image_size;
    const f = calibration.focal_px;
    const corner = (u, v) => new THREE.Vector3((u - calibration.cx) / f * kFrustumDepthM,
                                               -(v - calibration.cy) / f * kFrustumDepthM, -kFrustumDepthM);
    const corners = [corner(0, 0), corner(width, 0), corner(width, height), corner(0, height)];
    const origin = new THREE.Vector3();
    const points = [];
    for (let i = 0; i < 4; i += 1) points.push(origin, corners[i], corners[i], corners[(i + 1) % 4]);
    const frustum = new THREE.LineSegments(new THREE.BufferGeometry().setFromPoints(points),
                                           new THREE.LineBasicMaterial({ color: 0xd8e6f3 }));
    this.rig.add(frustum);
    this.fovY = THREE.MathUtils.radToDeg(2 * Math.atan(height / 2 / f));
    this.dirty = true;
  }

  // The floor follows the lowest foot seen (recent minimum, smoothed), so the grid lies under the athlete.
  setFloor(y) {
    if (Math.abs(y - this.floorY) < 1e-3) return;
    this.floorY = y;
    this.grid.position.y = y;
    this.dirty = true;
  }

  // Where the athlete is (world [x, y, z]), for follow mode and the preset views.
  setFocus([x, y, z]) {
    this.followPoint.set(x, y, z);
    if (!this.follow) return;
    const delta = this.followPoint.clone().sub(this.controls.target).multiplyScalar(0.25);  // smooth, not jerky
    this.controls.target.add(delta);
    this.camera.position.add(delta);
    this.controls.update();
    this.dirty = true;
  }

  // The first time the athlete is seen, the default view turns to them, unless the user moved the view.
  frameOnce(point) {
    if (this.framed) return;
    this.framed = true;
    this.followPoint.fromArray(point);
    if (!this.userMoved) this.setView('three-quarter');
  }

  setFollow(on) {
    this.follow = on;
    if (on) this.setFocus(this.followPoint.toArray());
  }

  setView(name) {
    this.framed = true;
    const t = this.followPoint;
    const floor = this.floorY;
    const views = {
      camera: () => {
        this.camera.fov = this.fovY ?? 50;
        this.camera.position.set(0, 0, -0.04);  // at the left lens, just in front of the rig's body
        this.controls.target.set(0, 0, -Math.max(1, -t.z));
      },
      side: () => {
        this.camera.position.set(t.x + 6, floor + 1.2, t.z);
        this.controls.target.set(t.x, floor + 0.9, t.z);
      },
      top: () => {
        this.camera.position.set(t.x, floor + 9, t.z / 2 + 0.01);
        this.controls.target.set(t.x, floor, t.z / 2);
      },
      'three-quarter': () => {
        this.camera.position.set(t.x + 3.2, floor + 2.6, 1.8);
        this.controls.target.set(t.x, floor + 0.8, t.z);
      },
    };
    if (name !== 'camera') this.camera.fov = 50;
    (views[name] ?? views['three-quarter'])();
    this.camera.updateProjectionMatrix();
    this.controls.update();
    this.dirty = true;
  }

  add(object) {
    this.scene.add(object);
  }

  // Draws when something changed; returns whether it drew.
  render(force = false) {
    if (!this.dirty && !force) return false;
    this.renderer.render(this.scene, this.camera);
    this.dirty = false;
    return true;
  }
}
