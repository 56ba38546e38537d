// The live-help page: talks the protocol of docs/live-help.md over /ws, renders the exported
// avatar with three.js and plays every packet — a sentence with its sound, or a behaviour clip
// (listening, thinking, idle) between answers — on its nodes and morph targets. A sentence's
// frames are taken at the time the sound is being heard (the audio context's output clock), so
// the lips stay on the voice. window.liveHelp exposes the state for tests.
import * as THREE from 'three';
import { GLTFLoader } from 'three/addons/loaders/GLTFLoader.js';

const $ = (id) => document.getElementById(id);
const canvas = $('view');
const ui = { status: $('status'), transcript: $('transcript'), note: $('note'), question: $('question'), mic: $('mic'),
             form: $('ask'), name: $('name'), languages: [...document.querySelectorAll('#languages button')] };

const texts = {
  en: { placeholder: 'Ask a question…', send: 'Send', listening: 'listening', thinking: 'thinking', speaking: 'speaking',
        idle: 'ready', connecting: 'connecting…', closed: 'disconnected — reload to talk again', noVoice: 'Voice input is not available on this server; please type.',
        voiceNote: 'Press the microphone, speak (English), press it again to send — or type.', micDenied: 'The microphone is not available: ' },
  zh: { placeholder: '请输入您的问题…', send: '发送', listening: '在听', thinking: '在想', speaking: '在说', idle: '请提问',
        connecting: '连接中…', closed: '连接已断开，请刷新页面', noVoice: '普通话请打字输入（Debian 没有普通话语音识别模型）。',
        voiceNote: '普通话请打字输入（Debian 没有普通话语音识别模型）。', micDenied: '麦克风不可用：' },
};

// ---- three.js: the scene, the avatar, its rest pose ----------------------------------------
const renderer = new THREE.WebGLRenderer({ canvas, antialias: true, alpha: true, preserveDrawingBuffer: true });
renderer.outputColorSpace = THREE.SRGBColorSpace;
renderer.setClearColor(0x000000, 0);  // the stage's own background shows through
const scene = new THREE.Scene();
scene.add(new THREE.HemisphereLight(0xffffff, 0x404040, 1.2));
const key = new THREE.DirectionalLight(0xffffff, 2.2);
key.position.set(0.6, 1.0, 1.4);
scene.add(key);
const fill = new THREE.DirectionalLight(0xffffff, 0.6);
fill.position.set(-1.0, 0.3, 0.8);
scene.add(fill);
const camera = new THREE.PerspectiveCamera(24, 1, 0.05, 50);

const avatar = { nodes: new Map(), rest: new Map(), morphMeshes: [], targetCount: 0, loaded: false };

async function loadAvatar(url) {
  const gltf = await new GLTFLoader().loadAsync(url);
  scene.add(gltf.scene);
  gltf.scene.traverse((o) => {
    if (o.name) avatar.nodes.set(o.name, o);
    if (o.isMesh && o.morphTargetInfluences) avatar.morphMeshes.push(o);
  });
  for (const [name, node] of avatar.nodes) avatar.rest.set(name, { q: node.quaternion.clone(), p: node.position.clone() });
  avatar.targetCount = avatar.morphMeshes[0]?.morphTargetInfluences.length ?? 0;
  // From the top of the head to the hips, from the front: the face large enough to read the
  // lips, the hands seen when they gesture in front of the body.
  gltf.scene.updateMatrixWorld(true);
  const head = avatar.nodes.get('Head');
  const at = head ? head.getWorldPosition(new THREE.Vector3()) : new THREE.Vector3(0, 1.6, 0);
  avatar.head = at;
  avatar.loaded = true;
  frameCamera();
}

// A tall stage shows the avatar to the hips; a wide one (a phone's, above the transcript) comes
// closer, to the chest, so the face stays large enough to read.
function frameCamera() {
  if (!avatar.head) return;
  const wide = camera.aspect > 1.1;
  // Far enough that a gesture's hands, about 45 cm to the side, stay in a narrow stage's view.
  const halfWidth = Math.tan(THREE.MathUtils.degToRad(camera.fov / 2)) * camera.aspect;
  const distance = wide ? 1.35 : Math.min(2.8, Math.max(2.05, 0.45 / halfWidth));
  const target = avatar.head.clone().add(new THREE.Vector3(0, wide ? -0.09 : -0.16, 0));
  camera.position.copy(target).add(new THREE.Vector3(0, 0.04, distance));
  camera.lookAt(target);
}

