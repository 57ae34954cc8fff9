// peer.mjs: the side-by-side peer measurement (issues 6 and 12). Shows one equirectangular
// panorama at 1280x720 and at 1920x1080 in Pannellum and in Marzipano, each inside Debian's
// headless Chromium (driven by playwright-core) with WebGL on Mesa's llvmpipe through ANGLE's
// gl-egl backend, and in `panolight run --display headless` (demo and plain), all in one run.
// Measures on each: launch -> first frame, frames per second while the view turns, memory
// (PSS summed over the whole process tree; RSS too for panolight), CPU in cores, and the GL
// renderer string, which must read llvmpipe on every side (else the run fails). Writes
// OUT/peer.csv (size,metric,one column per side), OUT/targets.csv (issue 12's targets),
// OUT/peer.json (every run, every detail) and prints the tables. Started by run.sh, which
// installs what it needs; see docs/peer.md.
import { chromium } from 'playwright-core';
import { execFileSync, spawn, spawnSync } from 'node:child_process';
import fs from 'node:fs';
import http from 'node:http';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const here = path.dirname(fileURLToPath(import.meta.url));
const CHROMIUM = '/usr/bin/chromium';
// The sizes measured, in order (--sizes picks some: a short check at one size).
const ALL_SIZES = [{ width: 1280, height: 720 }, { width: 1920, height: 1080 }];
let SIZES = ALL_SIZES;
const sizeTag = (size) => `${size.width}x${size.height}`;
// The same view on every side: panolight's camera and Marzipano take a vertical fov
// (render/camera.h), Pannellum a horizontal one; at 16:9 a 70 degree vertical fov is 102.4 across.
const VFOV_DEG = 70;
const hfovDeg = (size) => 2 * Math.atan(Math.tan(VFOV_DEG * Math.PI / 360) * size.width / size.height) * 180 / Math.PI;
// WebGL on the same GL as panolight's: ANGLE over Mesa's EGL (llvmpipe). Without these Chromium
// takes SwiftShader; the renderer string is checked after every launch.
const ANGLE_FLAGS = ['--use-gl=angle', '--use-angle=gl-egl', '--ignore-gpu-blocklist'];
// fps without a 60 Hz cap (issue 12). panolight: `--clock unpaced`, real time driving the demo's
// pan as with `--clock real`, a frame whenever the (headless) display takes one.
// Chromium: --disable-frame-rate-limit turns off begin-frame limiting in the renderer's cc
// scheduler and the display scheduler (viz) and implies --disable-gpu-vsync, named here too;
// requestAnimationFrame then runs as fast as the page draws (probeChromiumPacing measures it on
// a trivial page before the viewers). But the display compositor then does not take every WebGL
// frame, and a frame it does not take is not finished (peer_page.js): counted as is, the viewers
// "drew" 370-1020 frames a second at 1280x720 for 2-5 ms of CPU each, less than a bare blit.
// So unpaced, each viewer finishes every frame it counts with a one-pixel readPixels (`sync`),
// which also serialises the page with the GPU process: Marzipano then drew fewer frames than
// paced. Each viewer therefore runs in both modes, and its figures are those of the mode with
// the higher fps: the browser's best honest rate (BROWSER_MODES; --browser-modes picks).
const UNPACED_FLAGS = ['--disable-frame-rate-limit', '--disable-gpu-vsync'];
const BROWSER_MODES = {
  paced: { flags: [], sync: 'none' },          // Chromium as shipped: every frame composited, at most 60 Hz
  unpaced: { flags: UNPACED_FLAGS, sync: 'readpixels' }, // no cap, every counted frame finished
};
const PANOLIGHT_CLOCK = 'unpaced';
const CAP_HZ = 60; // a paced Chromium's animation frames a second (headless)
// A paced Chromium delivers 60 animation frames a second; an unpaced one delivered 900-1100 on a
// 320x180 page that clears a WebGL canvas per frame (load 1.5-2.4). Below this, the run fails.
const UNPACED_PROBE_MIN_FPS = 90;
const BROWSER_VIEWERS = {
  pannellum: { label: 'Pannellum' }, // page.html?viewer=pannellum
  marzipano: { label: 'Marzipano' },
};
const YAW_DEG_PER_S = 30;     // the view turns this fast on both sides (panolight: [demo] pan_deg_per_s)
const CLK_TCK = Number(execFileSync('getconf', ['CLK_TCK']).toString().trim()) || 100;

function die(message) {
  console.error(`peer: ${message}`);
  process.exit(1);
}

// ---- command line (run.sh passes everything through) ----
function parseArgs(argv) {
  const a = { quick: false, out: 'out/peer', panolight: '', image: '', scene: '', runs: 0, window: 0, sizes: '', sync: '', browserModes: 'paced,unpaced' };
  for (let i = 0; i < argv.length; i++) {
    const k = argv[i];
    const value = () => {
      if (i + 1 >= argv.length) die(`option ${k} needs a value`);
      return argv[++i];
    };
    if (k === '--quick') a.quick = true;
    else if (k === '--out') a.out = value();
    else if (k === '--panolight') a.panolight = value();
    else if (k === '--image') a.image = value();
    else if (k === '--scene') a.scene = value();
    else if (k === '--runs') a.runs = Number(value());
    else if (k === '--window') a.window = Number(value());
    else if (k === '--sizes') a.sizes = value();
    else if (k === '--sync') a.sync = value(); // how unpaced browsers finish each frame (peer_page.js)
    else if (k === '--browser-modes') a.browserModes = value();
    else die(`unknown option '${k}'`);
  }
  if (!a.runs) a.runs = 1;
  if (!a.window) a.window = a.quick ? 1 : 5;
  if (a.sync && !['readpixels', 'flush', 'none'].includes(a.sync)) die(`--sync '${a.sync}': expected readpixels, flush or none`);
  if (a.sync) BROWSER_MODES.unpaced.sync = a.sync;
  a.browserModes = a.browserModes.split(',');
  if (!a.browserModes.length || a.browserModes.some((m) => !(m in BROWSER_MODES)))
    die(`--browser-modes '${a.browserModes.join(',')}': expected a comma list of ${Object.keys(BROWSER_MODES).join(', ')}`);
  if (!(a.runs >= 1 && a.runs <= 5 && Number.isInteger(a.runs))) die('--runs must be 1..5');
  if (!(a.window > 0 && a.window <= 30)) die('--window must be 0..30 seconds');
  if (a.sizes) {
    const known = ALL_SIZES.map(sizeTag);
    const asked = a.sizes.split(',');
    const bad = asked.filter((x) => !known.includes(x));
    if (bad.length || !asked.length) die(`--sizes '${a.sizes}': expected a comma list of ${known.join(', ')}`);
    SIZES = ALL_SIZES.filter((x) => asked.includes(sizeTag(x)));
  }
  return a;
}

