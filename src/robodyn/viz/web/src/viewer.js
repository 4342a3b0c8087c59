// The viewer: a three.js scene driven by MeshCat commands (protocol notes §4), with a z-up
// world, grid, axes, lights and an orbit camera.
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { decodeMessage, encodeMessage } from './codec.js';
import { MeshCatObjectLoader } from './object_loader.js';
import { SceneTree, splitPath } from './scene_tree.js';

const OBJECT = '<object>';

function forEachMaterial(object, fn) {
  object.traverse((child) => {
    if (!child.material) return;
    for (const m of Array.isArray(child.material) ? child.material : [child.material]) fn(m);
  });
}

function gradientTexture(top, bottom) {
  const canvas = document.createElement('canvas');
  canvas.width = 2;
  canvas.height = 256;
  const ctx = canvas.getContext('2d');
  const g = ctx.createLinearGradient(0, 0, 0, 256);
  const css = (c) => `rgb(${c.map((x) => Math.round(255 * x)).join(',')})`;
  g.addColorStop(0, css(top));
  g.addColorStop(1, css(bottom));
  ctx.fillStyle = g;
  ctx.fillRect(0, 0, 2, 256);
  const texture = new THREE.CanvasTexture(canvas);
  texture.colorSpace = THREE.SRGBColorSpace;
  return texture;
}

