// window.avatara: load a .glb, set morph weights by name, pose it at a time of its animation,
// place the camera as Avatara's renderer does, and render to a PNG data URL. Everything a test
// or the demo needs to compare three.js's picture of an export with Avatara's own.
import * as THREE from 'three';
import { GLTFLoader } from 'three/addons/loaders/GLTFLoader.js';
import { VRMLoaderPlugin } from '@pixiv/three-vrm';

const renderer = new THREE.WebGLRenderer({ antialias: true, alpha: true, preserveDrawingBuffer: true });
renderer.outputColorSpace = THREE.SRGBColorSpace;
document.body.appendChild(renderer.domElement);

const scene = new THREE.Scene();
// A key light from the upper front right, a fill from the left, and sky/ground ambience: close
// to the studio light Avatara's renderer uses.
scene.add(new THREE.HemisphereLight(0xffffff, 0x404040, 1.2));
const key = new THREE.DirectionalLight(0xffffff, 2.2);
key.position.set(0.6, 1.0, 1.4);
scene.add(key);
const fill = new THREE.DirectionalLight(0xffffff, 0.6);
fill.position.set(-1.0, 0.3, 0.8);
scene.add(fill);

const camera = new THREE.PerspectiveCamera(25, 1, 0.01, 100);
let gltf = null;
let mixer = null;
let vrm = null;

function morphMeshes() {
  const meshes = [];
  gltf.scene.traverse((o) => { if (o.isMesh && o.morphTargetDictionary) meshes.push(o); });
  return meshes;
}

window.avatara = {
  async load(url) {
    gltf = await new GLTFLoader().loadAsync(url);
    scene.add(gltf.scene);
    if (gltf.animations.length) mixer = new THREE.AnimationMixer(gltf.scene);
    const names = morphMeshes().map((m) => m.name);
    return { meshes: names, animations: gltf.animations.map((a) => ({ name: a.name, duration: a.duration })),
             targets: morphMeshes()[0] ? Object.keys(morphMeshes()[0].morphTargetDictionary) : [] };
  },
  // A VRM through @pixiv/three-vrm: what it found of the humanoid, the expressions and the meta.
  async loadVrm(url) {
    const loader = new GLTFLoader();
    loader.register((parser) => new VRMLoaderPlugin(parser));
    gltf = await loader.loadAsync(url);
    vrm = gltf.userData.vrm;
    if (!vrm) throw new Error('three-vrm found no VRM in the file');
    scene.add(vrm.scene);
    vrm.update(0);
    const bones = Object.keys(vrm.humanoid.humanBones).filter((name) => vrm.humanoid.getRawBoneNode(name));
    const box = new THREE.Box3().setFromObject(vrm.scene);
    return { meta: { name: vrm.meta.name, authors: vrm.meta.authors, licenseUrl: vrm.meta.licenseUrl, version: vrm.meta.metaVersion },
             humanBones: bones, expressions: vrm.expressionManager.expressions.map((e) => e.expressionName),
             lookAt: vrm.lookAt ? vrm.lookAt.applier.type ?? 'present' : null,
             box: { min: box.min.toArray(), max: box.max.toArray() },
             bonePositions: Object.fromEntries(bones.map((name) => [name, vrm.humanoid.getRawBoneNode(name).getWorldPosition(new THREE.Vector3()).toArray()])) };
  },
  // expressions: {vrmExpressionName: weight} on the loaded VRM; every other one goes to 0.
  setExpressions(weights) {
    if (!vrm) return Object.keys(weights);
    const missing = [];
    for (const e of vrm.expressionManager.expressions) vrm.expressionManager.setValue(e.expressionName, 0);
    for (const [name, w] of Object.entries(weights)) {
      if (vrm.expressionManager.getExpression(name)) vrm.expressionManager.setValue(name, w);
      else missing.push(name);
    }
    vrm.update(0);
    return missing;
  },
  // weights: {targetName: weight}; every other target goes to 0. Returns the names not found.
  setWeights(weights) {
    const missing = new Set(Object.keys(weights));
    for (const mesh of morphMeshes()) {
      mesh.morphTargetInfluences.fill(0);
      for (const [name, w] of Object.entries(weights)) {
        const i = mesh.morphTargetDictionary[name];
        if (i !== undefined) { mesh.morphTargetInfluences[i] = w; missing.delete(name); }
      }
    }
    return [...missing];
  },
  // The pose of the file's first animation at `seconds` (morph weights and joints).
  seek(seconds) {
    if (!mixer) return false;
    mixer.stopAllAction();
    const action = mixer.clipAction(gltf.animations[0]);
    action.play();
    mixer.setTime(seconds);
    return true;
  },
  setCamera({ eye, target, fov, near, far }) {
    camera.position.set(...eye);
    camera.fov = fov;
    camera.near = near;
    camera.far = far;
    camera.lookAt(new THREE.Vector3(...target));
  },
  // background: [r, g, b] in 0..1 (sRGB), or null for a transparent one.
  render(width, height, background) {
    renderer.setPixelRatio(1);
    renderer.setSize(width, height, false);
    camera.aspect = width / height;
    camera.updateProjectionMatrix();
    if (background) renderer.setClearColor(new THREE.Color().setRGB(...background, THREE.SRGBColorSpace), 1);
    else renderer.setClearColor(0x000000, 0);
    renderer.render(scene, camera);
    return renderer.domElement.toDataURL('image/png');
  },
};
window.avataraReady = true;