let size = [0, 0];
function resize() {
  const w = canvas.clientWidth, h = canvas.clientHeight;
  if (!w || !h || (w === size[0] && h === size[1])) return;
  size = [w, h];
  renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, 2));
  renderer.setSize(w, h, false);
  camera.aspect = w / h;
  camera.updateProjectionMatrix();
  frameCamera();
}
window.addEventListener('resize', resize);

// ---- packets ------------------------------------------------------------------------------
function parsePacket(buffer) {
  const view = new DataView(buffer);
  const n = view.getUint32(0, true);
  const header = JSON.parse(new TextDecoder().decode(new Uint8Array(buffer, 4, n)));
  let at = 4 + n;
  const floats = (count) => {
    const a = new Float32Array(buffer, at, count);
    at += count * 4;
    return a;
  };
  const F = header.frames;
  const clip = { header, rotations: floats(F * header.joints.length * 4), translations: floats(F * header.translated.length * 3),
                 weights: floats(F * header.targets.length), duration: header.duration };
  clip.wav = header.audioBytes ? buffer.slice(at, at + header.audioBytes) : null;
  return clip;
}

// A pose: joint rotations and offsets by name, and every target's weight.
function newPose() { return { q: new Map(), p: new Map(), w: new Float32Array(avatar.targetCount) }; }

function sampleClip(clip, t, pose) {
  const h = clip.header, F = h.frames;
  const f = Math.min(Math.max(t * h.fps, 0), F - 1);
  const i0 = Math.floor(f), i1 = Math.min(i0 + 1, F - 1), a = f - i0;
  const J = h.joints.length;
  const q0 = new THREE.Quaternion(), q1 = new THREE.Quaternion();
  for (let j = 0; j < J; ++j) {
    const r = clip.rotations;
    q0.fromArray(r, (i0 * J + j) * 4);
    q1.fromArray(r, (i1 * J + j) * 4);
    pose.q.set(h.joints[j], q0.clone().slerp(q1, a));
  }
  const T = h.translated.length;
  for (let j = 0; j < T; ++j) {
    const r = clip.translations, o0 = (i0 * T + j) * 3, o1 = (i1 * T + j) * 3;
    pose.p.set(h.translated[j], new THREE.Vector3(r[o0] + (r[o1] - r[o0]) * a, r[o0 + 1] + (r[o1 + 1] - r[o0 + 1]) * a,
                                                  r[o0 + 2] + (r[o1 + 2] - r[o0 + 2]) * a));
  }
  const W = h.targets.length, w = clip.weights;
  for (let k = 0; k < W; ++k) pose.w[h.targets[k]] = w[i0 * W + k] + (w[i1 * W + k] - w[i0 * W + k]) * a;
  return pose;
}

// from → to by b (0..1); joints one pose lacks are at rest in it.
function blendPoses(from, to, b) {
  const out = newPose();
  const names = new Set([...from.q.keys(), ...to.q.keys()]);
  for (const n of names) {
    const rest = avatar.rest.get(n)?.q ?? new THREE.Quaternion();
    out.q.set(n, (from.q.get(n) ?? rest).clone().slerp(to.q.get(n) ?? rest, b));
  }
  for (const n of new Set([...from.p.keys(), ...to.p.keys()])) {
    const rest = avatar.rest.get(n)?.p ?? new THREE.Vector3();
    out.p.set(n, (from.p.get(n) ?? rest).clone().lerp(to.p.get(n) ?? rest, b));
  }
  for (let k = 0; k < out.w.length; ++k) out.w[k] = from.w[k] + (to.w[k] - from.w[k]) * b;
  return out;
}

let applied = new Set();
function applyPose(pose) {
  // Whatever the last pose moved and this one does not goes back to rest.
  for (const n of applied) {
    if (pose.q.has(n) || pose.p.has(n)) continue;
    const node = avatar.nodes.get(n), rest = avatar.rest.get(n);
    if (node && rest) { node.quaternion.copy(rest.q); node.position.copy(rest.p); }
  }
  applied = new Set([...pose.q.keys(), ...pose.p.keys()]);
  for (const [n, q] of pose.q) avatar.nodes.get(n)?.quaternion.copy(q);
  for (const [n, p] of pose.p) avatar.nodes.get(n)?.position.copy(p);
  for (const mesh of avatar.morphMeshes) {
    const influences = mesh.morphTargetInfluences;
    for (let k = 0; k < influences.length; ++k) influences[k] = pose.w[k];
  }
  live.weightSum = pose.w.reduce((s, x) => s + Math.abs(x), 0);
  // How far the jaw is open: the weights of its rotator's targets (the face is sent as the
  // muscle rig's channels).
  live.mouth = jawTargets.reduce((sum, k) => sum + pose.w[k], 0);
}

