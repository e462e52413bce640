// The replay page of one `panelsim run` (src/replay/page.cpp inlines this file, three.js and the
// run's data into replay.html). It draws the true scene from the recorded truth, the robot's
// belief beside it, and a timeline to move through the trial. Frames are the world's: z up.
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';

const data = JSON.parse(document.getElementById('replay-data').textContent);
const { trial, scene } = data;

// --- colours (the legend lists them) -------------------------------------------------------
const COLOURS = {
  arm: 0xc9ced4, ghost: 0x38d6ff, hull: 0xf2c12e, panel: 0x8a9099, valve: 0xd9342b, socket: 0x4a525c,
  connector: 0xff8c1a, obstacle: 0x8b5a2b, trueWaypoint: 0x2ecc40, believed: 0xff4fd8, frustum: 0xffffff,
  water: 0x5ac8fa, contact: 0xff1a1a,
};
const LEGEND = [
  ['arm', 'true arm (recorded joints)'], ['ghost', 'robot\u2019s belief: arm at its estimated joints'],
  ['hull', 'vehicle hull'], ['panel', 'panel'], ['valve', 'valve handle'], ['socket', 'hot-stab socket'],
  ['connector', 'hot-stab connector'], ['obstacle', 'obstacle'],
  ['trueWaypoint', 'true object frame (axes x red, y green, z blue) and waypoints'],
  ['believed', 'believed object frame (pale axes) and waypoints; ring: the target being servoed'],
  ['frustum', 'camera frustum'], ['water', 'water current (1 m of arrow per 0.5 m/s)'],
  ['contact', 'arm contact the referee recorded'],
];

// --- frames: quantised, delta-coded columns (src/replay/frames.hpp) --------------------------
const F = data.frames;
const count = F.count;
function decode(column) {
  const out = new Float64Array(count);
  const parts = column.data.split(',');
  let value = 0, i = 0;
  for (let k = 0; k < parts.length; k++) {
    const p = parts[k];
    if (k === 0) value = Number(p);
    else if (p[0] === 'z') {
      for (let n = Number(p.slice(1)); n > 0; n--) out[i++] = value * column.unit;
      continue;
    } else value += Number(p);
    out[i++] = value * column.unit;
  }
  return out;
}
const frames = {
  time: decode(F.time), phase: decode(F.phase),
  qTrue: F.q_true.map(decode), qEst: F.q_est.map(decode), jawTrue: decode(F.jaw_true), jawEst: decode(F.jaw_est),
  vehicle: F.vehicle.map(decode), connector: F.connector.map(decode), valve: decode(F.valve_angle),
  depth: decode(F.connector_depth), water: F.water.map(decode), wristCurrent: decode(F.wrist_current),
  eeError: decode(F.ee_error), grasp: decode(F.grasp),
};
// The value of an event list ([frame, value], ...) at frame i.
function eventAt(events, i) {
  let value = null;
  for (const [at, v] of events) { if (at <= i) value = v; else break; }
  return value;
}
function frameAt(t) {  // the last frame at or before t
  let lo = 0, hi = count - 1;
  while (lo < hi) { const mid = (lo + hi + 1) >> 1; if (frames.time[mid] <= t) lo = mid; else hi = mid - 1; }
  return lo;
}

// --- poses ----------------------------------------------------------------------------------
function poseMatrix(p) {  // [x, y, z, qx, qy, qz, qw]
  return new THREE.Matrix4().compose(new THREE.Vector3(p[0], p[1], p[2]), new THREE.Quaternion(p[3], p[4], p[5], p[6]).normalize(),
                                     new THREE.Vector3(1, 1, 1));
}
function columnsPose(columns, i) { return poseMatrix(columns.map((c) => c[i])); }
function place(object, matrix) { object.matrixAutoUpdate = false; object.matrix.copy(matrix); object.matrixWorldNeedsUpdate = true; }

// --- meshes ---------------------------------------------------------------------------------
function geometryOf(mesh) {
  const g = new THREE.BufferGeometry();
  g.setAttribute('position', new THREE.Float32BufferAttribute(mesh.vertices.map((v) => v * mesh.unit), 3));
  g.setIndex(mesh.triangles);
  const flat = g.toNonIndexed();  // flat shading: the meshes are machined parts with sharp edges
  flat.computeVertexNormals();
  return flat;
}
function solid(colour, options = {}) {
  return new THREE.MeshStandardMaterial({ color: colour, metalness: 0.15, roughness: 0.7, side: THREE.DoubleSide, ...options });
}
function meshObject(mesh, material) { return new THREE.Mesh(geometryOf(mesh), material); }

