// The 3D wake view: blades and wake filaments as three.js LineSegments, coloured by
// circulation, with orbit/zoom/pan. Draws only when something changes (no animation
// loop), so the view costs nothing while the workers compute.
import * as THREE from "three";
import { OrbitControls } from "three/addons/controls/OrbitControls.js";
import { formatQuantity } from "./numbers.js";
import { shownUnitText } from "./units.js";

// Diverging map (Moreland's cool-warm), from −1 (blue) through grey to +1 (red).
const STOPS = [
  [-1, [0.231, 0.298, 0.753]],
  [-0.5, [0.619, 0.745, 1.0]],
  [0, [0.867, 0.867, 0.867]],
  [0.5, [0.969, 0.722, 0.612]],
  [1, [0.706, 0.016, 0.149]],
];

function colormap(t, out, o) {
  const x = Math.max(-1, Math.min(1, t));
  for (let i = 1; i < STOPS.length; i++) {
    if (x <= STOPS[i][0]) {
      const [x0, c0] = STOPS[i - 1];
      const [x1, c1] = STOPS[i];
      const s = (x - x0) / (x1 - x0);
      out[o] = c0[0] + s * (c1[0] - c0[0]);
      out[o + 1] = c0[1] + s * (c1[1] - c0[1]);
      out[o + 2] = c0[2] + s * (c1[2] - c0[2]);
      return;
    }
  }
}

/** The 98th percentile of |Γ|: the colour range, so a few strong bound vortices do not wash out the wake. */
function colorRange(circ) {
  const n = circ.length;
  if (n === 0) return 1;
  const step = Math.max(1, Math.floor(n / 20000));
  const a = [];
  for (let i = 0; i < n; i += step) a.push(Math.abs(circ[i]));
  a.sort((x, y) => x - y);
  return a[Math.min(a.length - 1, Math.floor(0.98 * a.length))] || Math.max(...a) || 1;
}

/** True when WebGL runs on a software rasterizer (SwiftShader, llvmpipe), e.g. headless. */
function softwareGL() {
  try {
    const gl = document.createElement("canvas").getContext("webgl2");
    if (!gl) return false;
    const info = gl.getExtension("WEBGL_debug_renderer_info");
    const name = String(gl.getParameter(info ? info.UNMASKED_RENDERER_WEBGL : gl.RENDERER));
    gl.getExtension("WEBGL_lose_context")?.loseContext();
    return /swiftshader|llvmpipe|softpipe|software/i.test(name);
  } catch {
    return false;
  }
}

export class WakeView {
  /** @param {HTMLElement} host the element the canvas fills */
  constructor(host, legend) {
    this.host = host;
    this.legend = legend;
    this.data = {}; // model → { segments, circulation, outline }
    this.shown = null;
    this.renderer = null;
    this.framed = false;
  }

  ensureRenderer() {
    if (this.renderer) return true;
    try {
      // preserveDrawingBuffer: the canvas can be saved as PNG (and read back by tests).
      // No MSAA on a software rasterizer: it triples the cost of drawing a big wake there.
      this.renderer = new THREE.WebGLRenderer({ antialias: !softwareGL(), preserveDrawingBuffer: true });
    } catch (e) {
      this.host.querySelector(".wake-empty")?.replaceChildren(document.createTextNode("WebGL is not available: " + e.message));
      return false;
    }
    this.renderer.setPixelRatio(Math.min(2, window.devicePixelRatio || 1));
    this.renderer.setClearColor(0x161a20, 1);
    this.host.append(this.renderer.domElement);
    this.scene = new THREE.Scene();
    this.camera = new THREE.PerspectiveCamera(40, 1, 0.01, 1000);
    this.camera.up.set(0, 0, 1);
    this.controls = new OrbitControls(this.camera, this.renderer.domElement);
    this.controls.addEventListener("change", () => this.render());
    // Once the person orbits, zooms or pans, the view is theirs: a growing wake no longer reframes it.
    this.controls.addEventListener("start", () => { this.userMoved = true; });
    this.group = new THREE.Group();
    this.scene.add(this.group);
    this.axes = new THREE.AxesHelper(1);
    this.scene.add(this.axes);
    new ResizeObserver(() => this.resize()).observe(this.host);
    this.resize();
    return true;
  }

  /**
   * Creates the renderer and compiles the line shaders ahead of time (at page start),
   * so that showing the first wake does not block the main thread for long.
   */
  warmUp() {
    if (!this.ensureRenderer()) return;
    const g = new THREE.BufferGeometry();
    g.setAttribute("position", new THREE.BufferAttribute(new Float32Array(6), 3));
    g.setAttribute("color", new THREE.BufferAttribute(new Float32Array(6), 3));
    const a = new THREE.LineSegments(g, this.wakeMaterial());
    const b = new THREE.LineSegments(g, this.bladeMaterial());
    this.group.add(a, b);
    this.renderer.compile(this.scene, this.camera);
    this.group.remove(a, b);
    g.dispose();
  }

  wakeMaterial() {
    return (this._wakeMat ??= new THREE.LineBasicMaterial({ vertexColors: true, transparent: true, opacity: 0.9 }));
  }

  bladeMaterial() {
    return (this._bladeMat ??= new THREE.LineBasicMaterial({ color: 0xffffff }));
  }

