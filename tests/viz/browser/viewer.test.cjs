// Real-browser tests: Debian's headless Chromium (never a downloaded browser) driven by
// playwright-core, against browser_fixture (a C++ Visualizer scripted over stdin).
// Screenshots land in $ROBODYN_VIZ_SCREENSHOTS for people to look at.
'use strict';
const { test, before, after } = require('node:test');
const assert = require('node:assert/strict');
const { spawn } = require('node:child_process');
const fs = require('node:fs');
const os = require('node:os');
const path = require('node:path');
const { chromium } = require('playwright-core');

const SHOTS = process.env.ROBODYN_VIZ_SCREENSHOTS || fs.mkdtempSync(path.join(os.tmpdir(), 'viz-shots-'));
fs.mkdirSync(SHOTS, { recursive: true });
const WIDTH = 640;
const HEIGHT = 480;

// The fixture answers each stdin line with one stdout line.
class Fixture {
  constructor(executable) {
    this.proc = spawn(executable, [], { stdio: ['pipe', 'pipe', 'inherit'] });
    this.lines = [];
    this.waiters = [];
    let buffered = '';
    this.proc.stdout.on('data', (chunk) => {
      buffered += chunk;
      let i;
      while ((i = buffered.indexOf('\n')) >= 0) {
        const line = buffered.slice(0, i);
        buffered = buffered.slice(i + 1);
        if (this.waiters.length) this.waiters.shift()(line); else this.lines.push(line);
      }
    });
  }

  nextLine() {
    if (this.lines.length) return Promise.resolve(this.lines.shift());
    return new Promise((resolve) => this.waiters.push(resolve));
  }

  async run(command) {
    this.proc.stdin.write(`${command}\n`);
    const reply = await this.nextLine();
    assert.ok(reply.startsWith('ok'), `fixture '${command}': ${reply}`);
    return reply.split(' ').slice(1);
  }

  async close() {
    this.proc.stdin.end('quit\n');
    await new Promise((resolve) => this.proc.once('exit', resolve));
  }
}

let fixture;
let url;
let context;
let profile;

async function openPage(pageUrl) {
  const page = await context.newPage();
  page.on('console', (m) => { if (m.type() === 'error') console.log(`  [page error] ${m.text()}`); });
  page.on('pageerror', (e) => console.log(`  [page exception] ${e.message}`));
  await page.goto(pageUrl);
  await page.waitForFunction(() => window.robodyn_viewer !== undefined);
  return page;
}

// Colour census of a PNG, decoded by the browser itself (no image library needed).
async function census(page, png) {
  return page.evaluate(async (b64) => {
    const img = new Image();
    img.src = `data:image/png;base64,${b64}`;
    await img.decode();
    const c = document.createElement('canvas');
    c.width = img.width;
    c.height = img.height;
    const ctx = c.getContext('2d');
    ctx.drawImage(img, 0, 0);
    const d = ctx.getImageData(0, 0, c.width, c.height).data;
    const n = { red: 0, green: 0, blue: 0, yellow: 0, width: c.width, height: c.height };
    for (let i = 0; i < d.length; i += 4) {
      const [r, g, b] = [d[i], d[i + 1], d[i + 2]];
      // Saturated primaries only: the background, grid and panel are grey or dark.
      if (r > 120 && g < 60 && b < 60) n.red += 1;
      if (g > 120 && r < 60 && b < 60) n.green += 1;
      if (b > 120 && r < 60 && g < 60) n.blue += 1;
      if (r > 120 && g > 120 && b < 60) n.yellow += 1;
    }
    return n;
  }, png.toString('base64'));
}

// Pixels whose colour differs by more than 40 (of 255) in some channel between two PNGs.
async function changedPixels(page, pngA, pngB) {
  return page.evaluate(async ([a, b]) => {
    const load = async (b64) => {
      const img = new Image();
      img.src = `data:image/png;base64,${b64}`;
      await img.decode();
      const c = document.createElement('canvas');
      c.width = img.width;
      c.height = img.height;
      const ctx = c.getContext('2d');
      ctx.drawImage(img, 0, 0);
      return ctx.getImageData(0, 0, c.width, c.height).data;
    };
    const [da, db] = [await load(a), await load(b)];
    let n = 0;
    for (let i = 0; i < da.length; i += 4) {
      if (Math.abs(da[i] - db[i]) > 40 || Math.abs(da[i + 1] - db[i + 1]) > 40 || Math.abs(da[i + 2] - db[i + 2]) > 40) n += 1;
    }
    return n;
  }, [pngA.toString('base64'), pngB.toString('base64')]);
}