// A frame's axes: x red, y green, z blue; `pale` for a belief.
function axes(length, pale) {
  const g = new THREE.BufferGeometry();
  g.setAttribute('position', new THREE.Float32BufferAttribute([0, 0, 0, length, 0, 0, 0, 0, 0, 0, length, 0, 0, 0, 0, 0, 0, length], 3));
  const c = pale ? [1, .6, .6, 1, .6, .6, .6, 1, .6, .6, 1, .6, .6, .6, 1, .6, .6, 1] : [1, 0, 0, 1, 0, 0, 0, 1, 0, 0, 1, 0, 0, 0, 1, 0, 0, 1];
  g.setAttribute('color', new THREE.Float32BufferAttribute(c, 3));
  return new THREE.LineSegments(g, new THREE.LineBasicMaterial({ vertexColors: true, depthTest: false, transparent: true, opacity: pale ? 0.8 : 1 }));
}
function dot(radius, colour, opacity = 1) {
  return new THREE.Mesh(new THREE.SphereGeometry(radius, 16, 10),
                        new THREE.MeshBasicMaterial({ color: colour, transparent: opacity < 1, opacity, depthTest: opacity === 1 }));
}

// --- the renderer, the camera and the controls ------------------------------------------------
const container = document.getElementById('view');
const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
renderer.setPixelRatio(window.devicePixelRatio);
renderer.setSize(window.innerWidth, window.innerHeight);
container.appendChild(renderer.domElement);
const world = new THREE.Scene();
const WATER = new THREE.Color(0x0b2233);
world.background = WATER;
world.add(new THREE.HemisphereLight(0xdfefff, 0x1a2a33, 1.6));
const sun = new THREE.DirectionalLight(0xffffff, 1.8);
sun.position.set(1, -2, 4);
world.add(sun);
const camera = new THREE.PerspectiveCamera(45, window.innerWidth / window.innerHeight, 0.02, 50);
camera.up.set(0, 0, 1);
const controls = new OrbitControls(camera, renderer.domElement);
controls.enableDamping = false;

// --- the arm: the kinematic tree of the URDF, posed from joint values -------------------------
const arm = scene.arm;
function buildArm(material) {
  const root = new THREE.Group();
  const links = arm.links.map((link) => {
    const o = new THREE.Group();
    o.name = link.name;
    o.matrixAutoUpdate = false;
    for (const m of link.meshes) o.add(meshObject(m, material));
    root.add(o);
    return o;
  });
  root.matrixAutoUpdate = false;
  world.add(root);
  return { root, links, material };
}
const jointMotion = new THREE.Matrix4();
// Sets every link's pose in the arm's root frame, then the root so that the base link lands at wMb.
function poseArm(a, q, jaw, wMb) {
  const M = arm.links.map(() => new THREE.Matrix4());
  arm.links.forEach((link, l) => {
    if (link.parent < 0) return;
    const j = link.joint;
    let value = 0;
    if (j.drive) value = (j.drive.jaw ? jaw : q[j.drive.q]) * j.drive.multiplier + j.drive.offset;
    const axis = new THREE.Vector3(...j.axis);
    if (j.type === 'prismatic') jointMotion.makeTranslation(axis.multiplyScalar(value));
    else if (j.type === 'fixed') jointMotion.identity();
    else jointMotion.makeRotationAxis(axis, value);
    M[l].copy(M[link.parent]).multiply(poseMatrix(j.origin)).multiply(jointMotion);
  });
  M.forEach((m, l) => { a.links[l].matrix.copy(m); a.links[l].matrixWorldNeedsUpdate = true; });
  place(a.root, wMb.clone().multiply(M[arm.base].clone().invert()));
  return M;
}
const trueArm = buildArm(solid(COLOURS.arm, { metalness: 0.35 }));
const ghostArm = buildArm(solid(COLOURS.ghost, { transparent: true, opacity: 0.38, depthWrite: false }));
ghostArm.root.renderOrder = 2;

