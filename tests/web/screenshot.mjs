// node screenshot.mjs JOB.json — renders an exported avatar in three.js in headless Chromium
// (Debian's, through puppeteer-core) and writes PNGs. JOB: {file, width, height, background?,
// camera: {eye, target, fov, near, far} or cameraFile: the JSON `avatara face --camera-out` wrote, shots: [{out, weights?: {name: w}, time?: seconds}]}.
// With "vrm": true the file is read by @pixiv/three-vrm, and a shot may set VRM expressions
// ({out, expressions: {happy: 1}}); what three-vrm found is printed as "vrm".
// Serves this folder and the file's own over a local HTTP server, since module scripts do not
// load from file:// URLs. Prints {targets, animations, shots: [{out, missing}]} as JSON.
import { createServer } from 'node:http';
import { readFile, writeFile } from 'node:fs/promises';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import puppeteer from 'puppeteer-core';

const here = path.dirname(fileURLToPath(import.meta.url));
const job = JSON.parse(await readFile(process.argv[2], 'utf8'));
const model = path.resolve(job.file);
if (job.cameraFile) job.camera = JSON.parse(await readFile(job.cameraFile, 'utf8'));
const types = { '.html': 'text/html', '.mjs': 'text/javascript', '.js': 'text/javascript', '.glb': 'model/gltf-binary',
                '.vrm': 'model/gltf-binary', '.json': 'application/json' };

const server = createServer(async (request, response) => {
  const url = decodeURIComponent(new URL(request.url, 'http://x').pathname);
  // The model under /model, everything else from this folder (and nothing above it).
  const file = url === '/model' ? model : path.join(here, path.normalize(url).replace(/^(\.\.[/\\])+/, ''));
  if (url !== '/model' && !file.startsWith(here)) { response.writeHead(403).end(); return; }
  try {
    const body = await readFile(file);
    response.writeHead(200, { 'content-type': types[path.extname(file)] ?? 'application/octet-stream' }).end(body);
  } catch {
    response.writeHead(404).end();
  }
});
await new Promise((resolve) => server.listen(0, '127.0.0.1', resolve));
const origin = `http://127.0.0.1:${server.address().port}`;

const browser = await puppeteer.launch({
  executablePath: process.env.CHROMIUM ?? '/usr/bin/chromium',
  headless: true,
  // As root Chromium needs --no-sandbox; WebGL runs on SwiftShader without a GPU.
  args: ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--ignore-gpu-blocklist'],
});
let failed = false;
try {
  const page = await browser.newPage();
  const errors = [];
  page.on('pageerror', (e) => errors.push(e.message));
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  await page.setViewport({ width: job.width, height: job.height });
  await page.goto(`${origin}/viewer.html`);
  await page.waitForFunction('window.avataraReady === true', { timeout: 60000 });
  const vrm = job.vrm ? await page.evaluate((url) => window.avatara.loadVrm(url), `${origin}/model`) : null;
  const loaded = vrm ? { targets: [], meshes: [], animations: [] } : await page.evaluate((url) => window.avatara.load(url), `${origin}/model`);
  await page.evaluate((c) => window.avatara.setCamera(c), job.camera);
  const shots = [];
  for (const shot of job.shots) {
    const missing = vrm ? await page.evaluate((e) => window.avatara.setExpressions(e), shot.expressions ?? {})
                        : await page.evaluate((w) => window.avatara.setWeights(w), shot.weights ?? {});
    if (shot.time !== undefined) await page.evaluate((t) => window.avatara.seek(t), shot.time);
    const url = await page.evaluate((w, h, b) => window.avatara.render(w, h, b), job.width, job.height, job.background ?? null);
    await writeFile(shot.out, Buffer.from(url.split(',')[1], 'base64'));
    shots.push({ out: shot.out, missing });
  }
  if (errors.length) failed = true;
  console.log(JSON.stringify({ targets: loaded.targets.length, morphingMeshes: loaded.meshes, animations: loaded.animations, vrm, shots, errors }));
} catch (error) {
  console.log(JSON.stringify({ errors: [String(error.message ?? error)] }));
  failed = true;
} finally {
  await browser.close();
  server.close();
}
process.exit(failed ? 1 : 0);