async function sceneOnly(page) {
  await page.evaluate(() => { document.querySelector('.robodyn-panel').style.visibility = 'hidden'; });
  const png = await page.screenshot();
  await page.evaluate(() => { document.querySelector('.robodyn-panel').style.visibility = ''; });
  return png;
}

// Waits until the page has drawn a frame after everything the server sent (sync = echo).
async function settle(page) {
  await fixture.run('sync');
  const frames = await page.evaluate(() => {
    window.robodyn_viewer.dirty = true;  // render once more even if nothing changed since
    return window.robodyn_viewer.framesRendered;
  });
  await page.waitForFunction((f) => window.robodyn_viewer.framesRendered > f, frames);
}

// Saves the view with its panel (for people), counts colours without it (the panel may
// cover part of the scene).
async function shot(page, name) {
  await page.screenshot({ path: path.join(SHOTS, `${name}.png`) });
  await page.evaluate(() => { document.querySelector('.robodyn-panel').style.visibility = 'hidden'; });
  const png = await page.screenshot();
  await page.evaluate(() => { document.querySelector('.robodyn-panel').style.visibility = ''; });
  return census(page, png);
}

before(async () => {
  fixture = new Fixture(process.env.ROBODYN_VIZ_FIXTURE);
  const [line] = [await fixture.nextLine()];
  assert.match(line, /^url http:\/\/127\.0\.0\.1:\d+\/$/);
  url = line.split(' ')[1];
  profile = fs.mkdtempSync(path.join(os.tmpdir(), 'viz-chromium-'));
  context = await chromium.launchPersistentContext(profile, {
    executablePath: process.env.ROBODYN_CHROMIUM || '/usr/bin/chromium',
    headless: true,
    viewport: { width: WIDTH, height: HEIGHT },
    args: ['--no-sandbox', '--headless', '--disable-gpu', '--disable-background-networking',
      '--disable-component-update', '--disable-sync', '--no-first-run',
      '--enable-unsafe-swiftshader'],  // software WebGL (SwiftShader) without a GPU
  });
  await fixture.run('camera');
  await fixture.run('hide_helpers');
});

after(async () => {
  if (context) await context.close();
  if (fixture) await fixture.close();
  if (profile) fs.rmSync(profile, { recursive: true, force: true });
});

test('a red box appears, and is gone after delete', async () => {
  const page = await openPage(url);
  await fixture.run('red_box');
  await settle(page);
  const withBox = await shot(page, 'red_box');
  // The unit box 3 m away fills roughly 120 × 120 px of the 640 × 480 view; 2000 px is a
  // safe floor for "present", and a deleted box leaves none of its saturated red.
  assert.ok(withBox.red > 2000, `red pixels with the box: ${withBox.red}`);
  assert.equal(await page.evaluate(() => window.robodyn_viewer.hasPath('/test/box')), true);
  await fixture.run('delete_box');
  await settle(page);
  const without = await shot(page, 'red_box_deleted');
  assert.ok(without.red < 20, `red pixels after delete: ${without.red}`);
  assert.equal(await page.evaluate(() => window.robodyn_viewer.hasPath('/test/box')), false);
  assert.deepEqual(await page.evaluate(() => window.robodyn_viewer.errors), []);
  await page.close();
});

test('OBJ, STL and DAE mesh files render with the message material', async () => {
  const page = await openPage(url);
  await fixture.run('meshes');
  await fixture.run('dae');
  await settle(page);
  const n = await shot(page, 'meshes_obj_green_stl_blue_dae_yellow');
  // Each cube is 0.8 m (DAE 0.5 m) at about 3 m: thousands of pixels; 1500 (DAE 500) is a
  // floor well above stray antialiased edges of other colours.
  assert.ok(n.green > 1500, `green (OBJ) pixels: ${n.green}`);
  assert.ok(n.blue > 1500, `blue (STL) pixels: ${n.blue}`);
  assert.ok(n.yellow > 500, `yellow (DAE) pixels: ${n.yellow}`);
  await fixture.run('delete /test/dae');
  assert.deepEqual(await page.evaluate(() => window.robodyn_viewer.errors), []);
  await page.close();
});

