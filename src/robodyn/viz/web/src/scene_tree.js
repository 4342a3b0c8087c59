// The browser's scene tree: one THREE.Group per path piece, below a root rotated Rx(-90°)
// so that z-up content shows upright in three.js's y-up world (protocol notes §7).
import * as THREE from 'three';

export function splitPath(path) {
  return String(path || '').split('/').filter((piece) => piece.length > 0);
}

function disposeObject(object) {
  object.traverse((child) => {
    if (child.geometry) child.geometry.dispose();
    const materials = Array.isArray(child.material) ? child.material : [child.material];
    for (const m of materials) {
      if (!m) continue;
      for (const value of Object.values(m)) if (value && value.isTexture) value.dispose();
      m.dispose();
    }
  });
}

export class SceneNode {
  constructor(name, object, parent) {
    this.name = name;
    this.object = object;
    this.parent = parent;
    this.children = new Map();
    if (parent) parent.object.add(object);
  }

  child(name, create = true) {
    let node = this.children.get(name);
    if (!node && create) {
      node = new SceneNode(name, new THREE.Group(), this);
      node.object.name = name;
      this.children.set(name, node);
    }
    return node;
  }

  // Replaces this node's Object3D; the child nodes move over to the new one (add() detaches
  // them from the old), so disposing the old one touches only what it brought.
  setObject(object) {
    const old = this.object;
    object.name = this.name;
    for (const c of this.children.values()) object.add(c.object);
    if (this.parent) {
      this.parent.object.remove(old);
      this.parent.object.add(object);
    }
    disposeObject(old);
    this.object = object;
  }

  remove() {
    if (!this.parent) return;
    this.parent.object.remove(this.object);
    this.parent.children.delete(this.name);
    disposeObject(this.object);
  }

  path() {
    const pieces = [];
    for (let n = this; n.parent; n = n.parent) pieces.unshift(n.name);
    return `/${pieces.join('/')}`;
  }
}

export class SceneTree {
  constructor(scene) {
    this.rootObject = new THREE.Group();
    this.rootObject.name = 'robodyn-root';
    this.rootObject.rotation.x = -Math.PI / 2;
    scene.add(this.rootObject);
    this.root = new SceneNode('', this.rootObject, null);
  }

  find(path, create = true) {
    let node = this.root;
    for (const piece of splitPath(path)) {
      node = node.child(piece, create);
      if (!node) return undefined;
    }
    return node;
  }

  // Removes every node below the root (before a replay).
  clear() {
    for (const node of [...this.root.children.values()]) node.remove();
  }
}
