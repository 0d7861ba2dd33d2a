// SPDX-License-Identifier: GPL-3.0-or-later
//
// meshpress viewer: loads one or two .glb files (?a=URL[&b=URL]) with three.js, shows them
// side by side with orbit controls, and tells a test what it loaded:
//
//   window.meshpressResult = {files: [{url, triangles, materials: [name, ...],
//                                      meshes: [{name, material, triangles, ...}], ...}]}
//
// counted from the loaded three.js scene, then renders a frame and sets document.title to
// 'meshpress-viewer: ready' (or 'meshpress-viewer: error: <message>'). The title is the one
// signal a test waits for; the result is complete before it is set.

import * as THREE from 'three';
import { GLTFLoader } from 'three/addons/loaders/GLTFLoader.js';
import { DRACOLoader } from 'three/addons/loaders/DRACOLoader.js';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';

const TITLE = 'meshpress-viewer: ';
const DRACO_EXTENSION = 'KHR_draco_mesh_compression';

let finished = false;

// A readable message from whatever was thrown or rejected: an Error, a string, or (from
// DRACOLoader's worker) a message object whose `error` is the text.
function messageOf(error) {
  if (error === undefined || error === null) return 'unknown error';
  if (typeof error === 'string') return error;
  if (typeof error.message === 'string' && error.message) return error.message;
  if (error.error !== undefined && error.error !== error) return messageOf(error.error);
  try {
    return JSON.stringify(error);
  } catch {
    return String(error);
  }
}

// Ends the page in the error state: once, with the message in the title and on the page.
function fail(message) {
  if (finished) return;
  finished = true;
  const text = String(message).replace(/\s+/g, ' ').trim() || 'unknown error';
  console.error(`meshpress-viewer: ${text}`);
  window.meshpressResult = { ...(window.meshpressResult ?? { files: [] }), error: text };
  const box = document.getElementById('message');
  box.textContent = text;
  box.style.display = 'block';
  document.title = `${TITLE}error: ${text}`;
}

window.addEventListener('error', (event) => {
  // A browser notice, not a failure of the page.
  if (String(event.message).startsWith('ResizeObserver loop')) return;
  fail(event.message || messageOf(event.error));
});
window.addEventListener('unhandledrejection', (event) => fail(messageOf(event.reason)));

// The URLs to show, in order: ?a= then ?b=.
function requestedUrls() {
  const params = new URLSearchParams(window.location.search);
  return ['a', 'b'].map((key) => params.get(key)).filter((url) => url);
}

// The name of the glTF node or mesh behind a three.js object, unsanitised: three.js rewrites
// object names (PropertyBinding.sanitizeNodeName drops '/', '.', ':', '[' and ']'; duplicates
// get '_1' suffixes), so the original names are read from the glTF JSON through the
// parser's associations. The node is the nearest ancestor (or the object itself) that has one.
function gltfNames(gltf, object) {
  const { json, associations } = gltf.parser;
  const own = associations.get(object) ?? {};
  let holder = object;
  while (holder && associations.get(holder)?.nodes === undefined) holder = holder.parent;
  const nodeIndex = holder ? associations.get(holder).nodes : undefined;
  const node = nodeIndex !== undefined ? (json.nodes[nodeIndex].name ?? null) : null;
  const mesh = own.meshes !== undefined ? (json.meshes[own.meshes].name ?? null) : null;
  return { node, mesh, primitive: own.primitives ?? null };
}

// What a test compares with the publish report, counted from the three.js scene.
function describe(url, gltf) {
  const meshes = [];
  const materials = [];
  let triangles = 0;
  let vertices = 0;
  let nonTriangleObjects = 0;
  gltf.scene.traverse((object) => {
    if (object.isLine || object.isPoints) nonTriangleObjects += 1;
    if (!object.isMesh) return;
    const geometry = object.geometry;
    const position = geometry.getAttribute('position');
    // GLTFLoader turns strips and fans into lists, so every Mesh draws a triangle list.
    const corners = geometry.index ? geometry.index.count : (position?.count ?? 0);
    const count = corners / 3;
    const objectMaterials = Array.isArray(object.material) ? object.material : [object.material];
    const materialName = objectMaterials.map((m) => m?.name ?? '').join(',');
    for (const m of objectMaterials) {
      if (!materials.includes(m?.name ?? '')) materials.push(m?.name ?? '');
    }
    const names = gltfNames(gltf, object);
    meshes.push({
      name: names.node ?? names.mesh ?? object.name,
      material: materialName,
      triangles: count,
      node: names.node,
      mesh: names.mesh,
      primitive: names.primitive,
      object: object.name,
      vertices: position?.count ?? 0,
    });
    triangles += count;
    vertices += position?.count ?? 0;
  });
  const extensionsUsed = gltf.parser.json.extensionsUsed ?? [];
  const box = new THREE.Box3().setFromObject(gltf.scene);
  return {
    url,
    triangles,
    vertices,
    materials,
    meshes,
    nonTriangleObjects,
    draco: extensionsUsed.includes(DRACO_EXTENSION),
    extensionsUsed,
    bounds: box.isEmpty() ? null : { min: box.min.toArray(), max: box.max.toArray() },
  };
}