// ---- /proc: the process tree, its PSS and its CPU ticks ----
function readStat(pid) {
  try {
    const s = fs.readFileSync(`/proc/${pid}/stat`, 'utf8');
    const rest = s.slice(s.lastIndexOf(')') + 2).split(' '); // rest[0] is field 3 (state)
    return { ppid: Number(rest[1]), ticks: Number(rest[11]) + Number(rest[12]) };
  } catch {
    return null; // gone
  }
}

// Every process whose ancestry reaches `root` (root itself when includeRoot).
function processTree(root, includeRoot) {
  const children = new Map();
  for (const name of fs.readdirSync('/proc')) {
    if (!/^\d+$/.test(name)) continue;
    const st = readStat(name);
    if (!st) continue;
    if (!children.has(st.ppid)) children.set(st.ppid, []);
    children.get(st.ppid).push(Number(name));
  }
  const out = includeRoot ? [root] : [];
  const todo = [root];
  while (todo.length) {
    for (const c of children.get(todo.pop()) || []) {
      out.push(c);
      todo.push(c);
    }
  }
  return out;
}

// Pss: and Rss: of /proc/PID/smaps_rollup, in kB (0 when the process is gone).
function memKb(pid) {
  try {
    const text = fs.readFileSync(`/proc/${pid}/smaps_rollup`, 'utf8');
    const field = (name) => Number(new RegExp(`^${name}:\\s+(\\d+) kB`, 'm').exec(text)?.[1] ?? 0);
    return { pss: field('Pss'), rss: field('Rss') };
  } catch {
    return { pss: 0, rss: 0 };
  }
}

// A process's command line as its words ([] when it is gone). Chromium's child processes set
// their title: their cmdline is then one string with the words joined by spaces, so split on both.
function cmdlineOf(pid) {
  try {
    return fs.readFileSync(`/proc/${pid}/cmdline`, 'utf8').split(/[\0 ]+/).filter(Boolean);
  } catch {
    return [];
  }
}

// What the launched Chromium really runs with (Debian's wrapper and playwright-core add their
// own switches to ours): the browser process's and the GPU process's command lines, and whether
// the GPU process got --disable-gpu-vsync (which --disable-frame-rate-limit implies there).
function chromiumCommandLines() {
  const lines = processTree(process.pid, false).map(cmdlineOf).filter((c) => c.length);
  const chromiumLines = lines.filter((c) => /chromium/.test(c[0]));
  const browser = chromiumLines.find((c) => !c.some((w) => w.startsWith('--type='))) || [];
  const gpu = chromiumLines.find((c) => c.includes('--type=gpu-process')) || [];
  const has = (c, flag) => c.some((w) => w === flag || w.startsWith(flag + '='));
  return { browser: browser.join(' '), gpu_process: gpu.join(' '),
    unpaced: UNPACED_FLAGS.every((f) => has(browser, f)) && has(gpu, '--disable-gpu-vsync') };
}

// The command lines, checked: a Chromium that is not unpaced fails the run.
function checkUnpaced(who) {
  const c = chromiumCommandLines();
  if (!c.unpaced)
    throw new Error(`${who}: Chromium does not run unpaced (want ${UNPACED_FLAGS.join(' ')} on the browser and ` +
      `--disable-gpu-vsync on the GPU process): browser '${c.browser}', GPU process '${c.gpu_process}'`);
  return c;
}

// One look at the tree: PSS and RSS totals (MB) and the CPU ticks of each process. The RSS sum
// counts shared pages once per process; it is given for panolight (one process), not Chromium.
function sampleTree(root, includeRoot) {
  const pids = processTree(root, includeRoot);
  let pss = 0, rss = 0;
  const ticks = new Map();
  for (const pid of pids) {
    const m = memKb(pid);
    pss += m.pss;
    rss += m.rss;
    const st = readStat(pid);
    if (st) ticks.set(pid, st.ticks);
  }
  return { at: performance.now(), pss_mb: pss / 1024, rss_mb: rss / 1024, ticks, count: pids.length };
}

// CPU cores busy between two samples: ticks gained by processes alive at the end (a process
// born in between counts from zero; one that died in between is lost, rare in a steady view).
function coresBetween(a, b) {
  let ticks = 0;
  for (const [pid, t] of b.ticks) ticks += t - (a.ticks.get(pid) ?? 0);
  return ticks / CLK_TCK / ((b.at - a.at) / 1000);
}

const ticksOf = (sample) => [...sample.ticks.values()].reduce((a, b) => a + b, 0);

const sleep = (ms) => new Promise((r) => setTimeout(r, ms));
const epochMs = () => performance.timeOrigin + performance.now();

// The pixel size of a JPEG (its SOFn marker) or PNG (IHDR): Marzipano's geometry needs the width.
function imageSize(file) {
  const b = fs.readFileSync(file);
  if (b.length > 24 && b.readUInt32BE(0) === 0x89504e47) return { width: b.readUInt32BE(16), height: b.readUInt32BE(20) };
  if (b[0] === 0xff && b[1] === 0xd8) {
    for (let i = 2; i + 9 < b.length;) {
      if (b[i] !== 0xff) { i++; continue; }
      const marker = b[i + 1];
      if (marker >= 0xc0 && marker <= 0xcf && ![0xc4, 0xc8, 0xcc].includes(marker))
        return { width: b.readUInt16BE(i + 7), height: b.readUInt16BE(i + 5) };
      if (marker === 0xd8 || marker === 0x01 || (marker >= 0xd0 && marker <= 0xd7)) { i += 2; continue; }
      i += 2 + b.readUInt16BE(i + 2);
    }
  }
  die(`${file}: neither a JPEG with a frame header nor a PNG (the browser viewers need its size)`);
}