// ---- sound and the speaking queue ---------------------------------------------------------
const audio = new AudioContext();
// The context time being heard at the speakers now (what the lips must match). A browser whose
// audio does not run (no output device, or sound not yet allowed) plays the answers silently on
// the page's own clock, so the avatar still speaks visibly.
const sounding = () => audio.state === 'running';
function heardTime() {
  if (!sounding()) return performance.now() / 1000;
  const ts = audio.getOutputTimestamp ? audio.getOutputTimestamp() : null;
  if (ts && ts.contextTime > 0 && ts.performanceTime > 0) return ts.contextTime + (performance.now() - ts.performanceTime) / 1000;
  return audio.currentTime - (audio.outputLatency || audio.baseLatency || 0);
}

const live = { connected: false, language: 'en', state: 'connecting', answer: 0, speaking: [], behaviours: {}, transcript: [],
               weightSum: 0, mouth: 0, packets: 0, silent: false, errors: [], voice: false, lastAnswerEnd: null, welcome: null };
let jawTargets = [];
let scheduledUntil = 0;
let chain = Promise.resolve();

function stopSpeaking() {
  for (const s of live.speaking) { try { s.source?.stop(); } catch { /* not started */ } }
  live.speaking = [];
  scheduledUntil = 0;
}

function enqueueSentence(clip) {
  // In order: each sentence's sound is decoded, then starts when the one before ends.
  chain = chain.then(async () => {
    if (clip.header.answer !== live.answer) return;
    const sentence = { clip, startAt: 0, endAt: 0, source: null };
    const now = () => (sounding() ? audio.currentTime : heardTime());
    if (clip.wav && sounding()) {
      const buffer = await audio.decodeAudioData(clip.wav.slice(0));
      if (clip.header.answer !== live.answer) return;
      const source = audio.createBufferSource();
      source.buffer = buffer;
      source.connect(audio.destination);
      sentence.startAt = Math.max(now() + 0.03, scheduledUntil);
      source.start(sentence.startAt);
      sentence.source = source;
      sentence.endAt = sentence.startAt + Math.max(buffer.duration, clip.duration);
    } else {
      sentence.startAt = Math.max(now() + 0.03, scheduledUntil);
      sentence.endAt = sentence.startAt + clip.duration;
    }
    live.silent = !sounding();
    scheduledUntil = sentence.endAt;
    live.speaking.push(sentence);
  });
}

// ---- what the avatar does now -------------------------------------------------------------
let lastTyping = -1e9, recording = null, thinkingSince = null, lastSentence = null;
let shown = { name: null, pose: null, since: 0, fade: 0 };
const kFade = 0.3;

function behaviourNow() {
  const now = heardTime();
  live.speaking = live.speaking.filter((s) => s.endAt > now - 0.05);
  const current = live.speaking.find((s) => s.startAt <= now && now < s.endAt);
  if (current) {
    lastSentence = current;
    return { name: `sentence-${current.clip.header.answer}-${current.clip.header.index}`, clip: current.clip, t: now - current.startAt, state: 'speaking' };
  }
  // Between two sentences of an answer: the last one's final frame holds.
  if (live.speaking.length && lastSentence && lastSentence.clip.header.answer === live.speaking[0].clip.header.answer)
    return { name: shown.name, clip: lastSentence.clip, t: lastSentence.clip.duration, state: 'speaking' };
  if (recording || performance.now() - lastTyping < 2500) return loop('listening', 'listening');
  if (thinkingSince !== null || live.speaking.length) return loop('thinking', 'thinking');
  return loop('idle', 'idle');
}

function loop(name, state) {
  const clip = live.behaviours[name];
  if (!clip) return { name, clip: null, t: 0, state };
  if (shown.name !== name) return { name, clip, t: 0, state };
  const t = (performance.now() / 1000 - shown.since) % Math.max(clip.duration, 0.1);
  return { name, clip, t, state };
}