// --- vehicle, panel, devices, obstacles ----------------------------------------------------------
const vehicle = new THREE.Group();
vehicle.add(meshObject(scene.vehicle.mesh, solid(COLOURS.hull)));
world.add(vehicle);
const aMb = poseMatrix(scene.aMb);
const panel = new THREE.Group();
place(panel, poseMatrix(scene.panel.wMp));
panel.add(meshObject(scene.panel.mesh, solid(COLOURS.panel)));
world.add(panel);
const valveClosed = poseMatrix(scene.panel.valve.pMo);
const valve = meshObject(scene.panel.valve.mesh, solid(COLOURS.valve));
panel.add(valve);
const socketFrame = poseMatrix(scene.panel.hotstab.pMo);
const socket = meshObject(scene.panel.hotstab.socket, solid(COLOURS.socket));
place(socket, socketFrame);
panel.add(socket);
const connector = meshObject(scene.panel.hotstab.connector, solid(COLOURS.connector));
world.add(connector);
for (const o of scene.panel.obstacles) {
  const m = meshObject(o.mesh, solid(COLOURS.obstacle));
  place(m, poseMatrix(o.pMx));
  panel.add(m);
}

// --- markers, with their ArUco modules and white plates ------------------------------------------
for (const marker of scene.markers) {
  const cells = marker.side, quiet = Math.round(marker.quiet_zone / marker.size * cells * 8), px = cells * 8 + 2 * quiet;
  const canvas = document.createElement('canvas');
  canvas.width = canvas.height = px;
  const g = canvas.getContext('2d');
  g.fillStyle = '#ffffff';
  g.fillRect(0, 0, px, px);
  g.fillStyle = '#000000';
  for (let r = 0; r < cells; r++)
    for (let c = 0; c < cells; c++) if (!marker.white[r * cells + c]) g.fillRect(quiet + c * 8, quiet + r * 8, 8, 8);
  const texture = new THREE.CanvasTexture(canvas);
  texture.magFilter = THREE.NearestFilter;
  texture.colorSpace = THREE.SRGBColorSpace;
  const plate = marker.size * px / (cells * 8);
  const m = new THREE.Mesh(new THREE.PlaneGeometry(plate, plate), new THREE.MeshBasicMaterial({ map: texture, side: THREE.DoubleSide }));
  // Lifted half a millimetre off its face, so the plate never flickers into the body under it.
  place(m, poseMatrix(marker.pose).multiply(new THREE.Matrix4().makeTranslation(0, 0, 0.0005)));
  const parent = marker.attached_to === 'panel' ? panel : trueArm.links[arm.links.findIndex((l) => l.name === marker.attached_to)];
  (parent || world).add(m);
}

// --- object frames and waypoints: the truth and the robot's belief ---------------------------------
const tasks = ['valve', 'hotstab'];
const objectOnPanel = { valve: valveClosed, hotstab: socketFrame };
for (const task of tasks) {
  const frame = new THREE.Group();
  place(frame, objectOnPanel[task]);
  frame.add(axes(0.08, false));
  for (const w of scene.waypoints[task]) {
    const d = dot(0.006, COLOURS.trueWaypoint);
    d.position.set(0, 0, w.offset);
    frame.add(d);
  }
  panel.add(frame);
}
const believed = new THREE.Group();  // in the true arm base frame, posed per frame
believed.add(axes(0.08, true));
const believedWaypoints = new THREE.Group();
believed.add(believedWaypoints);
world.add(believed);
const target = new THREE.Mesh(new THREE.TorusGeometry(0.014, 0.0025, 8, 24), new THREE.MeshBasicMaterial({ color: COLOURS.believed }));
world.add(target);
let believedTask = null;
function showBelievedWaypoints(task) {
  if (task === believedTask) return;
  believedTask = task;
  believedWaypoints.clear();
  for (const w of scene.waypoints[task] || []) {
    const d = dot(0.006, COLOURS.believed, 0.85);
    d.position.set(0, 0, w.offset);
    believedWaypoints.add(d);
  }
}

// --- the camera's frustum (true mount), the current's arrow, contacts ---------------------------------
const frusta = scene.cameras.map((c) => {
  const depth = 0.35, corners = [[0, 0], [c.width, 0], [c.width, c.height], [0, c.height]]
    .map(([u, v]) => [(u - c.cx) / c.fx * depth, (v - c.cy) / c.fy * depth, depth]);
  const p = [];
  for (let k = 0; k < 4; k++) p.push(0, 0, 0, ...corners[k], ...corners[k], ...corners[(k + 1) % 4]);
  const g = new THREE.BufferGeometry();
  g.setAttribute('position', new THREE.Float32BufferAttribute(p, 3));
  const lines = new THREE.LineSegments(g, new THREE.LineBasicMaterial({ color: COLOURS.frustum }));
  world.add(lines);
  return { lines, aMc: poseMatrix(c.aMc) };
});
const water = new THREE.ArrowHelper(new THREE.Vector3(1, 0, 0), new THREE.Vector3(), 0.1, COLOURS.water, 0.06, 0.035);
world.add(water);
const contacts = (trial.contacts || []).map((c) => {
  const d = dot(0.012, COLOURS.contact);
  d.position.set(...c.point_m);
  d.visible = false;
  world.add(d);
  return { ...c, marker: d };
});
const CONTACT_SHOWN = 1.5;  // s that a contact's marker stays after it began