// ---- the static server for the browser viewers (127.0.0.1 only) ----
function startServer(imagePath) {
  const modules = path.join(here, 'node_modules');
  const types = { '.html': 'text/html', '.js': 'text/javascript', '.css': 'text/css',
    '.jpg': 'image/jpeg', '.jpeg': 'image/jpeg', '.png': 'image/png' };
  const routes = {
    '/page.html': path.join(here, 'page.html'), // one page; ?viewer= picks the viewer's part
    '/peer_page.js': path.join(here, 'peer_page.js'), // what both viewers share
    '/viewer_pannellum.js': path.join(here, 'viewer_pannellum.js'),
    '/viewer_marzipano.js': path.join(here, 'viewer_marzipano.js'),
    '/peer_page.css': path.join(here, 'peer_page.css'),
    '/pannellum/pannellum.js': path.join(modules, 'pannellum', 'build', 'pannellum.js'),
    '/pannellum/pannellum.css': path.join(modules, 'pannellum', 'build', 'pannellum.css'),
    '/marzipano/marzipano.js': path.join(modules, 'marzipano', 'dist', 'marzipano.js'),
    '/pano': imagePath,
  };
  const server = http.createServer((req, res) => {
    const file = routes[new URL(req.url, 'http://127.0.0.1').pathname];
    if (!file) {
      res.writeHead(404).end();
      return;
    }
    fs.readFile(file, (err, data) => {
      if (err) {
        res.writeHead(500).end(String(err));
        return;
      }
      res.writeHead(200, { 'Content-Type': types[path.extname(file).toLowerCase()] || 'application/octet-stream',
        'Cache-Control': 'no-store' });
      res.end(data);
    });
  });
  return new Promise((resolve, reject) => {
    server.once('error', reject);
    server.listen(0, '127.0.0.1', () => resolve(server));
  });
}

// Samples the tree every `periodMs` until `done` settles; returns the samples.
async function sampleUntil(done, root, includeRoot, periodMs) {
  let finished = false;
  done.then(() => { finished = true; }, () => { finished = true; });
  const samples = [];
  while (!finished) {
    await Promise.race([sleep(periodMs), done.catch(() => {})]);
    if (!finished) samples.push(sampleTree(root, includeRoot));
  }
  return samples;
}

// ---- a browser viewer (Pannellum or Marzipano) in Chromium ----
// The renderer string must name llvmpipe: anything else (SwiftShader, no WebGL) is not the
// same GL as panolight's and the figures would not compare.
function checkLlvmpipe(who, renderer) {
  if (!/llvmpipe/i.test(String(renderer)))
    throw new Error(`${who}: WebGL renderer is '${renderer}', not llvmpipe: ANGLE gl-egl did not take (flags ${ANGLE_FLAGS.join(' ')})`);
}

// The switches a Chromium launch gets: headless, quiet, WebGL on llvmpipe, and the mode's.
const chromiumFlags = (size, mode) => ['--headless', '--no-sandbox', '--disable-background-networking',
  '--disable-component-update', '--disable-sync', '--no-first-run', '--disable-quic',
  `--window-size=${size.width},${size.height}`, ...ANGLE_FLAGS, ...BROWSER_MODES[mode].flags];

// Is Chromium unpaced? One launch with the viewers' switches on a trivial page: a 320x180 WebGL
// canvas cleared once per animation frame for a second. A paced Chromium gives 60 callbacks a
// second; fewer than UNPACED_PROBE_MIN_FPS fails the run (the flags did not take). A second
// launch is tried first: the first launch after Chromium's install gave 0.8 a second (its
// caches being built; 991 on the next launch, 2026-12-25).
async function probeChromiumPacing() {
  try {
    return await probeChromiumPacingOnce();
  } catch (e) {
    if (!/still paced/.test(e.message)) throw e;
    console.log(`peer: ${e.message}; launching Chromium once more`);
    return await probeChromiumPacingOnce();
  }
}

async function probeChromiumPacingOnce() {
  const size = { width: 320, height: 180 };
  const userDataDir = fs.mkdtempSync(path.join(os.tmpdir(), 'peer-chromium-'));
  const flags = chromiumFlags(size, 'unpaced');
  const context = await chromium.launchPersistentContext(userDataDir, {
    executablePath: CHROMIUM, headless: true, args: flags, viewport: size, timeout: 60000,
  });
  try {
    const page = context.pages()[0] || await context.newPage();
    await page.setContent('<canvas id="c" width="320" height="180"></canvas>');
    const probe = await page.evaluate(() => new Promise((resolve) => {
      const gl = document.getElementById('c').getContext('webgl');
      const ext = gl && gl.getExtension('WEBGL_debug_renderer_info');
      const renderer = !gl ? 'no WebGL' : ext ? gl.getParameter(ext.UNMASKED_RENDERER_WEBGL) : gl.getParameter(gl.RENDERER);
      let n = 0, t0 = null;
      function step(ts) {
        if (t0 === null) t0 = ts;
        n++;
        if (gl) {
          gl.clearColor(n % 2, 0, 0, 1);
          gl.clear(gl.COLOR_BUFFER_BIT);
        }
        if (ts - t0 < 1000) requestAnimationFrame(step);
        else resolve({ frames: n, fps: (n - 1) / ((ts - t0) / 1000), renderer });
      }
      requestAnimationFrame(step);
    }));
    const result = { ...probe, size: sizeTag(size), flags, loadavg_1min: os.loadavg()[0],
      chromium_cmdline: checkUnpaced('Chromium pacing probe') };
    checkLlvmpipe('Chromium pacing probe', probe.renderer);
    if (!(probe.fps >= UNPACED_PROBE_MIN_FPS))
      throw new Error(`Chromium is still paced: ${probe.fps.toFixed(1)} animation frames a second on a trivial page ` +
        `(want >= ${UNPACED_PROBE_MIN_FPS}; flags ${UNPACED_FLAGS.join(' ')}; load ${os.loadavg()[0].toFixed(1)})`);
    return result;
  } finally {
    await context.close();
    fs.rmSync(userDataDir, { recursive: true, force: true });
  }
}