test('set_transform moves the node to the sent pose', async () => {
  const page = await openPage(url);
  await fixture.run('red_box');
  await fixture.run('transform 0.25 -0.5 0.75');
  await settle(page);
  const m = await page.evaluate(() => window.robodyn_viewer.worldMatrix('/test/box'));
  // Column-major: translation in elements 12..14. float64 on the wire, float32 nowhere: exact
  // up to the decompose/compose round trip in three.js (1e-9 is far above its rounding).
  assert.ok(Math.abs(m[12] - 0.25) < 1e-9 && Math.abs(m[13] + 0.5) < 1e-9 && Math.abs(m[14] - 0.75) < 1e-9,
    `translation ${m.slice(12, 15)}`);
  await fixture.run('transform 0 0 0');
  await page.close();
});

test('an animation plays, pauses and scrubs', async () => {
  const page = await openPage(url);
  await fixture.run('red_box');
  await fixture.run('animation');
  await settle(page);
  const y = () => page.evaluate(() => window.robodyn_viewer.worldMatrix('/test/box')[13]);
  const y0 = await y();
  let y1 = y0;
  for (let i = 0; i < 100 && y1 === y0; i += 1) {  // a loaded machine may skip frames: poll ≤ 10 s
    await page.waitForTimeout(100);
    y1 = await y();
  }
  assert.notEqual(y0, y1, 'the box did not move while the animation played');
  assert.ok(y0 >= -1 - 1e-6 && y0 <= 1 + 1e-6 && y1 >= -1 - 1e-6 && y1 <= 1 + 1e-6, `y out of the keyed range: ${y0} ${y1}`);
  await shot(page, 'animation_playing');
  // Pause through the panel's button, then scrub: at t = 1 s of the 2 s clip the box is
  // halfway, y = 0 (keys are float64 numbers; 1e-6 covers the mixer's float arithmetic).
  await page.click('.robodyn-panel button:text("pause")');
  const p0 = await y();
  await page.waitForTimeout(200);
  assert.equal(await y(), p0, 'paused animation kept moving');
  await page.evaluate(() => window.robodyn_viewer.seekAnimation(1.0));
  assert.ok(Math.abs(await y()) < 1e-6, `y at t = 1 s: ${await y()}`);
  await fixture.run('stop_animation');
  await page.close();
});

test('capture_image returns the browser rendering to the C++ caller', async () => {
  const page = await openPage(url);
  await fixture.run('red_box');
  await fixture.run('transform 0 0 0');
  await settle(page);
  const file = path.join(SHOTS, 'capture_image.png');
  const [w, h, bytes] = await fixture.run(`capture 320 240 ${file}`);
  assert.equal(Number(w), 320);
  assert.equal(Number(h), 240);
  const png = fs.readFileSync(file);
  assert.equal(png.length, Number(bytes));
  const n = await census(page, png);
  assert.equal(n.width, 320);
  // At 320 × 240 the box covers about a quarter of the pixels it did at 640 × 480.
  assert.ok(n.red > 500, `red pixels in the captured image: ${n.red}`);
  await page.close();
});

test('a browser whose connection drops reconnects and gets the scene again', async () => {
  const page = await openPage(`${url}?reconnect_ms=200`);
  await fixture.run('red_box');
  await settle(page);
  await fixture.run('wait_browsers 1');
  const before = await page.evaluate(() => window.robodyn_viewer.commandsHandled);
  await fixture.run('drop');
  await page.waitForFunction((b) => window.robodyn_viewer.commandsHandled > b
      && window.robodyn_viewer.hasPath('/test/box'), before, { timeout: 30000 });
  await fixture.run('transform 0 0.5 0');  // the new connection is live
  await settle(page);
  const m = await page.evaluate(() => window.robodyn_viewer.worldMatrix('/test/box'));
  assert.ok(Math.abs(m[13] - 0.5) < 1e-9, `y after reconnect: ${m[13]}`);
  const n = await shot(page, 'after_reconnect');
  assert.ok(n.red > 2000, `red pixels after reconnect: ${n.red}`);
  await fixture.run('transform 0 0 0');
  await page.close();
});

