// The suitkf view page: draws the tracks the server offers (a log and optionally the raw motion,
// or a live controller) as 3D skeletons with three.js, with playback controls, constraint
// violations coloured, and window.suitkfView for scripts and tests (docs/view.md).
import * as THREE from 'three';
import { OrbitControls } from './OrbitControls.js';
import { jointPositions, leafTips } from './kinematics.js';

const CHUNK = 1000;            // frames per /api/frames request
const LIVE_POLL_MS = 15;       // pause between live polls
const SIDE_BY_SIDE_M = 1.2;    // how far the raw skeleton moves aside in the side-by-side layout
const STYLE = [
  { joint: 0x4fa3ff, bone: 0xdde6f0, opacity: 1.0 },   // track 0: the pose (filtered)
  { joint: 0xff9f40, bone: 0xffc890, opacity: 0.55 },  // track 1: the raw sensor pose
];
const VIOLATION = 0xff2a2a;
const PREDICTED = 0x8a8f96;

const $ = (id) => document.getElementById(id);
const api = {
  ready: false, mode: null, error: null, framesDrawn: 0,
  play() { state.playing = true; syncButtons(); },
  pause() { state.playing = false; syncButtons(); },
  seek(index) { seekFrame(index); },
  setSpeed(s) { state.speed = Number(s); $('speed').value = String(s); },
  setLayout(l) { $('layout').value = l; applyLayout(); },
  state() { return snapshot(); },
  jointPositions(track = 0) { return drawnPositions(track); },
};
window.suitkfView = api;

const state = {
  tracks: [], playing: true, speed: 1, time: 0, clock: 0, mainIndex: 0, live: null,
  lastStamp: null,
};

function fail(message) {
  api.error = message;
  $('error').hidden = false;
  $('error').textContent = message;
}

async function getJson(url) {
  const r = await fetch(url, { cache: 'no-store' });
  const body = await r.json().catch(() => ({ error: `bad JSON from ${url}` }));
  if (!r.ok) {
    const e = new Error(body.error || `${url}: HTTP ${r.status}`);
    e.status = r.status;
    throw e;
  }
  return body;
}

// ---------------------------------------------------------------------------------------------
// The scene

let renderer, scene, camera, controls;

function makeScene() {
  try {
    renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
  } catch (e) {
    throw new Error(`WebGL is not available in this browser: ${e.message}`);
  }
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  renderer.setSize(window.innerWidth, window.innerHeight);
  $('scene').appendChild(renderer.domElement);
  scene = new THREE.Scene();
  scene.background = new THREE.Color(0x1b1f24);
  camera = new THREE.PerspectiveCamera(45, window.innerWidth / window.innerHeight, 0.05, 200);
  camera.position.set(2.6, 1.7, 3.4);
  controls = new OrbitControls(camera, renderer.domElement);
  controls.target.set(0, 0.9, 0);
  controls.update();
  scene.add(new THREE.HemisphereLight(0xffffff, 0x30343a, 2.2));
  const sun = new THREE.DirectionalLight(0xffffff, 1.6);
  sun.position.set(3, 6, 4);
  scene.add(sun);
  const grid = new THREE.GridHelper(10, 20, 0x5a6470, 0x353c45);
  scene.add(grid);
  scene.add(new THREE.AxesHelper(0.3));
  window.addEventListener('resize', () => {
    camera.aspect = window.innerWidth / window.innerHeight;
    camera.updateProjectionMatrix();
    renderer.setSize(window.innerWidth, window.innerHeight);
  });
}

