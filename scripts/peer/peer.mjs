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
const SIZES = [{ width: 1280, height: 720 }, { width: 1920, height: 1080 }];
const sizeTag = (size) => `${size.width}x${size.height}`;
// The same view on every side: panolight's camera and Marzipano take a vertical fov
// (render/camera.h), Pannellum a horizontal one; at 16:9 a 70 degree vertical fov is 102.4 across.
const VFOV_DEG = 70;
const hfovDeg = (size) => 2 * Math.atan(Math.tan(VFOV_DEG * Math.PI / 360) * size.width / size.height) * 180 / Math.PI;
// WebGL on the same GL as panolight's: ANGLE over Mesa's EGL (llvmpipe). Without these Chromium
// takes SwiftShader; the renderer string is checked after every launch.
const ANGLE_FLAGS = ['--use-gl=angle', '--use-angle=gl-egl', '--ignore-gpu-blocklist'];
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
  const a = { quick: false, out: 'out/peer', panolight: '', image: '', scene: '', runs: 0, window: 0 };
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
    else die(`unknown option '${k}'`);
  }
  if (!a.runs) a.runs = 1;
  if (!a.window) a.window = a.quick ? 1 : 5;
  if (!(a.runs >= 1 && a.runs <= 5 && Number.isInteger(a.runs))) die('--runs must be 1..5');
  if (!(a.window > 0 && a.window <= 30)) die('--window must be 0..30 seconds');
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

async function measureBrowser(args, port, runIndex, viewerName, size) {
  const viewer = BROWSER_VIEWERS[viewerName];
  const userDataDir = fs.mkdtempSync(path.join(os.tmpdir(), 'peer-chromium-'));
  const flags = ['--headless', '--no-sandbox', '--disable-background-networking', '--disable-component-update',
    '--disable-sync', '--no-first-run', '--disable-quic', `--window-size=${size.width},${size.height}`, ...ANGLE_FLAGS];
  const before = processTree(process.pid, false);
  if (before.length) die(`child processes already running before Chromium starts: ${before.join(' ')}`);

  const result = { side: viewerName, size: sizeTag(size), run: runIndex, loadavg_1min: os.loadavg()[0] };
  const launchAt = epochMs();
  const context = await chromium.launchPersistentContext(userDataDir, {
    executablePath: CHROMIUM, headless: true, args: flags, viewport: size, timeout: 60000,
  });
  try {
    result.browser_ready_s = (epochMs() - launchAt) / 1000;
    const page = context.pages()[0] || await context.newPage();
    const consoleErrors = [];
    page.on('pageerror', (e) => consoleErrors.push(String(e)));
    const query = `viewer=${viewerName}&hfov=${hfovDeg(size).toFixed(3)}&vfov=${VFOV_DEG}&width=${args.imageSize.width}`;
    await page.goto(`http://127.0.0.1:${port}/page.html?${query}`, { waitUntil: 'domcontentloaded', timeout: 60000 });
    await page.waitForFunction(() => window.peer && (window.peer.first_frame_at || window.peer.error),
      null, { timeout: 90000, polling: 10 });
    const atFirst = sampleTree(process.pid, false);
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
    if (runIndex === 0) await page.screenshot({ path: path.join(args.out, `${viewerName}-${sizeTag(size)}.png`) });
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
    '--scene', args.scene, ...(plain ? ['--input', 'none'] : ['--demo']), '--clock', 'real', '--fov', String(VFOV_DEG)];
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

// medians[size][side][metric] over the runs.
function mediansOf(results) {
  const out = {};
  for (const size of SIZES.map(sizeTag)) {
    out[size] = {};
    for (const side of SIDES) {
      const runs = results.filter((r) => r.size === size && r.side === side).map(withCpuPerFrame);
      out[size][side] = { runs: runs.length, gl: runs[0]?.gl?.renderer ?? 'NA' };
      for (const m of METRICS) out[size][side][m.key] = median(runs.map((r) => r[m.key]));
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
  console.log('\nGL renderer strings (every side must read llvmpipe):');
  for (const side of SIDES) console.log(`  ${SIDE_LABELS[side]}: ${med[sizeTag(SIZES[0])][side].gl}`);
  console.log(`load average (1 min, 5 min, 15 min) at start ${setup.loadavg_at_start.map((x) => x.toFixed(1)).join(' ')}, ` +
    `at end ${os.loadavg().map((x) => x.toFixed(1)).join(' ')}, on ${os.cpus().length} cores`);
  console.log(`[demo]: panolight's demo, view turning and the sun patch relit every frame; [plain]: no demo, still sun, still view`);
  if (error) console.log(`peer: FAILED: ${error}`);
  console.log(`wrote ${path.join(args.out, 'peer.csv')}, targets.csv and peer.json`);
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
    chromium_gl_flags: ANGLE_FLAGS, pannellum: version('pannellum'), marzipano: version('marzipano'),
    playwright_core: version('playwright-core'), cpus: os.cpus().length, loadavg_at_start: os.loadavg(),
    started_utc: new Date().toISOString() };

  const server = await startServer(args.image);
  const port = server.address().port;
  const results = [];
  let error = '';
  try {
    // Every side at both sizes in each run, one after another, so the load is alike for all.
    // The two panolight modes swap places on odd runs, so that neither is always the one that
    // starts while the last Chromium is still winding down (it measured demo's first frame 0.2 s
    // later than plain's for the same CPU seconds), and each side after a browser waits 3 s.
    for (let i = 0; i < args.runs; i++) {
      const order = i % 2 === 0 ? SIDES : ['pannellum', 'marzipano', 'panolight_plain', 'panolight_demo'];
      for (const size of SIZES) {
        for (const side of order) {
          console.log(`peer: run ${i + 1}/${args.runs}: ${sizeTag(size)} ${SIDE_LABELS[side]} (load ${os.loadavg()[0].toFixed(1)}) ...`);
          if (side in BROWSER_VIEWERS) results.push(await measureBrowser(args, port, i, side, size));
          else results.push(await measurePanolight(args, i, side === 'panolight_plain', size));
          await sleep(side in BROWSER_VIEWERS ? 3000 : 1000);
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