async function measureBrowser(args, port, runIndex, viewerName, size, mode) {
  const viewer = BROWSER_VIEWERS[viewerName];
  const userDataDir = fs.mkdtempSync(path.join(os.tmpdir(), 'peer-chromium-'));
  const flags = chromiumFlags(size, mode);
  const sync = BROWSER_MODES[mode].sync;
  const before = processTree(process.pid, false);
  if (before.length) die(`child processes already running before Chromium starts: ${before.join(' ')}`);

  const result = { side: viewerName, mode, sync, size: sizeTag(size), run: runIndex, loadavg_1min: os.loadavg()[0],
    command: `chromium ${flags.join(' ')}` };
  const launchAt = epochMs();
  const context = await chromium.launchPersistentContext(userDataDir, {
    executablePath: CHROMIUM, headless: true, args: flags, viewport: size, timeout: 60000,
  });
  try {
    result.browser_ready_s = (epochMs() - launchAt) / 1000;
    const page = context.pages()[0] || await context.newPage();
    const consoleErrors = [];
    page.on('pageerror', (e) => consoleErrors.push(String(e)));
    const query = `viewer=${viewerName}&hfov=${hfovDeg(size).toFixed(3)}&vfov=${VFOV_DEG}&width=${args.imageSize.width}` +
      `&sync=${sync}`;
    await page.goto(`http://127.0.0.1:${port}/page.html?${query}`, { waitUntil: 'domcontentloaded', timeout: 60000 });
    await page.waitForFunction(() => window.peer && (window.peer.first_frame_at || window.peer.error),
      null, { timeout: 90000, polling: 10 });
    const atFirst = sampleTree(process.pid, false);
    result.chromium_cmdline = mode === 'unpaced' ? checkUnpaced(viewer.label) : chromiumCommandLines();
    const peer = await page.evaluate(() => window.peer);
    if (peer.error) throw new Error(`${viewer.label}: ${peer.error}`);
    if (consoleErrors.length) throw new Error(`${viewer.label}: page error: ${consoleErrors[0]}`);
    result.first_frame_s = (peer.load_at - launchAt) / 1000;        // the viewer's "drawn" event
    result.first_present_s = (peer.first_frame_at - launchAt) / 1000; // two frames later
    result.first_frame_cpu_s = ticksOf(atFirst) / CLK_TCK; // everything the tree did to get there
    result.gl = await page.evaluate(() => window.peerGlInfo());
    checkLlvmpipe(`${viewer.label} ${sizeTag(size)}`, result.gl.renderer);

    // The rotation window: the page turns the view per animation frame; here we sample the tree.
    const start = sampleTree(process.pid, false);
    const rotation = page.evaluate(([ms, speed]) => window.peerRotate(ms, speed), [args.window * 1000, YAW_DEG_PER_S]);
    const samples = await sampleUntil(rotation, process.pid, false, 1000);
    const rot = await rotation;
    const end = sampleTree(process.pid, false);
    if (!(rot.frames > 1 && rot.span_ms > 0)) throw new Error(`${viewer.label}: ${rot.frames} frame(s) drawn while turning`);
    result.frames = rot.frames;
    result.fps = (rot.frames - 1) / (rot.span_ms / 1000);
    result.cpu_cores = coresBetween(start, end);
    result.pss_mb = Math.max(start.pss_mb, end.pss_mb, ...samples.map((x) => x.pss_mb));
    result.processes = end.count;
    result.window_s = (end.at - start.at) / 1000;
    // The view each viewer showed (run 0). Not page.screenshot(): it never returns from a
    // Chromium with --disable-frame-rate-limit (crbug.com/1296712); the page reads its canvas.
    if (runIndex === 0 && mode === args.browserModes[0]) {
      const png = await page.evaluate(() => window.peerSnapshot());
      if (!String(png).startsWith('data:image/png;base64,')) throw new Error(`${viewer.label}: no snapshot of the view`);
      fs.writeFileSync(path.join(args.out, `${viewerName}-${sizeTag(size)}.png`), Buffer.from(png.split(',')[1], 'base64'));
    }
  } finally {
    await context.close();
    fs.rmSync(userDataDir, { recursive: true, force: true });
  }
  return result;
}

// ---- panolight ----
// The subcommands `panolight --help` lists (CLI11 prints them under "Subcommands:"); asking
// `panolight run --help` is no test, since --help wins over an unknown subcommand.
function panolightCommands(bin) {
  let text = '';
  try {
    text = execFileSync(bin, ['--help'], { timeout: 10000 }).toString();
  } catch (e) {
    text = String(e.stdout || '');
  }
  const i = text.indexOf('Subcommands:');
  if (i < 0) return [];
  return text.slice(i).split('\n').slice(1).map((l) => /^\s+(\S+)/.exec(l)?.[1]).filter(Boolean);
}

function countLines(file) {
  try {
    const s = fs.readFileSync(file, 'utf8');
    let n = 0;
    for (let i = 0; i < s.length; i++) if (s.charCodeAt(i) === 10) n++;
    return n;
  } catch {
    return 0;
  }
}