// A skeleton drawn as spheres at the joints and cylinders along the bones.
function makeRig(meta, style) {
  const group = new THREE.Group();
  const sphere = new THREE.SphereGeometry(0.028, 16, 12);
  const cylinder = new THREE.CylinderGeometry(0.012, 0.012, 1, 10);
  const transparent = style.opacity < 1;
  const joints = meta.joints.map(() => {
    const m = new THREE.Mesh(sphere, new THREE.MeshStandardMaterial({
      color: style.joint, transparent, opacity: style.opacity, roughness: 0.5 }));
    group.add(m);
    return m;
  });
  const boneMaterial = new THREE.MeshStandardMaterial({
    color: style.bone, transparent, opacity: style.opacity, roughness: 0.7 });
  const bones = [];
  meta.joints.forEach((j, i) => {
    if (j.parent < 0) return;
    const m = new THREE.Mesh(cylinder, boneMaterial);
    group.add(m);
    bones.push({ from: j.parent, to: i, mesh: m });
  });
  const tips = [];
  scene.add(group);
  return { group, joints, bones, tips, cylinder, boneMaterial, style, frame: null, index: -1 };
}

const UP = new THREE.Vector3(0, 1, 0);
function placeBone(mesh, a, b) {
  const va = new THREE.Vector3(...a), vb = new THREE.Vector3(...b);
  const d = vb.clone().sub(va);
  const length = d.length();
  mesh.visible = length > 1e-4;
  if (!mesh.visible) return;
  mesh.position.copy(va).addScaledVector(d, 0.5);
  mesh.quaternion.setFromUnitVectors(UP, d.divideScalar(length));
  mesh.scale.set(1, length, 1);
}

function drawFrame(track, index) {
  const rig = track.rig;
  const frame = track.frames[index];
  if (!rig || !frame) return;
  if (rig.index === index && rig.frame === frame) return;
  rig.frame = frame;
  rig.index = index;
  const joints = track.meta.joints;
  const p = jointPositions(joints, frame);
  const violated = new Map(frame.v.map(([j, deg]) => [j, deg]));
  rig.joints.forEach((m, i) => {
    m.position.set(p[i][0], p[i][1], p[i][2]);
    const predicted = frame.st[i] !== 0;
    const color = violated.has(i) ? VIOLATION : (predicted ? PREDICTED : rig.style.joint);
    m.material.color.setHex(color);
    m.scale.setScalar(violated.has(i) ? 1.5 : 1);
  });
  for (const b of rig.bones) placeBone(b.mesh, p[b.from], p[b.to]);
  const tips = leafTips(joints, frame, p);
  while (rig.tips.length < tips.length) {
    const m = new THREE.Mesh(rig.cylinder, rig.boneMaterial);
    rig.group.add(m);
    rig.tips.push(m);
  }
  tips.forEach((t, k) => placeBone(rig.tips[k], p[t.joint], t.at));
  api.framesDrawn += 1;
  if (track.id === 0) showViolations(track, frame);
}

function showViolations(track, frame) {
  const names = frame.v.map(([j, deg]) => `${track.meta.joints[j].name} +${deg.toFixed(1)}°`);
  $('violations').textContent = names.length ? `outside range: ${names.join(', ')}` : '';
}

// ---------------------------------------------------------------------------------------------
// Playback of files

function frameAtTime(track, t) {
  const f = track.frames;
  if (f.length === 0) return -1;
  let lo = 0, hi = f.length - 1;
  if (t <= f[0].t) return 0;
  while (lo < hi) {  // the last frame with f.t <= t
    const mid = (lo + hi + 1) >> 1;
    if (f[mid].t <= t + 1e-9) lo = mid; else hi = mid - 1;
  }
  return lo;
}

function main() { return state.tracks[0]; }

function seekFrame(index) {
  const m = main();
  if (!m || m.frames.length === 0) return;
  const i = Math.max(0, Math.min(m.frames.length - 1, Math.round(Number(index))));
  state.time = m.frames[i].t;
  update(0);
}

function loadedDuration() {
  const m = main();
  return m && m.frames.length ? m.frames[m.frames.length - 1].t : 0;
}

