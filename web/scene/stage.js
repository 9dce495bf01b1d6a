// The scene: renderer, a floor, a key light that travels with the dancer, the avatar with its
// idle, the follow camera, and a render loop that measures its own frame rate for the HUD.
import * as THREE from '../vendor/three/three.module.js';
import { Avatar } from './avatar.js';
import { FollowCamera } from './follow-camera.js';
import { IdleMotion } from './idle-motion.js';

// The shipped model's dances stand above their own y = 0, and how high differs from song to song:
// the floor goes where their feet touch down, the median over songs of the lowest foot joint less
// a sole, so that over songs they float as much as they sink. A constant, never moved per frame.
const FLOOR_HEIGHT = 0.14;
// How far below the lowest foot joint the sole is: the foot capsules' radius.
const SOLE = 0.034;
const SHADOW_MAP = 512;
const UP = new THREE.Vector3(0, 1, 0);
// The camera starts in front of the dancer, a little to its left.
const FRONT_THREE_QUARTER = 0.5;

// The floor: the background itself, with a faint grid far larger than any dance travels (the soak
// bounds the root to 10 m) so that travel across it shows, fading into the fog. Software WebGL
// pays for every pixel it fills, and a floor fills half the picture: only the grid's lines, the
// pool of light around the dancer and its shadow are drawn.
const BACKGROUND = 0x0b101a;
// Lines of one-metre segments: in software WebGL a long line that crosses the camera's plane goes
// missing, and the floor around the dancer would show no grid.
function makeFloor({ half = 20, colour = 0x4f8198 } = {}) {
  const vertices = [];
  for (let a = -half; a <= half; ++a) {
    for (let b = -half; b < half; ++b) vertices.push(a, 0, b, a, 0, b + 1, b, 0, a, b + 1, 0, a);
  }
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.Float32BufferAttribute(vertices, 3));
  const grid = new THREE.LineSegments(geometry, new THREE.LineBasicMaterial({ color: colour, transparent: true, opacity: 0.4 }));
  grid.position.y = 0.002;
  return grid;
}

// The pool of light the key spot makes on the floor: an opaque disc, brightest at its centre and
// the background's colour at its rim (vertex colours: no texture, no blending).
function makePool(radius) {
  const geometry = new THREE.RingGeometry(0, radius, 48, 8);
  const rim = new THREE.Color(BACKGROUND), centre = new THREE.Color(0x5a5650), colour = new THREE.Color();
  const position = geometry.attributes.position;
  const colours = new Float32Array(3 * position.count);
  for (let i = 0; i < position.count; ++i) {
    const r = Math.hypot(position.getX(i), position.getY(i)) / radius;
    colour.copy(centre).lerp(rim, r * r * (3 - 2 * r)).toArray(colours, 3 * i);
  }
  geometry.setAttribute('color', new THREE.BufferAttribute(colours, 3));
  const pool = new THREE.Mesh(geometry, new THREE.MeshBasicMaterial({ vertexColors: true }));
  pool.rotation.x = -Math.PI / 2;
  return pool;
}

// The key light: a spot from above the camera's right, whose shadow map gives the dancer's shadow
// (it lights nothing itself: the dancer is lit per vertex from its direction, and the pool of
// light on the floor is drawn). It stands in a rig at the dancer that turns with the camera, so that the dancer is lit the same
// way from wherever it is seen; the rig also carries the spot's pool on the floor and the disc
// that catches the shadow (only there does the floor pay for a shadow lookup).
const KEY_FROM = new THREE.Vector3(2.4, 4.4, 3.4);  // from the dancer's middle, camera at +z
const AIM_HEIGHT = 0.8;
function makeLights() {
  const rig = new THREE.Group();
  const aim = new THREE.Object3D();
  aim.position.set(0, AIM_HEIGHT, 0);
  rig.add(aim);
  const key = new THREE.SpotLight(0xffffff, 1, 0, 0.42);
  key.position.copy(KEY_FROM).add(aim.position);
  key.target = aim;
  key.castShadow = true;
  key.shadow.mapSize.set(SHADOW_MAP, SHADOW_MAP);
  key.shadow.camera.near = 3;
  key.shadow.camera.far = 10;
  key.shadow.bias = -0.0004;
  key.shadow.normalBias = 0.02;
  const pool = makePool(1.8);
  // The shadow falls away from the key light: the disc that catches it sits off-centre that way.
  const catcher = new THREE.Mesh(new THREE.CircleGeometry(1.1, 40), new THREE.ShadowMaterial({ opacity: 0.6, depthWrite: false }));
  catcher.rotation.x = -Math.PI / 2;
  catcher.position.set(-0.4, 0.004, -0.56);
  catcher.receiveShadow = true;
  rig.add(key, pool, catcher);
  return rig;
}