  removeLines() {
    for (const c of [...this.group.children]) {
      c.geometry.dispose();
      this.group.remove(c);
    }
  }

  /** Stores a model's wake (typed arrays straight from the worker). */
  setData(model, wake) {
    this.data[model] = wake;
  }

  clear() {
    this.data = {};
    this.shown = null;
    this.framed = false;
    this.userMoved = false;
    if (this.group) {
      this.removeLines();
      this.render();
    }
    this.legend.hidden = true;
    const empty = this.host.querySelector(".wake-empty");
    if (empty) empty.hidden = false;
  }

  /** Shows one model's wake; the colour range is shared by all models held, so switching compares like with like. */
  show(model) {
    const d = this.data[model];
    if (!d || !this.ensureRenderer()) return false;
    this.shown = model;
    this.removeLines();
    const gmax = Math.max(...Object.values(this.data).map((w) => colorRange(w.circulation)));
    const nSeg = Math.floor(d.segments.length / 6);
    const colors = new Float32Array(nSeg * 6);
    for (let i = 0; i < nSeg; i++) {
      colormap(d.circulation[i] / gmax, colors, 6 * i);
      colors[6 * i + 3] = colors[6 * i];
      colors[6 * i + 4] = colors[6 * i + 1];
      colors[6 * i + 5] = colors[6 * i + 2];
    }
    const wg = new THREE.BufferGeometry();
    wg.setAttribute("position", new THREE.BufferAttribute(d.segments, 3));
    wg.setAttribute("color", new THREE.BufferAttribute(colors, 3));
    this.group.add(new THREE.LineSegments(wg, this.wakeMaterial()));
    if (d.outline && d.outline.length) {
      const bg = new THREE.BufferGeometry();
      bg.setAttribute("position", new THREE.BufferAttribute(d.outline, 3));
      this.group.add(new THREE.LineSegments(bg, this.bladeMaterial()));
    }
    const empty = this.host.querySelector(".wake-empty");
    if (empty) empty.hidden = true;
    // A free wake grows while it runs: each new wake is framed again until the person moves the view.
    if (!this.framed || !this.userMoved) this.frame(d);
    this.legend.hidden = false;
    // In the unit system chosen (units.js); the VTK export stays SI.
    this.legend.querySelector(".legend-title").textContent = `Γ (${shownUnitText("m²/s")})`;
    this.legend.querySelector("#legend-max").textContent = "≥ +" + formatQuantity(gmax, "circulation", "m²/s");
    this.legend.querySelector("#legend-min").textContent = "≤ −" + formatQuantity(gmax, "circulation", "m²/s");
    this.render();
    return true;
  }

  /**
   * Points the camera at the blades and the wake from an oblique view, at the nearest
   * distance at which every point of them is inside both of the view's angles (5% margin),
   * so the first view holds the whole disc and wake and fills the view.
   */
  frame(d) {
    const box = new THREE.Box3();
    const src = d.outline && d.outline.length ? d.outline : d.segments;
    const p = new THREE.Vector3();
    for (const arr of [src, d.segments]) for (let i = 0; i + 2 < arr.length; i += 3) box.expandByPoint(p.set(arr[i], arr[i + 1], arr[i + 2]));
    const center = box.getCenter(new THREE.Vector3());
    const size = box.getSize(new THREE.Vector3()).length() || 1;
    const dir = new THREE.Vector3(0.75, -0.95, 0.55).normalize(); // from the centre to the camera
    const right = new THREE.Vector3().crossVectors(dir, this.camera.up).negate().normalize();
    const up = new THREE.Vector3().crossVectors(right, dir).negate().normalize();
    const tanV = Math.tan(THREE.MathUtils.degToRad(this.camera.fov / 2)) / 1.05;
    const tanH = tanV * (this.camera.aspect || 1);
    // A point at offsets (x right, y up, w toward the camera) is in view from distance D when |x| ≤ (D − w) tanH and |y| ≤ (D − w) tanV.
    let distance = 0;
    const q = new THREE.Vector3();
    for (const arr of [src, d.segments]) {
      for (let i = 0; i + 2 < arr.length; i += 3) {
        q.set(arr[i], arr[i + 1], arr[i + 2]).sub(center);
        const w = q.dot(dir);
        distance = Math.max(distance, w + Math.abs(q.dot(right)) / tanH, w + Math.abs(q.dot(up)) / tanV);
      }
    }
    if (!(distance > 0)) distance = size;
    this.camera.position.copy(center).addScaledVector(dir, distance);
    this.camera.near = size / 1000;
    this.camera.far = size * 20;
    this.camera.updateProjectionMatrix();
    this.controls.target.copy(center);
    this.controls.update();
    this.axes.scale.setScalar(size * 0.08);
    this.framed = true;
  }

  resize() {
    if (!this.renderer) return;
    const w = Math.max(1, this.host.clientWidth);
    const h = Math.max(1, this.host.clientHeight);
    this.renderer.setSize(w, h, false);
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
    this.render();
  }

  render() {
    if (this.renderer) this.renderer.render(this.scene, this.camera);
  }

  /** The canvas as a PNG blob (null before the first draw). */
  pngBlob() {
    if (!this.renderer) return Promise.resolve(null);
    this.render();
    return new Promise((res) => this.renderer.domElement.toBlob(res, "image/png"));
  }
}