// plain = false: the demo (view turning, sun moving, so the sun patch is recomputed and its
// light map redrawn every frame). plain = true: the plain view, no demo and a still sun, so no
// relighting; the view stands still, which costs panolight the same per frame (it redraws the
// whole view every frame, whatever the yaw).
async function measurePanolight(args, runIndex, plain, size) {
  const bin = args.panolight;
  if (!bin || !fs.existsSync(bin)) throw new Error(`no panolight executable at '${bin}'`);
  const commands = panolightCommands(bin);
  if (!commands.includes('run')) throw new Error(`${bin} has no 'run' (it has: ${commands.join(' ') || 'none'})`);
  const tag = `${plain ? 'plain' : 'demo'}-${sizeTag(size)}-${runIndex}`;
  const trace = path.join(args.out, `panolight-trace-${tag}.jsonl`);
  fs.rmSync(trace, { force: true });
  // A config of our own, so nothing comes from /etc/panolight/panolight.toml: the demo pans as
  // fast as the browser pages turn (view.follow = pan: the camera follows the pan, not the
  // patch); the plain view never falls into the demo and holds its view (follow = fixed).
  const config = path.join(args.out, `panolight-${plain ? 'plain' : 'demo'}.toml`);
  fs.writeFileSync(config, `# Written by scripts/peer/peer.mjs for the ${plain ? 'plain view (no demo, still sun)' : 'demo'}.\n` +
    (plain ? `[demo]\nstart = false\nidle_timeout_s = 0.0\n\n[view]\nfollow = "fixed"\n`
      : `[demo]\nstart = true\npan_deg_per_s = ${YAW_DEG_PER_S}.0\n\n[view]\nfollow = "pan"\n`));
  // --duration counts from the display's opening, start-up included, so it cannot end a window
  // that starts at the first frame: the driver stops the player with SIGTERM (its clean stop,
  // exit 0) after the window; --duration is only a backstop.
  const duration = args.window + 120;
  const common = ['--config', config, '--display', 'headless', '--size', sizeTag(size),
    '--scene', args.scene, ...(plain ? ['--input', 'none'] : ['--demo']), '--clock', PANOLIGHT_CLOCK, '--fov', String(VFOV_DEG)];
  const argv = ['run', ...common, '--duration', String(duration), '--trace', trace];
  const log = fs.openSync(path.join(args.out, `panolight-${tag}.log`), 'w');
  const launchAt = epochMs();
  const child = spawn(bin, argv, { stdio: ['ignore', log, log] });
  const exited = new Promise((resolve) => child.on('exit', (code, signal) => resolve({ code, signal })));
  let exit = null;
  exited.then((e) => { exit = e; });
  const result = { side: plain ? 'panolight_plain' : 'panolight_demo', size: sizeTag(size), run: runIndex, loadavg_1min: os.loadavg()[0], command: `panolight ${argv.join(' ')}` };
  try {
    // First present: the first trace line (written and flushed after the frame is presented).
    while (!exit && countLines(trace) === 0) {
      if (epochMs() - launchAt > 60000) throw new Error('no frame within 60 s');
      await sleep(2);
    }
    if (exit && countLines(trace) === 0) throw new Error(`panolight exited (${exit.code ?? exit.signal}) before its first frame; see ${args.out}/panolight-${tag}.log`);
    result.first_frame_s = (epochMs() - launchAt) / 1000;
    const start = sampleTree(child.pid, true);
    result.first_frame_cpu_s = ticksOf(start) / CLK_TCK;
    const framesAtStart = countLines(trace);
    const window = sleep(args.window * 1000);
    const samples = await sampleUntil(window, child.pid, true, 1000);
    const end = sampleTree(child.pid, true);
    const framesAtEnd = countLines(trace);
    if (exit) throw new Error(`panolight exited (${exit.code ?? exit.signal}) inside the measurement window`);
    result.frames = framesAtEnd - framesAtStart;
    result.fps = result.frames / ((end.at - start.at) / 1000);
    result.cpu_cores = coresBetween(start, end);
    result.pss_mb = Math.max(start.pss_mb, end.pss_mb, ...samples.map((s) => s.pss_mb));
    result.rss_mb = Math.max(start.rss_mb, end.rss_mb, ...samples.map((s) => s.rss_mb));
    result.processes = end.count;
    result.window_s = (end.at - start.at) / 1000;
    child.kill('SIGTERM');
    const e = await Promise.race([exited, sleep(10000).then(() => null)]);
    if (!e) throw new Error('panolight did not stop within 10 s of SIGTERM');
    if (e.code !== 0) throw new Error(`panolight exited with ${e.code ?? e.signal}; see ${args.out}/panolight-${tag}.log`);
    const lines = fs.readFileSync(trace, 'utf8').trim().split('\n').map((l) => JSON.parse(l));
    const renderMs = lines.map((l) => l.render_ms).filter((v) => typeof v === 'number').sort((a, b) => a - b);
    result.trace_frames = lines.length;
    result.render_ms_median = renderMs.length ? renderMs[renderMs.length >> 1] : null;
    const yaws = lines.map((l) => l.view_yaw_deg).filter((v) => typeof v === 'number');
    result.view_turned = yaws.length > 1 && Math.max(...yaws) - Math.min(...yaws) > 1;
    const recomputes = lines.slice(1).filter((l) => l.recompute_us > 0).length;
    result.relit_frames_share = lines.length > 1 ? recomputes / (lines.length - 1) : 0;
    if (!plain && !result.view_turned) throw new Error('the demo did not turn the view (view_yaw_deg in the trace)');
  } finally {
    if (!exit) child.kill('SIGTERM');
    await exited;
    fs.closeSync(log);
  }
  const m = /first frame presented ([0-9.]+) ms after/.exec(fs.readFileSync(path.join(args.out, `panolight-${tag}.log`), 'utf8'));
  if (m) result.first_present_logged_s = Number(m[1]) / 1000; // the player's own figure: from the kernel's process start (fork/exec)
  if (runIndex === 0) {
    result.gl = { renderer: panolightGlRenderer(bin, common) };
    checkLlvmpipe(`panolight ${plain ? 'plain' : 'demo'} ${sizeTag(size)}`, result.gl.renderer);
  }
  return result;
}

// The GL renderer: panolight logs "BACKEND: GL_VERSION, GL_RENDERER" at debug level, so one
// more frame with -v, apart from the measured runs (whose logging stays at info).
function panolightGlRenderer(bin, common) {
  try {
    const r = spawnSync(bin, ['-v', 'run', ...common, '--frames', '1'], { timeout: 30000 });
    const text = String(r.stdout) + String(r.stderr);
    const m = /: (OpenGL ES [^,\n]+), ([^\n]+)/.exec(text);
    return m ? `${m[2].trim()} (${m[1].trim()})` : 'unknown (not in the -v log)';
  } catch {
    return 'unknown';
  }
}

// ---- results ----
const median = (xs) => {
  const v = xs.filter((x) => Number.isFinite(x)).sort((a, b) => a - b);
  if (!v.length) return NaN;
  return v.length % 2 ? v[v.length >> 1] : (v[v.length / 2 - 1] + v[v.length / 2]) / 2;
};

const SIDES = ['pannellum', 'marzipano', 'panolight_demo', 'panolight_plain'];
const SIDE_LABELS = { pannellum: 'Pannellum', marzipano: 'Marzipano', panolight_demo: 'panolight demo', panolight_plain: 'panolight plain' };
// rss_mb is panolight's alone (one process; an RSS sum over Chromium's processes would count
// its shared pages many times): NA for the browsers.
const METRICS = [
  { key: 'first_frame_s', label: 'launch to first frame (s)', digits: 2 },
  // CPU seconds spent from launch to the first frame: start-up work, little disturbed by a busy machine.
  { key: 'first_frame_cpu_s', label: 'CPU to first frame (s)', digits: 2 },
  { key: 'fps', label: 'frames per second, turning', digits: 1 },
  { key: 'pss_mb', label: 'PSS, whole process tree (MB)', digits: 0 },
  { key: 'rss_mb', label: 'RSS, panolight (MB)', digits: 0, only: ['panolight_demo', 'panolight_plain'] },
  { key: 'cpu_cores', label: 'CPU while turning (cores)', digits: 2 },
  // CPU time per frame: what a frame costs, the figure a busy shared machine disturbs least.
  { key: 'cpu_ms_per_frame', label: 'CPU per frame (ms)', digits: 0 },
  { key: 'loadavg_1min', label: 'load average (1 min) before', digits: 1, zeroOk: true },
];
const withCpuPerFrame = (r) => ({ ...r, cpu_ms_per_frame: r.cpu_cores * 1000 / r.fps });