// --- one frame ---------------------------------------------------------------------------------------
let current = 0;
const tip = new THREE.Vector3();
function show(i) {
  current = Math.max(0, Math.min(count - 1, i | 0));
  const wMa = columnsPose(frames.vehicle, current);
  place(vehicle, wMa);
  const wMb = wMa.clone().multiply(aMb);
  const qTrue = frames.qTrue.map((c) => c[current]), qEst = frames.qEst.map((c) => c[current]);
  const M = poseArm(trueArm, qTrue, frames.jawTrue[current], wMb);
  poseArm(ghostArm, qEst, frames.jawEst[current], wMb);
  tip.setFromMatrixPosition(trueArm.root.matrix.clone().multiply(M[arm.tip]));
  place(valve, valveClosed.clone().multiply(new THREE.Matrix4().makeRotationZ(frames.valve[current])));
  place(connector, columnsPose(frames.connector, current));
  const task = F.phases[frames.phase[current]][0];
  const bMo = eventAt(F.believed_object, current);
  believed.visible = bMo !== null;
  if (bMo) { place(believed, wMb.clone().multiply(poseMatrix(bMo))); showBelievedWaypoints(task); }
  const aim = eventAt(F.target, current);
  target.visible = aim !== null;
  if (aim) {
    target.position.set(...aim).applyMatrix4(wMb);
    target.quaternion.setFromRotationMatrix(bMo ? wMb.clone().multiply(poseMatrix(bMo)) : wMb);
  }
  for (const f of frusta) place(f.lines, wMa.clone().multiply(f.aMc));
  const flow = new THREE.Vector3(...frames.water.map((c) => c[current]));
  const speed = flow.length();
  water.visible = speed > 1e-3;
  if (water.visible) {
    water.position.setFromMatrixPosition(wMa).add(new THREE.Vector3(0, 0, 0.9));
    water.setDirection(flow.clone().normalize());
    water.setLength(Math.max(0.08, 2 * speed), 0.06, 0.035);
  }
  const t = frames.time[current];
  for (const c of contacts) c.marker.visible = t >= c.time_s && t < c.time_s + CONTACT_SHOWN;
  updateReadout();
  if (follow.checked) followGripper();
  scrub.value = String(current);
  clock.textContent = `t = ${t.toFixed(2)} s of ${frames.time[count - 1].toFixed(2)} s`;
}

// --- follow the gripper: the orbit's centre rides on the true end-effector ------------------------------
const follow = document.getElementById('follow');
function followGripper() {
  camera.position.add(tip.clone().sub(controls.target));
  controls.target.copy(tip);
}
follow.addEventListener('change', () => {
  if (follow.checked) {
    // Close in on the gripper, keeping the direction of view.
    const back = camera.position.clone().sub(controls.target).setLength(0.6);
    controls.target.copy(tip);
    camera.position.copy(tip).add(back);
  }
  render();
});