// One viewport: its own canvas, renderer, camera and orbit controls.
class View {
  constructor(container, label) {
    this.element = document.createElement('div');
    this.element.className = 'view';
    this.label = document.createElement('div');
    this.label.className = 'label';
    this.label.textContent = label;
    this.renderer = new THREE.WebGLRenderer({ antialias: true });
    this.renderer.setPixelRatio(window.devicePixelRatio);
    this.element.append(this.renderer.domElement, this.label);
    container.append(this.element);

    this.scene = new THREE.Scene();
    this.scene.background = new THREE.Color(0x1e2228);
    this.scene.add(new THREE.HemisphereLight(0xffffff, 0x3a3f46, 1.6));
    this.camera = new THREE.PerspectiveCamera(45, 1, 0.01, 1000);
    // A key light that moves with the camera, so every side one orbits to is lit.
    const key = new THREE.DirectionalLight(0xffffff, 2.0);
    key.position.set(1, 1.5, 2);
    this.camera.add(key);
    this.scene.add(this.camera);

    this.controls = new OrbitControls(this.camera, this.renderer.domElement);
    this.controls.addEventListener('change', () => this.render());
    new ResizeObserver(() => this.resize()).observe(this.element);
    this.resize();
  }

  resize() {
    const width = Math.max(1, this.element.clientWidth);
    const height = Math.max(1, this.element.clientHeight);
    this.renderer.setSize(width, height, false);
    this.camera.aspect = width / height;
    this.camera.updateProjectionMatrix();
    this.render();
  }

  // Adds the loaded scene and points the camera at its bounding sphere.
  show(object) {
    this.scene.add(object);
    const box = new THREE.Box3().setFromObject(object);
    const sphere = box.isEmpty() ? new THREE.Sphere(new THREE.Vector3(), 1)
      : box.getBoundingSphere(new THREE.Sphere());
    const radius = sphere.radius > 0 ? sphere.radius : 1;
    const fov = THREE.MathUtils.degToRad(this.camera.fov);
    const distance = (radius / Math.sin(fov / 2)) * 1.15;
    const direction = new THREE.Vector3(1, 0.6, 1.4).normalize();
    this.camera.position.copy(sphere.center).addScaledVector(direction, distance);
    this.camera.near = distance / 1000;
    this.camera.far = distance * 10;
    this.camera.updateProjectionMatrix();
    this.controls.target.copy(sphere.center);
    this.controls.update();
    this.render();
  }

  render() {
    this.renderer.render(this.scene, this.camera);
  }
}

function nextFrame() {
  return new Promise((resolve) => requestAnimationFrame(resolve));
}

async function main() {
  const urls = requestedUrls();
  if (urls.length === 0) throw new Error('no file given: open index.html?a=URL[&b=URL]');

  const draco = new DRACOLoader();
  // three's bundled decoder, found through the import map like three itself.
  draco.setDecoderPath(import.meta.resolve('three/examples/jsm/libs/draco/gltf/'));
  const loader = new GLTFLoader().setDRACOLoader(draco);

  const container = document.getElementById('views');
  const views = urls.map((url) => new View(container, url));
  const files = await Promise.all(urls.map(async (url, i) => {
    let gltf;
    try {
      gltf = await loader.loadAsync(url);
    } catch (error) {
      throw new Error(`${url}: ${messageOf(error)}`);
    }
    const file = describe(url, gltf);
    views[i].show(gltf.scene);
    views[i].label.textContent = `${url}\n${file.triangles} triangles, ${file.meshes.length} ` +
      `meshes, ${file.materials.length} materials${file.draco ? ', Draco' : ''}`;
    return file;
  }));
  draco.dispose();
  if (finished) return;

  window.meshpressResult = { files };
  for (const view of views) view.render();
  // Two frames: the first presents what was rendered, the second starts after it is on screen.
  await nextFrame();
  await nextFrame();
  if (!finished) {
    finished = true;
    document.title = `${TITLE}ready`;
  }
}

main().catch((error) => fail(messageOf(error)));