// The dancer's lighting (TubeMesh.shade): sky and ground of a hemisphere, the key from the spot,
// a cool fill from the camera's left, and a cyan rim on the silhouette. Directions are set each
// frame from the rig's turn.
function makeLighting() {
  const light = (hex, intensity) => new THREE.Color(hex).multiplyScalar(intensity);
  return {
    sky: light(0x8ea4c8, 0.5), ground: light(0x2a2018, 0.2), rim: light(0x7fe6ff, 0.35),
    lights: [
      { direction: new THREE.Vector3(), from: KEY_FROM.clone().normalize(), color: light(0xfff0dc, 1.0) },
      { direction: new THREE.Vector3(), from: new THREE.Vector3(-3, 1.2, 1.5).normalize(), color: light(0x9fb6ff, 0.3) },
    ],
    eye: null,
  };
}

// Software WebGL (SwiftShader: headless Chromium, machines without a GPU) pays for multisampling
// and for every pixel, halving the frame rate; a GPU does not notice either. There the page draws
// without multisampling and at three quarters of the resolution.
function softwareRenderer() {
  const gl = document.createElement('canvas').getContext('webgl2');
  const info = gl?.getExtension('WEBGL_debug_renderer_info');
  const name = info ? gl.getParameter(info.UNMASKED_RENDERER_WEBGL) : '';
  gl?.getExtension('WEBGL_lose_context')?.loseContext();
  return /swiftshader|llvmpipe|software/i.test(name);
}

export class Stage {
  constructor(canvas, skeleton) {
    const software = softwareRenderer();
    this.renderer = new THREE.WebGLRenderer({ canvas, antialias: !software, preserveDrawingBuffer: false });
    this.renderer.setPixelRatio(software ? 0.75 : Math.min(window.devicePixelRatio, 2));
    this.renderer.shadowMap.enabled = true;
    this.renderer.shadowMap.type = THREE.PCFShadowMap;
    this.scene = new THREE.Scene();
    this.scene.background = new THREE.Color(BACKGROUND);
    this.scene.fog = new THREE.Fog(BACKGROUND, 7, 20);
    this.camera = new THREE.PerspectiveCamera(40, 1, 0.05, 100);
    this.scene.add(makeFloor());
    this.lights = makeLights();
    this.scene.add(this.lights);
    this.lighting = makeLighting();
    this.followCamera = new FollowCamera(this.camera, canvas);
    this.setSkeleton(skeleton);
    this.frameCallbacks = [];
    this.fps = 0;
    this.frameTimes = [];
    this.resize = () => {
      const { clientWidth: w, clientHeight: h } = canvas;
      this.renderer.setSize(w, h, false);
      this.followCamera.setView(w, h);
    };
    window.addEventListener('resize', this.resize);
    this.resize();
    this.last = performance.now();
    this.renderer.setAnimationLoop((now) => this.frame(now));
  }

  onFrame(callback) { this.frameCallbacks.push(callback); }

  // The part of the canvas no panel covers (CSS pixels, from its top left): the dancer is framed
  // in it.
  setFreeArea(area) { this.followCamera.setFreeArea(area); }

  // A new avatar and idle, for a model with another skeleton.
  setSkeleton(skeleton) {
    const visible = this.avatar?.group.visible ?? true;
    this.avatar?.dispose();
    this.avatar = new Avatar(skeleton);
    this.avatar.group.visible = visible;
    this.avatar.group.position.y = -FLOOR_HEIGHT;
    this.scene.add(this.avatar.group);
    this.followCamera.azimuth = this.avatar.rig.facing + FRONT_THREE_QUARTER;
    this.idle = new IdleMotion(skeleton, this.avatar.rig, { floor: FLOOR_HEIGHT, sole: SOLE });
    this.avatar.setPose(this.idle.frame(performance.now() / 1000, null));
  }

  // The dance's pose this frame (global joint positions), or null when none plays: the idle then.
  showPose(dance) {
    this.avatar.setPose(this.idle.frame(performance.now() / 1000, dance));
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
    const { target } = this.followCamera;
    this.lights.position.set(target.x, 0, target.z);
    this.lights.rotation.y = this.followCamera.azimuth;
    for (const light of this.lighting.lights) light.direction.copy(light.from).applyAxisAngle(UP, this.followCamera.azimuth);
    this.avatar.shade(this.lighting, this.camera.position);
    this.renderer.render(this.scene, this.camera);
  }
}
