// The 3D view: ground grid, orbit camera, skeletons as instanced bones and joints, the target ghost and its handle.
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';

const UP = new THREE.Vector3(0, 1, 0);

// N skeletons of one topology drawn with two instanced meshes (bones as cylinders, joints as spheres)
export class Skeletons {
  constructor(scene, parents, count, color, opacity = 1) {
    this.parents = parents;
    this.bones = parents.map((p, j) => [p, j]).filter(([p]) => p >= 0);
    this.J = parents.length;
    const mat = new THREE.MeshStandardMaterial({ color, roughness: 0.6, transparent: opacity < 1, opacity,
      depthWrite: opacity >= 1 });
    this.boneMesh = new THREE.InstancedMesh(new THREE.CylinderGeometry(1, 1, 1, 6), mat, count * this.bones.length);
    this.jointMesh = new THREE.InstancedMesh(new THREE.SphereGeometry(1, 8, 6), mat, count * this.J);
    this.boneMesh.frustumCulled = this.jointMesh.frustumCulled = false;
    scene.add(this.boneMesh, this.jointMesh);
    this.capacity = count;
    this.setCount(0);
    this._m = new THREE.Matrix4(); this._q = new THREE.Quaternion(); this._s = new THREE.Vector3();
    this._a = new THREE.Vector3(); this._b = new THREE.Vector3(); this._d = new THREE.Vector3(); this._c = new THREE.Vector3();
  }

  setCount(n) {
    this.count = Math.min(n, this.capacity);
    this.boneMesh.count = this.count * this.bones.length;
    this.jointMesh.count = this.count * this.J;
  }

  set visible(v) { this.boneMesh.visible = this.jointMesh.visible = v; }

  // pos: flat (n, J, 3) in cm
  update(pos, n = 1, offset = 0) {
    this.setCount(n);
    const { _m: m, _q: q, _s: s, _a: a, _b: b, _d: d, _c: c } = this;
    const J = this.J, nb = this.bones.length;
    for (let k = 0; k < this.count; k++) {
      const o = offset + k * J * 3;
      this.bones.forEach(([p, j], i) => {
        a.fromArray(pos, o + p * 3); b.fromArray(pos, o + j * 3);
        d.subVectors(b, a); const len = d.length();
        q.setFromUnitVectors(UP, len > 1e-6 ? d.divideScalar(len) : UP);
        s.set(2.2, len, 2.2);
        m.compose(c.addVectors(a, b).multiplyScalar(0.5), q, s);
        this.boneMesh.setMatrixAt(k * nb + i, m);
      });
      for (let j = 0; j < J; j++) {
        a.fromArray(pos, o + j * 3); q.identity(); s.set(3.2, 3.2, 3.2);
        m.compose(a, q, s);
        this.jointMesh.setMatrixAt(k * J + j, m);
      }
    }
    this.boneMesh.instanceMatrix.needsUpdate = this.jointMesh.instanceMatrix.needsUpdate = true;
  }
}

// a ground grid (lines every `step` cm over ±half) of short segments: software WebGL (headless Chromium's SwiftShader)
// drops lines that cross the camera plane, so long lines would vanish near the camera
function grid(half, step, color) {
  const v = [], seg = 100;
  for (let a = -half; a <= half; a += step) {
    for (let b = -half; b < half; b += seg) {
      v.push(a, 0, b, a, 0, b + seg, b, 0, a, b + seg, 0, a);
    }
  }
  const g = new THREE.BufferGeometry();
  g.setAttribute('position', new THREE.Float32BufferAttribute(v, 3));
  return new THREE.LineSegments(g, new THREE.LineBasicMaterial({ color }));
}

export class View {
  constructor(canvas) {
    this.renderer = new THREE.WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: true });
    this.renderer.setPixelRatio(Math.min(2, window.devicePixelRatio || 1));
    this.scene = new THREE.Scene();
    this.scene.background = new THREE.Color(0xf4f5f7);
    this.camera = new THREE.PerspectiveCamera(45, 1, 1, 50000);
    this.camera.position.set(350, 320, 520);
    this.controls = new OrbitControls(this.camera, canvas);
    this.controls.target.set(0, 80, 0);
    this.scene.add(new THREE.HemisphereLight(0xffffff, 0x8899aa, 2.2));
    const sun = new THREE.DirectionalLight(0xffffff, 1.6); sun.position.set(300, 800, 400); this.scene.add(sun);
    const floor = new THREE.Mesh(new THREE.PlaneGeometry(20000, 20000),
      new THREE.MeshBasicMaterial({ color: 0xe2e5ea, polygonOffset: true, polygonOffsetFactor: 1, polygonOffsetUnits: 1 }));
    floor.rotation.x = -Math.PI / 2; this.scene.add(floor);
    this.scene.add(grid(4000, 50, 0xaab0ba), grid(4000, 250, 0x7d8490));
    this.ground = new THREE.Plane(new THREE.Vector3(0, 1, 0), 0);
    // the target handle: a ring to move, a knob on it to turn
    const hm = new THREE.MeshBasicMaterial({ color: 0xe07a10, side: THREE.DoubleSide });
    this.handle = new THREE.Group();
    const ring = new THREE.Mesh(new THREE.RingGeometry(24, 32, 40), hm); ring.rotation.x = -Math.PI / 2;
    this.knob = new THREE.Mesh(new THREE.SphereGeometry(8, 12, 10), new THREE.MeshBasicMaterial({ color: 0xb03a10 }));
    this.knob.position.set(0, 2, 46);
    const arrow = new THREE.Mesh(new THREE.BoxGeometry(3, 1, 16), hm); arrow.position.set(0, 1, 36);
    this.handle.add(ring, this.knob, arrow);
    this.handle.position.y = 0.5;
    this.scene.add(this.handle);
    this.ray = new THREE.Raycaster();
    this.resize();
    window.addEventListener('resize', () => this.resize());
  }

  resize() {
    const c = this.renderer.domElement, w = c.clientWidth || 800, h = c.clientHeight || 600;
    this.renderer.setSize(w, h, false);
    this.camera.aspect = w / h; this.camera.updateProjectionMatrix();
  }

  // pointer event -> {hit: 'knob'|'ring'|null, point on the ground}
  pick(ev) {
    const r = this.renderer.domElement.getBoundingClientRect();
    const ndc = new THREE.Vector2(((ev.clientX - r.left) / r.width) * 2 - 1, -((ev.clientY - r.top) / r.height) * 2 + 1);
    this.ray.setFromCamera(ndc, this.camera);
    const hits = this.ray.intersectObjects(this.handle.children, false);
    const point = new THREE.Vector3();
    this.ray.ray.intersectPlane(this.ground, point);
    return { hit: hits.length ? (hits[0].object === this.knob ? 'knob' : 'ring') : null, point };
  }

  render() { this.controls.update(); this.renderer.render(this.scene, this.camera); }
}