export class Viewer {
  constructor(container) {
    this.container = container;
    this.renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: false });
    this.renderer.setPixelRatio(window.devicePixelRatio || 1);
    container.appendChild(this.renderer.domElement);
    this.renderer.domElement.style.display = 'block';
    this.scene = new THREE.Scene();
    this.mixer = new THREE.AnimationMixer(this.scene);
    this.actions = [];
    this.animationPlaying = false;
    this.clock = new THREE.Clock();
    this.connection = null;
    this.commandsHandled = 0;
    this.framesRendered = 0;
    this.lastMessage = 0;  // performance.now() of the last message
    this.lastRender = 0;
    this.framePeriod = 16;  // smoothed ms between frames drawn back to back
    this.renderedLastCallback = false;
    this.errors = [];
    this.listeners = { tree: [], animation: [], controls: [] };
    // Panel controls by name: {name, slider, min, max, step, value}. The `callback` of
    // MeshCat's set_control is never evaluated: changes go back as {type: slider|button}.
    this.panelControls = new Map();
    this.tree = new SceneTree(this.scene);
    this.nodeCache = new Map();  // path string → SceneNode, for the set_transform hot path
    this.scratchMatrix = new THREE.Matrix4();
    this.background = { top: [0.95, 0.95, 1.0], bottom: [0.6, 0.62, 0.7], visible: true };
    this.createDefaultScene();
    this.dirty = true;
    window.addEventListener('resize', () => this.resize());
    this.resize();
    const loop = () => {
      requestAnimationFrame(loop);
      this.animate();
    };
    requestAnimationFrame(loop);
  }

  // ---- default scene (paths as in MeshCat) --------------------------------------------
  createDefaultScene() {
    const t = this.tree;
    this.applyBackground();
    t.find('/Background');
    const lights = [
      ['/Lights/AmbientLight', new THREE.AmbientLight(0xffffff, 0.35 * Math.PI)],
      ['/Lights/FillLight', new THREE.DirectionalLight(0xffffff, 0.3 * Math.PI)],
      ['/Lights/PointLightNegativeX', new THREE.PointLight(0xffffff, 0.5 * Math.PI, 0, 0)],
      ['/Lights/PointLightPositiveX', new THREE.PointLight(0xffffff, 0.5 * Math.PI, 0, 0)],
    ];
    for (const [path, light] of lights) t.find(`${path}/${OBJECT}`).setObject(light);
    t.find('/Lights/FillLight').object.position.set(-10, -10, 0);
    t.find('/Lights/PointLightNegativeX').object.position.set(1.5, 1.5, 2);
    t.find('/Lights/PointLightPositiveX').object.position.set(-1.5, -1.5, 2);

    const grid = new THREE.GridHelper(20, 40, 0x888888, 0xbbbbbb);
    grid.rotation.x = Math.PI / 2;  // three's grid lies in its xz plane; ours in xy
    t.find(`/Grid/${OBJECT}`).setObject(grid);
    t.find(`/Axes/${OBJECT}`).setObject(new THREE.AxesHelper(0.5));

    // /Cameras/default is the orbit pivot; /rotated turns z-up back into the camera's y-up.
    const rotated = t.find('/Cameras/default/rotated');
    rotated.object.rotation.x = Math.PI / 2;
    const camera = new THREE.PerspectiveCamera(75, 1, 0.01, 100);
    camera.position.set(3, 1, 0);
    t.find(`/Cameras/default/rotated/${OBJECT}`).setObject(camera);
    this.setCamera(camera);
  }

  setCamera(camera) {
    this.camera = camera;
    if (this.controls) this.controls.dispose();
    this.controls = new OrbitControls(camera, this.renderer.domElement);
    this.controls.enableDamping = false;
    this.controls.addEventListener('change', () => { this.dirty = true; });
    this.resize();
  }

  applyBackground() {
    const b = this.background;
    if (this.scene.background && this.scene.background.isTexture) this.scene.background.dispose();
    this.scene.background = b.visible ? gradientTexture(b.top, b.bottom) : new THREE.Color(0xffffff);
  }

  // Drops everything and rebuilds the defaults (a reconnecting browser gets a full replay).
  reset() {
    this.panelControls.clear();
    this.emit('controls');
    this.resetScene();
  }

  resetScene() {
    this.stopAnimation();
    this.tree.clear();
    this.nodeCache.clear();
    this.background = { top: [0.95, 0.95, 1.0], bottom: [0.6, 0.62, 0.7], visible: true };
    this.createDefaultScene();
    this.treeChanged();
  }

  resize() {
    const w = this.container.clientWidth || window.innerWidth;
    const h = this.container.clientHeight || window.innerHeight;
    this.renderer.setSize(w, h);
    if (this.camera && this.camera.isPerspectiveCamera) {
      this.camera.aspect = w / h;
      this.camera.updateProjectionMatrix();
    }
    this.dirty = true;
  }

  animate() {
    const dt = this.clock.getDelta();
    if (this.animationPlaying) {
      this.mixer.update(dt);
      this.dirty = true;
      this.emit('animation');
    }
    const now = performance.now();
    // How long a frame takes here, measured between two frames drawn back to back.
    if (this.renderedLastCallback) this.framePeriod = 0.8 * this.framePeriod + 0.2 * (now - this.lastRender);
    this.renderedLastCallback = false;
    if (!this.dirty) return;
    // While messages stream in on a machine that draws slowly (software WebGL, < 20 frames
    // a second), drawing takes the CPU the messages need: then draw once a second, or less
    // often when one frame takes longer than 100 ms (at most ~10% of the time drawing).
    const streaming = now - this.lastMessage < 50;
    if (streaming && this.framePeriod > 50 && now - this.lastRender < Math.max(1000, 10 * this.framePeriod)) return;
    this.dirty = false;
    this.lastRender = now;
    this.renderedLastCallback = true;
    this.renderer.render(this.scene, this.camera);
    this.framesRendered += 1;
  }

  on(event, fn) { this.listeners[event].push(fn); }
  emit(event) { for (const fn of this.listeners[event]) fn(this); }
  treeChanged() { this.dirty = true; this.emit('tree'); }

  // ---- commands -------------------------------------------------------------------------
  handleBytes(bytes) {
    this.lastMessage = performance.now();
    let command;
    try {
      command = decodeMessage(bytes);
    } catch (e) {
      this.reportError(`undecodable message (${bytes.byteLength} bytes): ${e.message}`);
      return;
    }
    this.handleCommand(command);
  }

  handleCommand(cmd) {
    try {
      this.dispatch(cmd);
    } catch (e) {
      this.reportError(`${cmd && cmd.type} ${cmd && cmd.path}: ${e.message}`);
    }
    this.commandsHandled += 1;
    this.dirty = true;
  }

  reportError(text) {
    this.errors.push(text);
    console.error(`robodyn viewer: ${text}`);
  }

  dispatch(cmd) {
    switch (cmd.type) {
      case 'set_object': return this.setObject(cmd.path, cmd.object);
      case 'set_transform': return this.setTransform(cmd.path, cmd.matrix);
      case 'delete': return this.deletePath(cmd.path);
      case 'set_property': return this.setProperty(cmd.path, cmd.property, cmd.value);
      case 'set_animation': return this.setAnimation(cmd.animations, cmd.options || {});
      case 'set_target': return this.setTarget(cmd.value);
      case 'capture_image': return this.captureImage(cmd.xres || 1920, cmd.yres || 1080);
      case 'save_image': return this.saveImage();
      case 'robodyn_echo': return this.send({ type: 'robodyn_echo', id: cmd.id });
      case 'set_control': return this.setControl(cmd);
      case 'set_control_value': return this.setControlValue(cmd.name, cmd.value);
      case 'delete_control': this.panelControls.delete(cmd.name); return this.emit('controls');
      default: return console.warn(`robodyn viewer: ignoring command '${cmd.type}'`);
    }
  }

  send(message) {
    if (this.connection) this.connection.send(encodeMessage(message));
  }

  setObject(path, json) {
    const loader = new MeshCatObjectLoader();
    const object = loader.parse(json);
    object.traverse((child) => {
      if (child.isMesh && child.geometry && !child.geometry.attributes.normal) child.geometry.computeVertexNormals();
    });
    this.tree.find(`${path}/${OBJECT}`).setObject(object);
    if (object.isCamera) this.setCamera(object);
    this.treeChanged();
  }

  findNode(path) {
    let node = this.nodeCache.get(path);
    if (node === undefined) {
      node = this.tree.find(path);
      this.nodeCache.set(path, node);
    }
    return node;
  }

  setTransform(path, matrix) {
    if (!matrix || matrix.length !== 16) throw new Error('matrix must hold 16 numbers');
    const node = this.findNode(path);
    this.scratchMatrix.fromArray(matrix).decompose(node.object.position, node.object.quaternion, node.object.scale);
  }

  deletePath(path) {
    if (splitPath(path).length === 0) {  // everything (as the server's tree does): start afresh
      this.resetScene();
      return;
    }
    const node = this.tree.find(path, false);
    if (node) node.remove();
    this.nodeCache.clear();
    this.treeChanged();
  }

  setProperty(path, property, value) {
    const pieces = splitPath(path);
    if (pieces[0] === 'Background' && pieces.length === 1 && property !== 'visible') {
      if (property === 'top_color') this.background.top = Array.from(value).slice(0, 3);
      else if (property === 'bottom_color') this.background.bottom = Array.from(value).slice(0, 3);
      else return console.warn(`robodyn viewer: unsupported Background property '${property}'`);
      return this.applyBackground();
    }
    const node = this.tree.find(path);
    const object = node.object;
    switch (property) {
      case 'visible':
        object.visible = Boolean(value);
        if (pieces.length === 1 && pieces[0] === 'Background') {
          this.background.visible = Boolean(value);
          this.applyBackground();
        }
        return this.treeChanged();
      case 'position': return object.position.fromArray(Array.from(value));
      case 'quaternion': return object.quaternion.fromArray(Array.from(value));
      case 'scale': return object.scale.fromArray(Array.from(value));
      case 'color': return forEachMaterial(object, (m) => {
        if (m.color) m.color.setRGB(value[0], value[1], value[2]);
        if (value.length > 3) this.setOpacity(m, value[3]);
      });
      case 'opacity': return forEachMaterial(object, (m) => this.setOpacity(m, value));
      case 'modulated_opacity': return forEachMaterial(object, (m) => {
        if (m.userData.originalOpacity === undefined) m.userData.originalOpacity = m.opacity;
        this.setOpacity(m, m.userData.originalOpacity * value, false);
      });
      default: return this.setPropertyChain(object, property, value);
    }
  }

  setOpacity(material, opacity, remember = true) {
    if (remember && material.userData.originalOpacity === undefined) material.userData.originalOpacity = material.opacity;
    material.opacity = opacity;
    material.transparent = opacity < 1;
    material.depthWrite = true;
    material.needsUpdate = true;
  }

  // "material.opacity", "children[1].visible", "intensity": every link must exist.
  setPropertyChain(object, chain, value) {
    const links = chain.replace(/\[(\d+)\]/g, '.$1').split('.').filter((s) => s.length);
    let target = object;
    for (let i = 0; i < links.length - 1; i += 1) {
      target = target[links[i]];
      if (target === undefined || target === null) throw new Error(`property chain '${chain}' breaks at '${links[i]}'`);
    }
    const last = links[links.length - 1];
    if (!(last in target)) throw new Error(`property '${chain}' does not exist`);
    target[last] = value;
    if (target.isMaterial) target.needsUpdate = true;
    if (target.isCamera) target.updateProjectionMatrix();
  }

  setTarget(value) {
    this.controls.target.set(value[0], value[1], value[2]);
    this.controls.update();
  }

  // ---- controls ---------------------------------------------------------------------------
  setControl(cmd) {
    const slider = cmd.value !== undefined;
    this.panelControls.set(cmd.name, {
      name: cmd.name, slider, value: cmd.value, min: cmd.min ?? 0, max: cmd.max ?? 1, step: cmd.step ?? 0.01,
    });
    this.emit('controls');
  }

  setControlValue(name, value) {
    const c = this.panelControls.get(name);
    if (!c || !c.slider) throw new Error(`no slider named '${name}'`);
    c.value = value;
    this.emit('controls');
  }

  // From the panel: report to the server (which answers with set_control_value).
  moveSlider(name, value) {
    const c = this.panelControls.get(name);
    if (c) c.value = value;
    this.send({ type: 'slider', name, value });
  }

  clickButton(name) { this.send({ type: 'button', name }); }

  // ---- animation ------------------------------------------------------------------------
  stopAnimation() {
    this.mixer.stopAllAction();
    for (const a of this.actions) this.mixer.uncacheAction(a.getClip(), a.getRoot());
    this.actions = [];
    this.animationPlaying = false;
    this.emit('animation');
  }

  setAnimation(animations, options) {
    this.stopAnimation();
    const loop = options.loopMode !== undefined ? options.loopMode : THREE.LoopOnce;
    const repetitions = options.repetitions !== undefined ? options.repetitions : 1;
    for (const entry of animations) {
      const clip = THREE.AnimationClip.parse(entry.clip);
      const node = this.tree.find(entry.path);
      const action = this.mixer.clipAction(clip, node.object);
      action.setLoop(loop, repetitions);
      action.clampWhenFinished = options.clampWhenFinished !== undefined ? options.clampWhenFinished : true;
      action.play();
      this.actions.push(action);
    }
    this.mixer.setTime(0);
    this.animationPlaying = options.play !== undefined ? Boolean(options.play) : true;
    this.clock.getDelta();
    this.emit('animation');
  }

  animationDuration() {
    return this.actions.reduce((d, a) => Math.max(d, a.getClip().duration), 0);
  }

  animationTime() {
    return this.actions.length ? this.actions[0].time : 0;
  }

  playAnimation(play) {
    if (play && this.animationTime() >= this.animationDuration()) this.seekAnimation(0);
    for (const a of this.actions) { a.paused = false; a.enabled = true; if (!a.isRunning()) a.play(); }
    this.animationPlaying = Boolean(play) && this.actions.length > 0;
    this.clock.getDelta();
    this.emit('animation');
  }

  seekAnimation(t) {
    for (const a of this.actions) { a.reset(); a.play(); }
    this.mixer.setTime(Math.max(0, t));
    this.dirty = true;
    this.emit('animation');
  }

  // ---- images ---------------------------------------------------------------------------
  renderImage(xres, yres) {
    const canvas = this.renderer.domElement;
    const old = { w: canvas.clientWidth, h: canvas.clientHeight, ratio: this.renderer.getPixelRatio() };
    this.renderer.setPixelRatio(1);
    this.renderer.setSize(xres, yres, false);
    if (this.camera.isPerspectiveCamera) { this.camera.aspect = xres / yres; this.camera.updateProjectionMatrix(); }
    this.renderer.render(this.scene, this.camera);
    const data = canvas.toDataURL('image/png');
    this.renderer.setPixelRatio(old.ratio);
    this.resize();
    return data;
  }

  captureImage(xres, yres) {
    const data = this.renderImage(xres, yres);
    // MeshCat's reply format: a JSON text frame.
    if (this.connection) this.connection.sendText(JSON.stringify({ type: 'img', data }));
  }

  saveImage() {
    const link = document.createElement('a');
    link.href = this.renderImage(this.renderer.domElement.width, this.renderer.domElement.height);
    link.download = 'robodyn.png';
    link.click();
  }

  // ---- inspection (tests and the panel) ---------------------------------------------------
  hasPath(path) { return this.tree.find(path, false) !== undefined; }

  worldMatrix(path) {
    const node = this.tree.find(path, false);
    if (!node) return null;
    this.scene.updateMatrixWorld(true);
    // Relative to the z-up root, so the numbers are in the program's world frame.
    const rootInverse = this.tree.rootObject.matrixWorld.clone().invert();
    return rootInverse.multiply(node.object.matrixWorld).toArray();
  }
}
