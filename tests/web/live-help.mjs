// node live-help.mjs JOB.json — a visitor at the live-help page, in Debian's Chromium through
// puppeteer-core: opens the page the server at job.url serves, picks job.language (en, zh) if
// given, presses start, waits for the
// greeting, then asks each question of job.questions (typed, or spoken: {"speak": seconds} with
// Chromium's fake microphone playing job.microphone), sampling the avatar's morph weights while
// it answers and after, and takes job.screenshot mid-answer. Prints what it saw as JSON:
// {turns: [{question, lines, intent, spoke, weightsWhileSpeaking, mouthMax, weightsAfter,
// stateAfter}], greeting, transcript, errors, pageErrors, face: where the face is in the
// screenshot}.
import { readFile } from 'node:fs/promises';
import puppeteer from 'puppeteer-core';

const job = JSON.parse(await readFile(process.argv[2], 'utf8'));
const args = ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--ignore-gpu-blocklist',
              '--autoplay-policy=no-user-gesture-required', '--disable-background-networking', '--disable-component-update',
              '--no-first-run', '--disable-sync', '--use-fake-ui-for-media-stream', '--use-fake-device-for-media-stream'];
if (job.microphone) args.push(`--use-file-for-fake-audio-capture=${job.microphone}`);
// Firefox (Debian's firefox-esr, over WebDriver BiDi) when job.browser is "firefox": typed
// questions only, its fake microphone plays a tone rather than a file.
const browser = job.browser === 'firefox'
  ? await puppeteer.launch({ browser: 'firefox', executablePath: process.env.FIREFOX ?? '/usr/bin/firefox-esr', headless: !process.env.DISPLAY,
                             extraPrefsFirefox: { 'media.autoplay.default': 0, 'media.autoplay.blocking_policy': 0,
                                                  'webgl.force-enabled': true, 'media.navigator.permission.disabled': true,
                                                  'media.navigator.streams.fake': true,
                                                  // no sound card here: a null audio device that still keeps time
                                                  'media.cubeb.force_null_context': true } })
  : await puppeteer.launch({ executablePath: process.env.CHROMIUM ?? '/usr/bin/chromium', headless: true, args });
const out = { turns: [], pageErrors: [] };
let failed = false;
try {
  const page = await browser.newPage();
  page.on('pageerror', (e) => out.pageErrors.push(e.message));
  page.on('console', (m) => { if (m.type() === 'error') out.pageErrors.push(m.text()); });
  await page.setViewport({ width: job.width ?? 1100, height: job.height ?? 700 });
  await page.goto(job.url, { waitUntil: 'load' });
  await page.waitForFunction('window.liveHelp && window.liveHelp.loaded', { timeout: 120000 });
  if (job.language) await page.click(`#languages button[data-language="${job.language}"]`);
  await page.click('#start');
  const answered = (n) => `window.liveHelp.live.lastAnswerEnd && window.liveHelp.live.lastAnswerEnd.answer >= ${n}`;
  // The greeting: spoken to its end.
  await page.waitForFunction(answered(1), { timeout: 60000 });
  await page.waitForFunction('window.liveHelp.live.state !== "speaking" && window.liveHelp.live.speaking.length === 0', { timeout: 60000, polling: 100 });
  out.greeting = await page.evaluate(() => window.liveHelp.live.transcript.at(-1));
  let answer = 1;
  for (const q of job.questions ?? []) {
    const before = await page.evaluate(() => window.liveHelp.live.transcript.length);
    if (q.type) {
      await page.type('#question', q.type, { delay: 15 });
      await page.keyboard.press('Enter');
    } else if (q.speak) {
      await page.click('#mic');
      await new Promise((r) => setTimeout(r, q.speak * 1000));
      await page.click('#mic');
    }
    ++answer;
    await page.waitForFunction(answered(answer), { timeout: 60000, polling: 50 });
    // While it speaks: the morph weights, sampled.
    const speaking = await page.evaluate(async () => {
      const start = performance.now();
      let max = 0, mouth = 0, samples = 0, spoke = false;
      while (performance.now() - start < 20000) {
        const l = window.liveHelp.live;
        if (l.state === 'speaking') { spoke = true; max = Math.max(max, l.weightSum); mouth = Math.max(mouth, l.mouth); ++samples; }
        else if (spoke && l.speaking.length === 0) break;
        await new Promise((r) => requestAnimationFrame(r));
      }
      return { spoke, max, mouth, samples };
    });
    await new Promise((r) => setTimeout(r, 1200));
    const after = await page.evaluate(() => ({ weights: window.liveHelp.live.weightSum, state: window.liveHelp.live.state }));
    const lines = await page.evaluate((n) => window.liveHelp.live.transcript.slice(n), before);
    out.turns.push({ question: q.type ?? `(spoken ${q.speak} s)`, lines, spoke: speaking.spoke, weightsWhileSpeaking: speaking.max,
                     mouthMax: speaking.mouth, framesSampled: speaking.samples, weightsAfter: after.weights, stateAfter: after.state,
                     intent: await page.evaluate(() => window.liveHelp.live.lastIntent ?? null) });
  }
  if (job.screenshot) {
    // Mid-answer: asked, then caught while the sound plays.
    await page.type('#question', job.screenshotQuestion ?? 'When are you open on Sunday?', { delay: 10 });
    await page.keyboard.press('Enter');
    await page.waitForFunction('window.liveHelp.live.state === "speaking"', { timeout: 60000, polling: 20 });
    await new Promise((r) => setTimeout(r, 700));
    await page.screenshot({ path: job.screenshot });
    out.face = await page.evaluate(() => window.liveHelp.facePoint());
  }
  out.transcript = await page.evaluate(() => window.liveHelp.live.transcript);
  out.errors = await page.evaluate(() => window.liveHelp.live.errors);
} catch (e) {
  out.failure = String(e.stack ?? e);
  failed = true;
} finally {
  await browser.close();
}
console.log(JSON.stringify(out, null, 1));
process.exit(failed ? 1 : 0);