function update(dt) {
  if (state.live) return;
  const m = main();
  if (!m || m.frames.length === 0) return;
  if (state.playing) {
    state.time += dt * state.speed;
    const end = loadedDuration();
    if (state.time > end) state.time = m.frames.length < m.total ? end : 0;
  }
  for (const t of state.tracks) {
    const i = frameAtTime(t, state.time);
    if (i >= 0) drawFrame(t, i);
  }
  state.mainIndex = m.rig.index;
  $('scrub').max = String(Math.max(0, m.total - 1));
  if (document.activeElement !== $('scrub')) $('scrub').value = String(state.mainIndex);
  const f = m.frames[state.mainIndex];
  $('clock').textContent = `frame ${state.mainIndex + 1} / ${m.total}  seq ${f.seq}  ` +
    `${state.time.toFixed(2)} s` + (m.frames.length < m.total ? `  (loading ${m.frames.length})` : '');
}

async function loadFrames(track) {
  while (track.frames.length < track.total) {
    const body = await getJson(`/api/frames?track=${track.id}&from=${track.frames.length}&count=${CHUNK}`);
    if (body.frames.length === 0) break;
    for (const f of body.frames) track.frames.push(f);
  }
}

async function startFiles(info) {
  for (const t of info.tracks) {
    const meta = await getJson(`/api/skeleton?track=${t.id}`);
    const track = { id: t.id, meta, frames: [], total: meta.frames };
    track.rig = makeRig(meta, STYLE[Math.min(t.id, STYLE.length - 1)]);
    state.tracks.push(track);
    const line = document.createElement('div');
    line.textContent = `${meta.label}: ${meta.source} (${meta.skeleton}; ${meta.summary})`;
    $('sources').appendChild(line);
  }
  if (state.tracks.length > 1) {
    $('layout-row').hidden = false;
    $('legend-raw').hidden = false;
  }
  // The first chunk of every track, then the rest in the background while it plays.
  for (const t of state.tracks) {
    const body = await getJson(`/api/frames?track=${t.id}&from=0&count=${CHUNK}`);
    for (const f of body.frames) t.frames.push(f);
  }
  Promise.all(state.tracks.map(loadFrames)).catch((e) => fail(`loading frames: ${e.message}`));
  update(0);
}

// ---------------------------------------------------------------------------------------------
// Live

async function startLive() {
  $('live').hidden = false;
  $('playback').hidden = true;
  let meta = null;
  while (!meta) {
    try {
      meta = await getJson('/api/skeleton?track=live');
    } catch (e) {
      if (e.status !== 503) throw e;
      $('live-state').textContent = e.message;
      await refreshLiveStatus();
      await new Promise((r) => setTimeout(r, 250));
    }
  }
  const track = { id: 0, meta, frames: [], total: 0 };
  track.rig = makeRig(meta, STYLE[0]);
  state.tracks.push(track);
  const line = document.createElement('div');
  line.textContent = `${meta.label}: ${meta.source} (${meta.skeleton})`;
  $('sources').appendChild(line);
  state.live = { next: 0, hostToPageMs: null };
  pollLive(track);
}

async function refreshLiveStatus() {
  try {
    const body = await getJson('/api/live?after=0&max=1');
    showLiveStatus(body.status);
  } catch (e) { /* the next poll says it */ }
}

function showLiveStatus(s) {
  $('live-state').textContent = `${s.device}: ${s.state}`;
  const h = state.live && state.live.hostToPageMs !== null ?
    `${state.live.hostToPageMs.toFixed(1)} ms` : '-';
  $('latency').textContent =
    `latency: device→host +${s.latency_excess_ms.toFixed(1)} ms above best, host→page ${h}`;
  $('rate').textContent = `${s.rate_hz.toFixed(1)} Hz  ${s.poses} frames  ${s.missed} missed  ` +
    `${s.stale_segments} stale`;
}

async function pollLive(track) {
  for (;;) {
    try {
      const body = await getJson(`/api/live?after=${state.live.next}&max=64`);
      state.live.next = body.next;
      if (body.frames.length) {
        const f = body.frames[body.frames.length - 1];
        // Host receive time and the page's clock are the same machine's Unix clock.
        state.live.hostToPageMs = Date.now() - f.host_us / 1000;
        track.frames = [f];
        track.total += body.frames.length;
        drawFrame(track, 0);
        $('clock').textContent = `seq ${f.seq}`;
      }
      showLiveStatus(body.status);
    } catch (e) {
      $('live-state').textContent = `server: ${e.message}`;
    }
    await new Promise((r) => setTimeout(r, LIVE_POLL_MS));
  }
}

