// An orbit camera that follows the dancer: drag to turn around it, wheel to come closer. The
// point it looks at eases towards the dancer's root so that travel across the floor stays framed.
import * as THREE from '../vendor/three/three.module.js';

export class FollowCamera {
  constructor(camera, element, { distance = 4.2, azimuth = 0.5, elevation = 0.22, height = 1.0 } = {}) {
    this.camera = camera;
    this.distance = distance;
    this.azimuth = azimuth;
    this.elevation = elevation;
    this.height = height;
    this.target = new THREE.Vector3(0, height, 0);
    this.goal = new THREE.Vector3(0, height, 0);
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
      wheel: (e) => { e.preventDefault(); this.distance = THREE.MathUtils.clamp(this.distance * Math.exp(e.deltaY * 0.001), 1.5, 12); },
    };
    this.element = element;
    for (const [type, fn] of Object.entries(this.listeners)) element.addEventListener(type, fn, { passive: type !== 'wheel' });
  }

  follow(root) { this.goal.set(root.x, this.height, root.z); }

  update(dt) {
    this.target.lerp(this.goal, 1 - Math.exp(-3 * dt));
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