function frame() {
  requestAnimationFrame(frame);
  if (!avatar.loaded) return;
  resize();
  const b = behaviourNow();
  if (b.state !== live.state) setState(b.state);
  const target = b.clip ? sampleClip(b.clip, b.t, newPose()) : newPose();
  if (shown.name !== b.name) {
    // A change of what is shown fades from the last pose seen (no pops between clips, rest and
    // speech); the sentences of one answer, which join where they meet, almost not at all.
    const answerOf = (name) => name?.startsWith('sentence-') ? name.split('-')[1] : null;
    const joined = answerOf(shown.name) !== null && answerOf(shown.name) === answerOf(b.name);
    shown = { name: b.name, from: shown.pose ?? target, since: performance.now() / 1000, fade: joined ? 0.06 : kFade };
  }
  const age = performance.now() / 1000 - shown.since;
  const pose = age < shown.fade ? blendPoses(shown.from, target, age / shown.fade) : target;
  shown.pose = pose;
  applyPose(pose);
  renderer.render(scene, camera);
}

function setState(state) {
  live.state = state;
  if (state === 'speaking') thinkingSince = null;
  ui.status.textContent = texts[live.language][state] ?? state;
}

// ---- the conversation ---------------------------------------------------------------------
function addLine(who, text) {
  live.transcript.push({ who, text });
  const li = document.createElement('li');
  li.className = who;
  li.textContent = text;
  ui.transcript.appendChild(li);
  ui.transcript.scrollTop = ui.transcript.scrollHeight;
}

let socket = null;
// A recording goes as it is (a binary message), anything else as JSON.
function send(message) {
  if (socket?.readyState !== WebSocket.OPEN) return;
  socket.send(message instanceof ArrayBuffer || typeof message === 'string' ? message : JSON.stringify(message));
}

function connect() {
  socket = new WebSocket(`${location.protocol === 'https:' ? 'wss' : 'ws'}://${location.host}/ws`);
  socket.binaryType = 'arraybuffer';
  socket.onopen = () => { live.connected = true; if (started) send({ type: 'hello', language: live.language }); };
  socket.onclose = () => { live.connected = false; ui.status.textContent = texts[live.language].closed; };
  socket.onmessage = (event) => {
    if (event.data instanceof ArrayBuffer) {
      const clip = parsePacket(event.data);
      ++live.packets;
      if (clip.header.type === 'clip') live.behaviours[clip.header.behaviour] = clip;
      else enqueueSentence(clip);
      return;
    }
    const m = JSON.parse(event.data);
    if (m.type === 'welcome') {
      live.welcome = m;
      live.voice = m.voice;
      jawTargets = m.targets.flatMap((n, i) => (/^avatara_channel_jaw/.test(n) ? [i] : []));
      ui.name.textContent = m.names[live.language] ?? 'Live help';
      updateLanguageUi();
      if (!avatar.loaded) loadAvatar(m.avatar).catch((e) => addLine('error', `the avatar did not load: ${e.message}`));
    } else if (m.type === 'answer') {
      live.answer = m.answer;
      live.lastIntent = m.intent;
      stopSpeaking();
      thinkingSince = performance.now();
      addLine('avatar', m.text);
    } else if (m.type === 'answer-end') {
      live.lastAnswerEnd = m;
      // Nothing more will come: once what was sent has been scheduled, thinking is over.
      if (m.answer === live.answer) chain = chain.then(() => { thinkingSince = null; });
    } else if (m.type === 'heard') {
      addLine('visitor', m.text || '…');
    } else if (m.type === 'error') {
      live.errors.push(m);
      addLine('error', m.message);
    }
  };
}

function ask(text) {
  text = text.trim();
  if (!text) return;
  audio.resume();
  // Barge-in: the avatar stops the moment the visitor speaks up.
  stopSpeaking();
  addLine('visitor', text);
  send({ type: 'say', text });
  thinkingSince = performance.now();
  lastTyping = -1e9;
}

ui.form.addEventListener('submit', (e) => {
  e.preventDefault();
  ask(ui.question.value);
  ui.question.value = '';
});
ui.question.addEventListener('input', () => { lastTyping = performance.now(); if (live.speaking.length) { stopSpeaking(); send({ type: 'interrupt' }); } });

function updateLanguageUi() {
  const t = texts[live.language];
  for (const b of ui.languages) b.setAttribute('aria-pressed', String(b.dataset.language === live.language));
  document.documentElement.lang = live.language === 'zh' ? 'zh-Hans' : 'en';
  ui.question.placeholder = t.placeholder;
  $('send').textContent = t.send;
  const voice = live.voice && live.language === 'en';
  ui.mic.disabled = !voice;
  ui.note.textContent = live.language === 'zh' ? t.voiceNote : voice ? t.voiceNote : t.noVoice;
  if (live.welcome) ui.name.textContent = live.welcome.names[live.language] ?? ui.name.textContent;
}