// ---------------------------------------------------------------------------------------------
// What scripts and tests read

function snapshot() {
  const m = main();
  const f = m && m.rig && m.rig.frame;
  return {
    mode: api.mode, playing: state.playing, speed: state.speed, time: state.time,
    clock: state.clock,
    frame: m && m.rig ? m.rig.index : -1, sequence: f ? f.seq : null,
    loaded: m ? m.frames.length : 0, total: m ? m.total : 0, framesDrawn: api.framesDrawn,
    tracks: state.tracks.length, hostToPageMs: state.live ? state.live.hostToPageMs : null,
  };
}

// The joint positions as drawn (the spheres' positions, metres, in the track's own world frame,
// before the side-by-side shift), with the frame they belong to.
function drawnPositions(trackId) {
  const t = state.tracks[trackId];
  if (!t || !t.rig || !t.rig.frame) return null;
  return {
    track: trackId, frame: state.live ? null : t.rig.index, sequence: t.rig.frame.seq,
    time: t.rig.frame.t, names: t.meta.joints.map((j) => j.name),
    positions: t.rig.joints.map((m) => [m.position.x, m.position.y, m.position.z]),
    violations: t.rig.frame.v,
    colors: t.rig.joints.map((m) => m.material.color.getHex()),
  };
}

// ---------------------------------------------------------------------------------------------
// Controls and start

function syncButtons() { $('play').textContent = state.playing ? 'Pause' : 'Play'; }

function applyLayout() {
  const raw = state.tracks[1];
  if (!raw) return;
  raw.rig.group.position.x = $('layout').value === 'side' ? SIDE_BY_SIDE_M : 0;
  raw.rig.group.visible = $('show-raw').checked;
}

function wireControls() {
  $('play').addEventListener('click', () => { state.playing = !state.playing; syncButtons(); });
  $('speed').addEventListener('change', () => { state.speed = Number($('speed').value); });
  $('scrub').addEventListener('input', () => { state.playing = false; syncButtons(); seekFrame($('scrub').value); });
  $('layout').addEventListener('change', applyLayout);
  $('show-raw').addEventListener('change', applyLayout);
}

function listFigures(names) {
  for (const n of names) {
    const li = document.createElement('li');
    const a = document.createElement('a');
    a.href = `/figures/${n}`;
    a.target = '_blank';
    a.textContent = n.replace(/\.svg$/, '').replace(/_/g, ' ');
    li.appendChild(a);
    $('figure-list').appendChild(li);
  }
  if (names.length === 0) $('figure-list').textContent = 'none found';
}

// The camera follows the main skeleton's root (horizontally) when "follow" is on, keeping the
// user's viewing angle and distance.
function follow() {
  const m = main();
  if (!$('follow').checked || !m || !m.rig || !m.rig.frame) return;
  const root = m.rig.joints[0].position;
  const shift = new THREE.Vector3(root.x - controls.target.x, 0, root.z - controls.target.z);
  controls.target.add(shift);
  camera.position.add(shift);
}

function animate(stamp) {
  const dt = state.lastStamp === null ? 0 : Math.min(0.1, (stamp - state.lastStamp) / 1000);
  state.lastStamp = stamp;
  state.clock += dt;  // the playback clock: wall time, each frame's step capped at 0.1 s
  update(dt);
  follow();
  controls.update();
  renderer.render(scene, camera);
  requestAnimationFrame(animate);
}

async function start() {
  try {
    makeScene();
    wireControls();
    const info = await getJson('/api/info');
    api.mode = info.mode;
    listFigures(info.figures);
    requestAnimationFrame(animate);
    if (info.mode === 'live') {
      api.ready = true;
      await startLive();
    } else {
      await startFiles(info);
      api.ready = true;
    }
  } catch (e) {
    fail(e.message);
  }
}

start();
