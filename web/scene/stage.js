// The scene: renderer, a glowing floor, the avatar and the follow camera, and a render loop
// that measures its own frame rate for the HUD.
import * as THREE from '../vendor/three/three.module.js';
import { Avatar } from './avatar.js';
import { FollowCamera } from './follow-camera.js';

function makeFloor() {
  const floor = new THREE.Group();
  const grid = new THREE.GridHelper(20, 40, 0x1f7f8f, 0x0d3440);
  grid.material.transparent = true;
  grid.material.opacity = 0.6;
  const disc = new THREE.Mesh(new THREE.CircleGeometry(1.4, 64),
    new THREE.MeshBasicMaterial({ color: 0x0a2a36, transparent: true, opacity: 0.8 }));
  disc.rotation.x = -Math.PI / 2;
  disc.position.y = -0.001;
  floor.add(disc, grid);
  return floor;
}

// Software WebGL (SwiftShader: headless Chromium, machines without a GPU) pays for multisampling
// per pixel, halving the frame rate; a GPU does not notice it.
function softwareRenderer() {
  const gl = document.createElement('canvas').getContext('webgl2');
  const info = gl?.getExtension('WEBGL_debug_renderer_info');
  const name = info ? gl.getParameter(info.UNMASKED_RENDERER_WEBGL) : '';
  gl?.getExtension('WEBGL_lose_context')?.loseContext();
  return /swiftshader|llvmpipe|software/i.test(name);
}

export class Stage {
  constructor(canvas, skeleton) {
    this.renderer = new THREE.WebGLRenderer({ canvas, antialias: !softwareRenderer(), preserveDrawingBuffer: false });
    this.renderer.setPixelRatio(Math.min(window.devicePixelRatio, 2));
    this.scene = new THREE.Scene();
    this.scene.background = new THREE.Color(0x04060d);
    this.scene.fog = new THREE.Fog(0x04060d, 8, 22);
    this.camera = new THREE.PerspectiveCamera(45, 1, 0.05, 100);
    this.scene.add(makeFloor());
    this.avatar = new Avatar(skeleton);
    this.scene.add(this.avatar.group);
    this.followCamera = new FollowCamera(this.camera, canvas);
    this.frameCallbacks = [];
    this.fps = 0;
    this.frameTimes = [];
    this.resize = () => {
      const { clientWidth: w, clientHeight: h } = canvas;
      this.renderer.setSize(w, h, false);
      this.camera.aspect = w / Math.max(h, 1);
      this.camera.updateProjectionMatrix();
    };
    window.addEventListener('resize', this.resize);
    this.resize();
    this.last = performance.now();
    this.renderer.setAnimationLoop((now) => this.frame(now));
  }

  onFrame(callback) { this.frameCallbacks.push(callback); }

  // Replaces the avatar, for a model with another skeleton.
  setSkeleton(skeleton) {
    const visible = this.avatar.group.visible;
    this.avatar.dispose();
    this.avatar = new Avatar(skeleton);
    this.avatar.group.visible = visible;
    this.scene.add(this.avatar.group);
  }

  frame(now) {
    const dt = Math.min((now - this.last) / 1000, 0.1);
    this.last = now;
    this.frameTimes.push(now);
    while (this.frameTimes.length > 1 && now - this.frameTimes[0] > 1000) this.frameTimes.shift();
    if (this.frameTimes.length > 1) this.fps = (this.frameTimes.length - 1) * 1000 / (now - this.frameTimes[0]);
    for (const callback of this.frameCallbacks) callback(dt, now);
    this.followCamera.follow(this.avatar.root);
    this.followCamera.update(dt);
    this.renderer.render(this.scene, this.camera);
  }
}
