// An orbit camera that follows the dancer: drag to turn around it, wheel to come closer. The
// point it looks at eases towards the dancer's root, so that travel across the floor stays framed
// while the floor's grid shows it. The dancer is framed in the free area (the part of the canvas
// no panel covers): its centre is put there (an off-centre projection) and the distance is set so
// that a dancer with raised arms fits it, whatever the viewport's shape.
import * as THREE from '../vendor/three/three.module.js';

// Half the box a dancer fills around the point looked at (m): arms raised, a step to the side.
const HALF_WIDTH = 1.0, HALF_HEIGHT = 1.2;
const FILL = 0.85;  // of the free area's half sizes, for the parts nearer the camera than its centre

export class FollowCamera {
  constructor(camera, element, { azimuth = 0, elevation = 0.18, height = 0.95 } = {}) {
    this.camera = camera;
    this.zoom = 1;
    this.azimuth = azimuth;
    this.elevation = elevation;
    this.height = height;
    this.target = new THREE.Vector3(0, height, 0);
    this.goal = new THREE.Vector3(0, height, 0);
    this.view = { width: 1, height: 1 };
    this.free = null;
    this.distance = 4;
    this.drag = null;
    this.listeners = {
      pointerdown: (e) => { this.drag = { x: e.clientX, y: e.clientY }; element.setPointerCapture?.(e.pointerId); },
      pointermove: (e) => {
        if (!this.drag) return;
        this.azimuth -= (e.clientX - this.drag.x) * 0.008;
        this.elevation = THREE.MathUtils.clamp(this.elevation + (e.clientY - this.drag.y) * 0.006, -0.1, 1.3);
        this.drag = { x: e.clientX, y: e.clientY };
      },
      pointerup: () => { this.drag = null; },
      wheel: (e) => { e.preventDefault(); this.zoom = THREE.MathUtils.clamp(this.zoom * Math.exp(e.deltaY * 0.001), 0.4, 3); },
    };
    this.element = element;
    for (const [type, fn] of Object.entries(this.listeners)) element.addEventListener(type, fn, { passive: type !== 'wheel' });
  }

  // The canvas's size in CSS pixels.
  setView(width, height) {
    this.view = { width: Math.max(1, width), height: Math.max(1, height) };
    this.frameView();
  }

  // { x, y, width, height } in CSS pixels from the canvas's top left, or null for all of it.
  setFreeArea(area) {
    this.free = area;
    this.frameView();
  }

  frameView() {
    const { width, height } = this.view;
    const free = this.free ?? { x: 0, y: 0, width, height };
    const camera = this.camera;
    camera.aspect = width / height;
    // The optical axis through the free area's centre: the projection's centre moved there.
    camera.setViewOffset(width, height, width / 2 - (free.x + free.width / 2), height / 2 - (free.y + free.height / 2), width, height);
    const focal = height / 2 / Math.tan(THREE.MathUtils.degToRad(camera.fov) / 2);  // px per unit at distance 1
    this.fitDistance = Math.max(HALF_WIDTH * focal / (FILL * Math.max(1, free.width) / 2), HALF_HEIGHT * focal / (FILL * Math.max(1, free.height) / 2));
    camera.updateProjectionMatrix();
  }

  follow(root) { this.goal.set(root.x, this.height, root.z); }

  update(dt) {
    this.target.lerp(this.goal, 1 - Math.exp(-3 * dt));
    this.distance = this.fitDistance * this.zoom;
    const c = Math.cos(this.elevation);
    this.camera.position.set(
      this.target.x + this.distance * c * Math.sin(this.azimuth),
      this.target.y + this.distance * Math.sin(this.elevation),
      this.target.z + this.distance * c * Math.cos(this.azimuth));
    this.camera.lookAt(this.target);
  }

  dispose() {
    for (const [type, fn] of Object.entries(this.listeners)) this.element.removeEventListener(type, fn);
  }
}