for (const b of ui.languages)
  b.addEventListener('click', () => {
    if (b.dataset.language === live.language) return;
    live.language = b.dataset.language;
    stopSpeaking();
    updateLanguageUi();
    audio.resume();
    send({ type: 'language', language: live.language });
  });

// ---- the microphone: recorded, made 16 kHz 16-bit mono WAV, sent as one message -------------
async function startRecording() {
  audio.resume();
  stopSpeaking();
  send({ type: 'interrupt' });
  const stream = await navigator.mediaDevices.getUserMedia({ audio: { channelCount: 1, echoCancellation: true } });
  const context = new AudioContext();
  const source = context.createMediaStreamSource(stream);
  // A ScriptProcessor is deprecated but everywhere; the recording is short.
  const processor = context.createScriptProcessor(4096, 1, 1);
  const chunks = [];
  processor.onaudioprocess = (e) => chunks.push(new Float32Array(e.inputBuffer.getChannelData(0)));
  source.connect(processor);
  processor.connect(context.destination);
  recording = { stream, context, processor, chunks, limit: setTimeout(stopRecording, 9500) };
  ui.mic.setAttribute('aria-pressed', 'true');
}

function stopRecording() {
  if (!recording) return;
  const { stream, context, processor, chunks, limit } = recording;
  recording = null;
  clearTimeout(limit);
  ui.mic.setAttribute('aria-pressed', 'false');
  processor.disconnect();
  stream.getTracks().forEach((t) => t.stop());
  const rate = context.sampleRate;
  context.close();
  const length = chunks.reduce((n, c) => n + c.length, 0);
  const samples = new Float32Array(length);
  let at = 0;
  for (const c of chunks) { samples.set(c, at); at += c.length; }
  sendRecording(samples, rate);
}

function sendRecording(samples, rate) {
  // To 16 kHz: the mean over each output sample's span.
  const step = rate / 16000, n = Math.floor(samples.length / step);
  const pcm = new Int16Array(n);
  for (let i = 0; i < n; ++i) {
    const a = Math.floor(i * step), b = Math.max(a + 1, Math.floor((i + 1) * step));
    let s = 0;
    for (let k = a; k < b && k < samples.length; ++k) s += samples[k];
    pcm[i] = Math.max(-1, Math.min(1, s / (b - a))) * 32767;
  }
  const wav = new DataView(new ArrayBuffer(44 + pcm.length * 2));
  const text = (o, s) => [...s].forEach((c, i) => wav.setUint8(o + i, c.charCodeAt(0)));
  text(0, 'RIFF'); wav.setUint32(4, 36 + pcm.length * 2, true); text(8, 'WAVEfmt ');
  wav.setUint32(16, 16, true); wav.setUint16(20, 1, true); wav.setUint16(22, 1, true);
  wav.setUint32(24, 16000, true); wav.setUint32(28, 32000, true); wav.setUint16(32, 2, true); wav.setUint16(34, 16, true);
  text(36, 'data'); wav.setUint32(40, pcm.length * 2, true);
  new Int16Array(wav.buffer, 44).set(pcm);
  thinkingSince = performance.now();
  send(wav.buffer);
}

// A press starts the recording, the next sends it (at most 9.5 s: the server takes 10).
ui.mic.addEventListener('click', () => {
  if (ui.mic.disabled) return;
  if (recording) return stopRecording();
  startRecording().catch((err) => addLine('error', texts[live.language].micDenied + err.message));
});

window.addEventListener('pagehide', () => send({ type: 'leave' }));

// The visitor arrives with a press: browsers let a page make sound only after one, and the
// greeting is spoken.
let started = false;
function start() {
  if (started) return;
  started = true;
  audio.resume();
  $('start').hidden = true;
  send({ type: 'hello', language: live.language });
  ui.question.focus();
}
$('start').addEventListener('click', start);

// Where the face is on the page (CSS pixels): the head joint, a little above, projected.
function facePoint() {
  const head = avatar.nodes.get('Head');
  if (!head) return null;
  const p = head.getWorldPosition(new THREE.Vector3()).add(new THREE.Vector3(0, 0.06, 0.08)).project(camera);
  const r = canvas.getBoundingClientRect();
  return { x: r.left + (p.x + 1) / 2 * r.width, y: r.top + (1 - p.y) / 2 * r.height };
}

window.liveHelp = { start, facePoint, live, ask, startRecording, stopRecording, audioTime: heardTime, avatar,
                    get loaded() { return avatar.loaded && Object.keys(live.behaviours).length === 3; } };
connect();
requestAnimationFrame(frame);