test('Atlas from its URDF shows up with its meshes, and goes away when deleted', async () => {
  const page = await openPage(url);
  await fixture.run('delete /test');
  await fixture.run('look 0 0 -0.2 2.6 1.0 0.2');
  await settle(page);
  const empty = await sceneOnly(page);
  const [visuals, warnings] = await fixture.run('atlas_robot');
  assert.ok(Number(visuals) >= 30, `Atlas visuals shown: ${visuals}`);
  assert.equal(Number(warnings), 0);
  await settle(page);
  await page.screenshot({ path: path.join(SHOTS, 'atlas.png') });
  const robot = await sceneOnly(page);
  // Atlas is about 1.8 m tall at 2.8 m: it covers a tall strip of the 640 × 480 view. 5000
  // changed pixels is a fraction of that and far above antialiasing noise (a few hundred).
  const changed = await changedPixels(page, empty, robot);
  assert.ok(changed > 5000, `pixels changed by the robot: ${changed}`);
  assert.deepEqual(await page.evaluate(() => window.robodyn_viewer.errors), []);
  await fixture.run('delete /atlas');
  await settle(page);
  const gone = await changedPixels(page, empty, await sceneOnly(page));
  assert.ok(gone < 200, `pixels still changed after deleting the robot: ${gone}`);
  await fixture.run('camera');
  await page.close();
});

test('panel sliders and buttons report back to the C++ program', async () => {
  const page = await openPage(url);
  await fixture.run('slider knee -1 1 0.05 0.25');
  await fixture.run('button reset');
  await settle(page);
  await page.waitForSelector('input[data-control="knee"]');
  // Drag the slider (set its value and fire the input event, as a drag does).
  await page.evaluate(() => {
    const input = document.querySelector('input[data-control="knee"]');
    input.value = '0.7';
    input.dispatchEvent(new Event('input'));
  });
  await page.click('button[data-control="reset"]');
  let value;
  let clicks;
  for (let i = 0; i < 200; i += 1) {  // the events travel asynchronously: poll up to 10 s
    [value] = await fixture.run('slider_value knee');
    [clicks] = await fixture.run('clicks reset');
    if (Number(value) === 0.7 && Number(clicks) === 1) break;
    await page.waitForTimeout(50);
  }
  assert.ok(Math.abs(Number(value) - 0.7) < 1e-9, `slider value seen by C++: ${value}`);
  assert.equal(Number(clicks), 1);
  await shot(page, 'controls');
  await page.close();
});

test('the static HTML export replays the scene offline', async () => {
  await fixture.run('stop_animation');
  await fixture.run('red_box');
  await fixture.run('transform 0 0 1.2');  // above the two mesh cubes, clear of them
  await fixture.run('meshes');
  const file = path.join(SHOTS, 'static_scene.html');
  const [messages] = await fixture.run(`static ${file}`);
  assert.ok(Number(messages) >= 4);
  const page = await context.newPage();
  let sockets = 0;
  page.on('websocket', () => { sockets += 1; });
  await page.goto(`file://${file}`);
  await page.waitForFunction(() => window.robodyn_viewer !== undefined);
  assert.equal(await page.evaluate(() => window.robodyn_viewer.hasPath('/test/stl')), true);
  // Drawn at least once after the whole (synchronous) replay.
  await page.waitForFunction(() => window.robodyn_viewer.framesRendered > 0, null, { timeout: 30000 });
  const n = await shot(page, 'static_export');
  assert.ok(n.red > 2000 && n.green > 1500 && n.blue > 1500, `static export colours: ${JSON.stringify(n)}`);
  assert.equal(sockets, 0, 'the static page opened a WebSocket');
  await page.close();
});

test('deleting "/" empties the page back to its default scene', async () => {
  const page = await openPage(url);
  await fixture.run('red_box');
  await settle(page);
  assert.equal(await page.evaluate(() => window.robodyn_viewer.hasPath('/test/box')), true);
  await fixture.run('delete /');
  await settle(page);
  assert.equal(await page.evaluate(() => window.robodyn_viewer.hasPath('/test')), false);
  assert.equal(await page.evaluate(() => window.robodyn_viewer.hasPath('/Grid')), true);
  assert.deepEqual(await page.evaluate(() => window.robodyn_viewer.errors), []);
  const n = await shot(page, 'deleted_root');
  assert.ok(n.red < 20, `red pixels after deleting everything: ${n.red}`);
  await page.close();
});