// --- the text: the trial, and the numbers at the cursor -------------------------------------------------
const escapeHtml = (s) => String(s).replace(/[&<>"]/g, (c) => ({ '&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;' }[c]));
function summaryHtml() {
  let html = `<b>panelsim run</b> \u2014 world ${escapeHtml(scene.world)}, seed ${escapeHtml(data.seed)}, ` +
             `visual kinematic controller ${trial.visual_kinematic_controller ? 'on' : 'off'}<br>`;
  for (const t of trial.tasks || []) {
    html += `${escapeHtml(t.task)}: ` + (t.success ? '<span class="ok">succeeded</span>'
      : `<span class="failed">failed at ${escapeHtml(t.failed_phase)}: ${escapeHtml(t.reason)}</span>`) + ` (${t.duration_s.toFixed(1)} s)<br>`;
  }
  if (trial.study) html += `study ${escapeHtml(trial.study.dir)}, trial ${trial.study.trial}<br>`;
  return html;
}
document.getElementById('summary').innerHTML = summaryHtml();
document.getElementById('legend').innerHTML = '<details><summary>colours</summary>' + LEGEND.map(([k, text]) =>
  `<div><span style="background:#${COLOURS[k].toString(16).padStart(6, '0')}"></span>${escapeHtml(text)}</div>`).join('') + '</details>';
const readout = document.getElementById('readout');
const deg = (r) => (r * 180 / Math.PI).toFixed(2);
function updateReadout() {
  const i = current, t = frames.time[i];
  const [task, phase] = F.phases[frames.phase[i]];
  const record = (trial.phases || []).find((p) => p.task === task && p.phase === phase && t >= p.start_s - 1e-9 && t <= p.end_s + 1e-9);
  let html = `<b>${escapeHtml(task)} \u00b7 ${escapeHtml(phase)}</b>` +
             (record && !record.ok ? ` <span class="failed">failed: ${escapeHtml(record.reason)}</span>` : '') +
             '<table><tr><td>joint</td><td>true \u00b0</td><td>believed \u00b0</td><td>error \u00b0</td></tr>';
  arm.joints.forEach((name, k) => {
    const a = frames.qTrue[k][i], b = frames.qEst[k][i];
    html += `<tr><td>${escapeHtml(name)}</td><td>${deg(a)}</td><td>${deg(b)}</td><td>${deg(b - a)}</td></tr>`;
  });
  html += `<tr><td>jaw</td><td>${deg(frames.jawTrue[i])}</td><td>${deg(frames.jawEst[i])}</td><td>${deg(frames.jawEst[i] - frames.jawTrue[i])}</td></tr></table>`;
  html += `wrist current ${frames.wristCurrent[i].toFixed(3)} A<br>` +
          `end-effector error (true \u2212 believed) ${(1000 * frames.eeError[i]).toFixed(1)} mm<br>` +
          `valve ${deg(frames.valve[i])}\u00b0 \u00b7 connector in ${(1000 * frames.depth[i]).toFixed(1)} mm \u00b7 grasp ${['none', 'valve', 'hotstab'][frames.grasp[i]]}<br>`;
  const reached = (trial.waypoint_errors || []).filter((e) => e.task === task && e.time_s <= t + 1e-9);
  if (reached.length) {
    html += 'waypoints reached (true \u2212 believed, true \u2212 target): ' +
            reached.map((e) => `${escapeHtml(e.waypoint)} ${(1000 * e.believed_error_m).toFixed(1)}/${(1000 * e.target_error_m).toFixed(1)} mm`).join(', ') + '<br>';
  }
  const touching = contacts.filter((c) => c.marker.visible);
  if (touching.length) html += `<span id="contact">contact ${touching.map((c) => `${escapeHtml(c.pair)} at t = ${c.time_s.toFixed(2)} s`).join(', ')}</span>`;
  readout.innerHTML = html;
}

// --- the timeline: phases marked, play, pause, scrub and speed ----------------------------------------
const scrub = document.getElementById('scrub'), clock = document.getElementById('clock');
const playButton = document.getElementById('play'), speed = document.getElementById('speed');
scrub.max = String(count - 1);
const duration = Math.max(frames.time[count - 1], 1e-3);
function drawPhases() {
  const canvas = document.getElementById('phases');
  const w = canvas.clientWidth, h = canvas.clientHeight;
  canvas.width = w; canvas.height = h;
  const g = canvas.getContext('2d');
  const palette = ['#2f6f8f', '#3f8f6f', '#6f5f9f', '#8f7f3f', '#2f8f8f', '#7f4f6f'];
  (trial.phases || []).forEach((p, k) => {
    const x0 = p.start_s / duration * w, x1 = Math.max(x0 + 2, p.end_s / duration * w);
    g.fillStyle = p.ok ? palette[k % palette.length] : '#d9342b';
    g.fillRect(x0, 0, x1 - x0, h - 4);
  });
  g.fillStyle = '#ff1a1a';
  for (const c of contacts) g.fillRect(c.time_s / duration * w - 1, h - 4, 3, 4);
  canvas.title = (trial.phases || []).map((p) => `${p.task} ${p.phase} ${p.start_s.toFixed(2)}\u2013${p.end_s.toFixed(2)} s${p.ok ? '' : ' FAILED'}`).join('\n');
}
let playing = false, playhead = 0, lastWall = null;
function setPlaying(on) {
  playing = on;
  playButton.innerHTML = on ? '&#10074;&#10074;' : '&#9654;';
  if (on && current >= count - 1) show(0);
  playhead = frames.time[current];
  lastWall = null;
}
playButton.addEventListener('click', () => setPlaying(!playing));
scrub.addEventListener('input', () => { show(Number(scrub.value)); playhead = frames.time[current]; render(); });
window.addEventListener('keydown', (e) => { if (e.code === 'Space' && e.target.tagName !== 'SELECT') { e.preventDefault(); setPlaying(!playing); } });

// --- the view ------------------------------------------------------------------------------------------
function defaultView() {
  // From beside the vehicle, three-quarters toward the panel, the arm and the panel in view.
  const wMb = columnsPose(frames.vehicle, 0).multiply(aMb);
  const base = new THREE.Vector3().setFromMatrixPosition(wMb);
  const face = new THREE.Vector3().setFromMatrixPosition(panel.matrix);
  const normal = new THREE.Vector3(0, 0, 1).transformDirection(panel.matrix);
  const side = new THREE.Vector3().crossVectors(normal, new THREE.Vector3(0, 0, 1)).normalize();
  const centre = base.clone().lerp(face, 0.6).add(new THREE.Vector3(0, 0, -0.15));
  controls.target.copy(centre);
  camera.position.copy(centre).addScaledVector(side, 1.35).addScaledVector(normal, 1.1).add(new THREE.Vector3(0, 0, 0.25));
  camera.lookAt(centre);
  controls.update();
}
function render() { renderer.render(world, camera); }
controls.addEventListener('change', render);
window.addEventListener('resize', () => {
  camera.aspect = window.innerWidth / window.innerHeight;
  camera.updateProjectionMatrix();
  renderer.setSize(window.innerWidth, window.innerHeight);
  drawPhases();
  render();
});
function loop(now) {
  if (playing) {
    if (lastWall !== null) playhead += (now - lastWall) / 1000 * Number(speed.value);
    lastWall = now;
    const i = frameAt(playhead);
    if (i !== current) show(i);
    if (playhead >= frames.time[count - 1]) setPlaying(false);
    render();
  }
  requestAnimationFrame(loop);
}

// --- for tests and scripts: window.panelsimReplay ------------------------------------------------------
// probe({arm: 'true' | 'ghost', links: [names]}) draws only those links, white on black, unlit, so a
// test can compare their pixels with where the true kinematics project them; probe(null) undoes it.
const probeMaterial = new THREE.MeshBasicMaterial({ color: 0xffffff, side: THREE.DoubleSide });
function unprobe() {
  world.traverse((o) => {
    if (o.userData.probeMaterial) { o.material = o.userData.probeMaterial; delete o.userData.probeMaterial; }
    if ('probeVisible' in o.userData) { o.visible = o.userData.probeVisible; delete o.userData.probeVisible; }
  });
  world.background = WATER;
}
function probe(request) {
  unprobe();
  document.body.classList.toggle('probe', !!request);
  if (!request) { show(current); render(); return; }
  world.traverse((o) => { if (o.isMesh || o.isLine) { o.userData.probeVisible = o.visible; o.visible = false; } });
  const a = request.arm === 'ghost' ? ghostArm : trueArm;
  a.links.forEach((link, l) => {
    if (!request.links.includes(arm.links[l].name)) return;
    for (const m of link.children) {
      if (m.material !== a.material) continue;  // a marker on the link stays hidden
      m.visible = true;
      m.userData.probeMaterial = m.material;
      m.material = probeMaterial;
    }
  });
  world.background = new THREE.Color(0x000000);
  render();
}
window.panelsimReplay = {
  frames: count,
  duration: frames.time[count - 1],
  time: (i) => frames.time[i],
  frame: () => current,
  setFrame(i) { show(i); render(); return current; },
  setTime(t) { show(frameAt(t)); render(); return current; },
  cameraMatrices() {
    camera.updateMatrixWorld();
    return { view: camera.matrixWorldInverse.elements.slice(), projection: camera.projectionMatrix.elements.slice(),
             width: renderer.domElement.width, height: renderer.domElement.height };
  },
  probe,
  ready: false,
};

defaultView();
show(0);
drawPhases();
render();
const start = new URLSearchParams(location.hash.slice(1));
if (start.has('t')) window.panelsimReplay.setTime(Number(start.get('t')));
if (start.has('follow')) { follow.checked = true; follow.dispatchEvent(new Event('change')); }
if (start.has('play')) setPlaying(true);
window.panelsimReplay.ready = true;
document.title = `panelsim replay: ${scene.world}, seed ${data.seed}`;
requestAnimationFrame(loop);