// Issue 12's targets, panolight against the browsers on the same image, size and GL:
// value = the ratio named, met when it reaches the goal.
const TARGETS = [
  { key: 'fps_vs_marzipano', label: 'fps / Marzipano fps', goal: 3, atLeast: true,
    value: (m, mode) => m[mode].fps / m.marzipano.fps },
  { key: 'fps_vs_pannellum', label: 'fps / Pannellum fps', goal: 5, atLeast: true,
    value: (m, mode) => m[mode].fps / m.pannellum.fps },
  { key: 'first_frame_vs_pannellum', label: 'first frame / Pannellum first frame', goal: 0.25, atLeast: false,
    value: (m, mode) => m[mode].first_frame_s / m.pannellum.first_frame_s },
  { key: 'rss_vs_pannellum_pss', label: 'panolight RSS / Pannellum PSS', goal: 1 / 3, atLeast: false,
    value: (m, mode) => m[mode].rss_mb / m.pannellum.pss_mb },
];

function csvField(s) {
  s = String(s);
  return /[",\n]/.test(s) ? `"${s.replace(/"/g, '""')}"` : s;
}
const fmt = (x, d) => (Number.isFinite(x) ? x.toFixed(d) : 'NA');

// The medians of some runs of one side: { runs, gl, metric: median, ... }.
function mediansOfRuns(runs) {
  const out = { runs: runs.length, gl: runs.find((r) => r.gl)?.gl?.renderer ?? 'NA' };
  for (const m of METRICS) out[m.key] = median(runs.map((r) => r[m.key]));
  return out;
}

// medians[size][side][metric] over the runs. A browser side's are those of its mode (paced or
// unpaced) with the higher median fps; `mode` names it and `by_mode` keeps both.
function mediansOf(results) {
  const out = {};
  for (const size of SIZES.map(sizeTag)) {
    out[size] = {};
    for (const side of SIDES) {
      const runs = results.filter((r) => r.size === size && r.side === side).map(withCpuPerFrame);
      if (side.startsWith('panolight')) {
        out[size][side] = { ...mediansOfRuns(runs), mode: `--clock ${PANOLIGHT_CLOCK}` };
        continue;
      }
      const byMode = {};
      for (const mode of Object.keys(BROWSER_MODES)) {
        const mine = runs.filter((r) => r.mode === mode);
        if (mine.length) byMode[mode] = mediansOfRuns(mine);
      }
      const modes = Object.keys(byMode).sort((a, b) => (byMode[b].fps || 0) - (byMode[a].fps || 0));
      out[size][side] = modes.length ? { ...byMode[modes[0]], mode: modes[0], by_mode: byMode }
        : { ...mediansOfRuns([]), mode: 'NA', by_mode: {} };
      // Paced and within 10% of 60: the cap may be what holds it, and its unpaced figure (slowed
      // by the readPixels) is no bound either, so its fps is a floor, and the ratios a ceiling.
      out[size][side].at_cap = out[size][side].mode === 'paced' && out[size][side].fps >= CAP_HZ * 0.9;
    }
  }
  return out;
}

function writeResults(args, results, error, setup) {
  const med = mediansOf(results);
  const rows = [['size', 'metric', ...SIDES]];
  const targets = [['size', 'target', 'panolight', 'value', 'goal', 'met']];
  const w = [34, 10, 10, 15, 15];
  const line = (cells) => cells.map((c, i) => (i === 0 ? c.padEnd(w[i]) : c.padStart(w[i]))).join('  ');
  console.log(`\npeer: ${args.quick ? 'QUICK (timings not meaningful) ' : ''}median of ${args.runs} run(s), ` +
    `${args.window} s turning at ${YAW_DEG_PER_S} deg/s, vertical fov ${VFOV_DEG}`);
  for (const size of SIZES.map(sizeTag)) {
    const m = med[size];
    console.log(`\n${size}`);
    console.log(line(['metric', ...SIDES.map((x) => SIDE_LABELS[x])]));
    for (const k of METRICS) {
      rows.push([size, k.key, ...SIDES.map((x) => fmt(m[x][k.key], k.digits + 1))]);
      console.log(line([k.label, ...SIDES.map((x) => fmt(m[x][k.key], k.digits))]));
    }
    rows.push([size, 'gl_renderer', ...SIDES.map((x) => m[x].gl)]);
    rows.push([size, 'pacing', ...SIDES.map((x) => pacingOf(m[x]))]);
    rows.push([size, 'fps_by_mode', ...SIDES.map((x) => fpsByMode(m[x]))]);
    console.log(line(['fps by mode (the higher is used)', ...SIDES.map((x) => fpsByMode(m[x]))]));
    rows.push([size, 'runs', ...SIDES.map((x) => String(m[x].runs))]);
    for (const t of TARGETS) {
      for (const mode of ['panolight_demo', 'panolight_plain']) {
        const v = t.value(m, mode);
        const met = Number.isFinite(v) && (t.atLeast ? v >= t.goal : v <= t.goal);
        targets.push([size, t.key, mode.replace('panolight_', ''), fmt(v, 3), fmt(t.goal, 3), met ? 'yes' : 'no']);
        console.log(`  target ${t.label} [${mode.replace('panolight_', '')}]: ${fmt(v, 2)} ` +
          `(goal ${t.atLeast ? '>=' : '<='} ${fmt(t.goal, 2)}): ${met ? 'MET' : 'NOT MET'}`);
      }
    }
  }
  fs.writeFileSync(path.join(args.out, 'peer.csv'), rows.map((r) => r.map(csvField).join(',')).join('\n') + '\n');
  fs.writeFileSync(path.join(args.out, 'targets.csv'), targets.map((r) => r.map(csvField).join(',')).join('\n') + '\n');
  fs.writeFileSync(path.join(args.out, 'peer.json'), JSON.stringify({ setup, medians: med, results, error }, null, 2) + '\n');
  fs.writeFileSync(path.join(args.out, 'peer.md'), markdownOf(args, med, targets, error, setup));
  console.log('\nGL renderer strings (every side must read llvmpipe):');
  for (const side of SIDES) console.log(`  ${SIDE_LABELS[side]}: ${med[sizeTag(SIZES[0])][side].gl}`);
  console.log(`load average (1 min, 5 min, 15 min) at start ${setup.loadavg_at_start.map((x) => x.toFixed(1)).join(' ')}, ` +
    `at end ${os.loadavg().map((x) => x.toFixed(1)).join(' ')}, on ${os.cpus().length} cores`);
  console.log(`[demo]: panolight's demo, view turning and the sun patch relit every frame; [plain]: no demo, still sun, still view`);
  for (const size of SIZES.map(sizeTag))
    for (const side of SIDES)
      if (med[size][side].at_cap)
        console.log(`peer: WARNING: ${size} ${SIDE_LABELS[side]} ran paced at ${fmt(med[size][side].fps, 1)} fps, near the ` +
          `${CAP_HZ} Hz cap: its fps is a floor, and the fps targets against it a ceiling`);
  console.log(`pacing: panolight --clock ${PANOLIGHT_CLOCK}; each browser viewer paced (Chromium as shipped) and unpaced ` +
    `(${UNPACED_FLAGS.join(' ')}, every counted frame finished by ${BROWSER_MODES.unpaced.sync})` +
    (setup.chromium_pacing_probe ? ` (unpaced, a trivial page: ${setup.chromium_pacing_probe.fps.toFixed(0)} animation frames a second)` : '') +
    `, its figures from the mode with the higher fps`);
  if (error) console.log(`peer: FAILED: ${error}`);
  console.log(`wrote ${path.join(args.out, 'peer.csv')}, targets.csv, peer.json and peer.md`);
}

// How a side's figures were paced (the CSV's `pacing` row and peer.md), from its medians.
const pacingOf = (m) => (m.mode === 'unpaced' ? `unpaced: ${UNPACED_FLAGS.join(' ')}, sync ${BROWSER_MODES.unpaced.sync}`
  : m.mode === 'paced' ? 'paced: Chromium as shipped' : m.mode);
// A browser's median fps in each mode it ran ("paced 14.8; unpaced 12.1"); panolight's one.
const fpsByMode = (m) => (m.by_mode ? Object.entries(m.by_mode).map(([k, v]) => `${k} ${fmt(v.fps, 1)}`).join('; ')
  : fmt(m.fps, 1));

// peer.md: the medians, the targets and the set-up as markdown tables, ready for docs/peer.md.
function markdownOf(args, med, targets, error, setup) {
  const out = [];
  const end = os.loadavg();
  const loads = (size, side) => fmt(med[size][side].loadavg_1min, 1);
  out.push(`# peer: ${args.quick ? 'QUICK (timings not meaningful), ' : ''}median of ${args.runs} run(s), ` +
    `${args.window} s turning at ${YAW_DEG_PER_S} deg/s, vertical fov ${VFOV_DEG}`, '');
  out.push(`Started ${setup.started_utc}; load average (1, 5, 15 min) ${setup.loadavg_at_start.map((x) => x.toFixed(1)).join(' ')} ` +
    `at the start, ${end.map((x) => x.toFixed(1)).join(' ')} at the end, ${os.cpus().length} cores. ` +
    `Image ${path.basename(setup.image)} (${setup.image_size.width}x${setup.image_size.height}); ${setup.chromium}, ` +
    `Pannellum ${setup.pannellum}, Marzipano ${setup.marzipano}, playwright-core ${setup.playwright_core}.`, '');
  out.push('Pacing:', '');
  out.push(`- panolight: \`--clock ${PANOLIGHT_CLOCK}\` (the measured runs' command lines are in peer.json)`);
  out.push(`- Chromium, both viewers, in each mode of ${args.browserModes.join(', ')}; a viewer's figures are its ` +
    `mode's with the higher median fps. Paced: \`${setup.chromium_flags.paced.join(' ')}\`. Unpaced: ` +
    `\`${setup.chromium_flags.unpaced.join(' ')}\`, each counted frame finished by \`${BROWSER_MODES.unpaced.sync}\`` +
    (setup.chromium_pacing_probe ? `; on a trivial ${setup.chromium_pacing_probe.size} WebGL page it gave ` +
      `${setup.chromium_pacing_probe.fps.toFixed(0)} animation frames a second (paced: 60)` : ''), '');
  for (const size of SIZES.map(sizeTag)) {
    const m = med[size];
    out.push(`**${size}**`, '', `| metric | ${SIDES.map((x) => SIDE_LABELS[x]).join(' | ')} |`,
      `|---|${SIDES.map(() => '---:').join('|')}|`);
    for (const k of METRICS) {
      if (k.key === 'loadavg_1min') continue;
      out.push(`| ${k.label} | ${SIDES.map((x) => (k.only && !k.only.includes(x) ? '' : fmt(m[x][k.key], k.digits))).join(' | ')} |`);
    }
    out.push(`| load average before (1 min) | ${SIDES.map((x) => loads(size, x)).join(' | ')} |`);
    out.push(`| fps by mode (the higher is used) | ${SIDES.map((x) => fpsByMode(m[x])).join(' | ')} |`);
    out.push(`| CPU per frame by mode (ms) | ${SIDES.map((x) => (m[x].by_mode ? Object.entries(m[x].by_mode)
      .map(([k, v]) => `${k} ${fmt(v.cpu_ms_per_frame, 0)}`).join('; ') : fmt(m[x].cpu_ms_per_frame, 0))).join(' | ')} |`);
    out.push(`| pacing of the figures above | ${SIDES.map((x) => '`' + pacingOf(m[x]) + '`').join(' | ')} |`);
    out.push(`| GL renderer | ${SIDES.map((x) => m[x].gl).join(' | ')} |`, '');
  }
  out.push('| size | target | goal | demo | plain |', '|---|---|---:|---:|---:|');
  for (const size of SIZES.map(sizeTag)) {
    for (const t of TARGETS) {
      const cell = (mode) => {
        const r = targets.find((row) => row[0] === size && row[1] === t.key && row[2] === mode);
        return r ? (r[5] === 'yes' ? `**${fmt(Number(r[3]), 2)}** (met)` : fmt(Number(r[3]), 2)) : 'NA';
      };
      out.push(`| ${size} | ${t.label} | ${t.atLeast ? '>=' : '<='} ${fmt(t.goal, 2)} | ${cell('demo')} | ${cell('plain')} |`);
    }
  }
  for (const size of SIZES.map(sizeTag))
    for (const side of SIDES)
      if (med[size][side].at_cap)
        out.push('', `**${size} ${SIDE_LABELS[side]} ran paced at ${fmt(med[size][side].fps, 1)} fps, near the ${CAP_HZ} Hz ` +
          'cap:** its fps is a floor, and the fps targets against it a ceiling.');
  if (error) out.push('', `**FAILED:** ${error}`);
  return out.join('\n') + '\n';
}

// The CSV check that --quick (CI) relies on: the header, and for each size each metric row
// with one field per side holding a positive number (rss_mb: NA for the browsers; the load
// average may be 0), a renderer row naming llvmpipe for every side, and targets.csv's rows.
function checkCsv(out) {
  const file = path.join(out, 'peer.csv');
  const lines = fs.readFileSync(file, 'utf8').trim().split('\n');
  const header = ['size', 'metric', ...SIDES].join(',');
  if (lines[0] !== header) return `${file}:1: header is '${lines[0]}', want '${header}'`;
  for (const size of SIZES.map(sizeTag)) {
    for (const m of METRICS) {
      const i = lines.findIndex((l) => l.startsWith(`${size},${m.key},`));
      if (i < 0) return `${file}: no row '${size},${m.key}'`;
      const cells = lines[i].split(',');
      if (cells.length !== 2 + SIDES.length) return `${file}:${i + 1}: ${cells.length} fields, want ${2 + SIDES.length}`;
      for (const [j, c] of cells.slice(2).entries()) {
        if (m.only && !m.only.includes(SIDES[j])) {
          if (c !== 'NA') return `${file}:${i + 1}: '${c}' for ${SIDES[j]}, want NA`;
          continue;
        }
        const v = Number(c);
        if (!(Number.isFinite(v) && (v > 0 || (m.zeroOk && v === 0)))) return `${file}:${i + 1}: '${c}' (${SIDES[j]}) is not a positive number`;
      }
    }
    const gl = lines.find((l) => l.startsWith(`${size},gl_renderer,`));
    if (!gl || (gl.match(/llvmpipe/gi) || []).length < SIDES.length) return `${file}: ${size}: not every renderer reads llvmpipe: ${gl}`;
  }
  const t = fs.readFileSync(path.join(out, 'targets.csv'), 'utf8').trim().split('\n');
  if (t.length !== 1 + SIZES.length * TARGETS.length * 2) return `${out}/targets.csv: ${t.length - 1} rows, want ${SIZES.length * TARGETS.length * 2}`;
  return '';
}

async function main() {
  const args = parseArgs(process.argv.slice(2));
  fs.mkdirSync(args.out, { recursive: true });
  if (!args.image || !fs.existsSync(args.image)) die(`no panorama image '${args.image}'`);
  if (!fs.existsSync(CHROMIUM)) die(`${CHROMIUM} not found (apt-get install chromium)`);
  args.imageSize = imageSize(args.image);
  const chromiumVersion = execFileSync(CHROMIUM, ['--version'], { stdio: ['ignore', 'pipe', 'ignore'] }).toString().trim();
  const version = (name) => JSON.parse(fs.readFileSync(path.join(here, 'node_modules', name, 'package.json'))).version;
  const setup = { image: args.image, image_size: args.imageSize, scene: args.scene, sizes: SIZES, vfov_deg: VFOV_DEG,
    yaw_deg_per_s: YAW_DEG_PER_S, window_s: args.window, runs: args.runs, quick: args.quick, chromium: chromiumVersion,
    chromium_gl_flags: ANGLE_FLAGS, chromium_unpaced_flags: UNPACED_FLAGS,
    chromium_flags: Object.fromEntries(Object.keys(BROWSER_MODES).map((m) => [m, chromiumFlags({ width: 'W', height: 'H' }, m)])),
    browser_modes: args.browserModes, browser_mode_setup: BROWSER_MODES, panolight_clock: PANOLIGHT_CLOCK, pannellum: version('pannellum'), marzipano: version('marzipano'),
    playwright_core: version('playwright-core'), cpus: os.cpus().length, loadavg_at_start: os.loadavg(),
    started_utc: new Date().toISOString() };

  const server = await startServer(args.image);
  const port = server.address().port;
  const results = [];
  let error = '';
  try {
    // First: does Chromium run unpaced at all (a trivial page past 60 animation frames a second)?
    if (args.browserModes.includes('unpaced')) setup.chromium_pacing_probe = await probeChromiumPacing();
    if (setup.chromium_pacing_probe) console.log(`peer: unpaced Chromium: ${setup.chromium_pacing_probe.fps.toFixed(0)} animation frames a second on a ` +
      `trivial ${setup.chromium_pacing_probe.size} WebGL page (a paced one gives 60)`);
    // Every side at both sizes in each run, one after another, so the load is alike for all.
    // The two panolight modes swap places on odd runs, so that neither is always the one that
    // starts while the last Chromium is still winding down (it measured demo's first frame 0.2 s
    // later than plain's for the same CPU seconds), and each side after a browser waits 3 s.
    for (let i = 0; i < args.runs; i++) {
      const order = i % 2 === 0 ? SIDES : ['pannellum', 'marzipano', 'panolight_plain', 'panolight_demo'];
      for (const size of SIZES) {
        for (const side of order) {
          console.log(`peer: run ${i + 1}/${args.runs}: ${sizeTag(size)} ${SIDE_LABELS[side]} (load ${os.loadavg()[0].toFixed(1)}) ...`);
          if (side in BROWSER_VIEWERS) {
            // Both modes, their order swapped on odd runs (as the panolight modes').
            const modes = i % 2 === 0 ? args.browserModes : [...args.browserModes].reverse();
            for (const mode of modes) {
              console.log(`peer:   ${SIDE_LABELS[side]} ${mode}`);
              results.push(await measureBrowser(args, port, i, side, size, mode));
              await sleep(3000);
            }
          } else {
            results.push(await measurePanolight(args, i, side === 'panolight_plain', size));
            await sleep(1000);
          }
        }
      }
    }
  } catch (e) {
    error = e.message;
    console.error(`peer: ${error}`);
  } finally {
    server.close();
  }
  writeResults(args, results, error, setup);
  if (error) process.exit(1);
  const bad = checkCsv(args.out);
  if (bad) die(`CSV not well formed: ${bad}`);
}

main().catch((e) => die(e.stack || String(e)));
