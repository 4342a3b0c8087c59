// three.js ObjectLoader that also reads MeshCat's mesh-file extensions (protocol notes §5):
// `_meshfile_geometry` in `geometries` (OBJ/DAE text or STL bytes merged into one
// BufferGeometry, drawn with the message's material) and `_meshfile_object` as the object
// (the file keeps its own materials: OBJ + MTL, or Collada).
import * as THREE from 'three';
import { OBJLoader } from 'three/examples/jsm/loaders/OBJLoader.js';
import { MTLLoader } from 'three/examples/jsm/loaders/MTLLoader.js';
import { STLLoader } from 'three/examples/jsm/loaders/STLLoader.js';
import { ColladaLoader } from 'three/examples/jsm/loaders/ColladaLoader.js';
import { mergeGeometries } from 'three/examples/jsm/utils/BufferGeometryUtils.js';

function asText(data) {
  if (typeof data === 'string') return data;
  if (data instanceof Uint8Array) return new TextDecoder().decode(data);
  throw new Error('mesh file data must be text or bytes');
}

function asArrayBuffer(data) {
  if (typeof data === 'string') return new TextEncoder().encode(data).buffer;
  if (data instanceof Uint8Array) {
    return data.buffer.slice(data.byteOffset, data.byteOffset + data.byteLength);
  }
  throw new Error('STL data must be bytes (ext 0x12)');
}

// Collada files are rotated to y-up by ColladaLoader; our nodes are z-up, so undo that.
function colladaScene(text, manager) {
  const result = new ColladaLoader(manager).parse(text, '');
  const scene = result.scene;
  const zUp = /<up_axis>\s*Z_UP/.test(text);
  scene.rotation.set(zUp ? 0 : Math.PI / 2, 0, 0);  // Y_UP (Collada's default): y onto z
  scene.updateMatrixWorld(true);
  return scene;
}

const IDENTITY = new THREE.Matrix4();

// All meshes of a parsed file merged into one geometry, in the file's frame.
function mergedGeometry(object) {
  object.updateMatrixWorld(true);
  const parts = [];
  object.traverse((child) => {
    if (!child.isMesh) return;
    let g = child.geometry;  // freshly parsed: ours to change
    if (!child.matrixWorld.equals(IDENTITY)) g.applyMatrix4(child.matrixWorld);
    if (g.index) g = g.toNonIndexed();
    for (const name of Object.keys(g.attributes)) {
      if (name !== 'position' && name !== 'normal') g.deleteAttribute(name);
    }
    if (!g.attributes.normal) g.computeVertexNormals();
    g.clearGroups();
    parts.push(g);
  });
  if (parts.length === 0) return new THREE.BufferGeometry();
  return parts.length === 1 ? parts[0] : mergeGeometries(parts, false);
}

export function meshFileGeometry(format, data) {
  switch (format) {
    case 'obj': return mergedGeometry(new OBJLoader().parse(asText(data)));
    case 'dae': return mergedGeometry(colladaScene(asText(data)));
    case 'stl': {
      const g = new STLLoader().parse(asArrayBuffer(data));
      if (!g.attributes.normal) g.computeVertexNormals();
      return g;
    }
    default: throw new Error(`unsupported mesh format '${format}' (expected obj, stl or dae)`);
  }
}

function meshFileObject(json) {
  const manager = new THREE.LoadingManager();
  const resources = json.resources || {};
  manager.setURLModifier((url) => (resources[url] !== undefined ? resources[url] : url));
  let object;
  if (json.format === 'obj') {
    const loader = new OBJLoader(manager);
    if (json.mtl_library) {
      const materials = new MTLLoader(manager).parse(asText(json.mtl_library), '');
      materials.preload();
      loader.setMaterials(materials);
    }
    object = loader.parse(asText(json.data));
  } else if (json.format === 'dae') {
    object = colladaScene(asText(json.data), manager);
  } else if (json.format === 'stl') {
    object = new THREE.Mesh(meshFileGeometry('stl', json.data), new THREE.MeshLambertMaterial());
  } else {
    throw new Error(`unsupported _meshfile_object format '${json.format}'`);
  }
  const wrapper = new THREE.Group();
  wrapper.add(object);
  return wrapper;
}

export class MeshCatObjectLoader extends THREE.ObjectLoader {
  parseGeometries(json, shapes) {
    const standard = [];
    const files = [];
    for (const g of json || []) {
      (g.type === '_meshfile_geometry' || g.type === '_meshfile' ? files : standard).push(g);
    }
    const geometries = super.parseGeometries(standard, shapes);
    for (const g of files) {
      const geometry = meshFileGeometry(g.format, g.data);
      geometry.uuid = g.uuid;
      geometries[g.uuid] = geometry;
    }
    return geometries;
  }

  parseObject(data, geometries, materials, textures, animations) {
    if (data.type !== '_meshfile_object') {
      return super.parseObject(data, geometries, materials, textures, animations);
    }
    const object = meshFileObject(data);
    if (data.uuid !== undefined) object.uuid = data.uuid;
    if (data.matrix !== undefined) {
      object.matrix.fromArray(data.matrix);
      object.matrix.decompose(object.position, object.quaternion, object.scale);
    }
    return object;
  }
}
