// peer.mjs: the side-by-side peer measurement (issue 6). Shows one equirectangular panorama at
// 1920x1080 in Pannellum inside Debian's Chromium (headless, driven by playwright-core) and in
// `panolight run --display headless`, and measures on each: launch -> first frame, frames per
// second while the view turns, PSS summed over the whole process tree, and CPU in cores.
// Writes OUT/peer.csv (metric,pannellum,panolight,ratio), OUT/peer.json (every run, every
// detail) and prints a table. Started by run.sh, which installs what it needs; see docs/peer.md.
import { chromium } from 'playwright-core';
import { execFileSync, spawn, spawnSync } from 'node:child_process';
import fs from 'node:fs';
import http from 'node:http';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const here = path.dirname(fileURLToPath(import.meta.url));
const CHROMIUM = '/usr/bin/chromium';
const SIZE = { width: 1920, height: 1080 };
// The same view on both sides: panolight's camera takes a vertical fov (render/camera.h),
// Pannellum a horizontal one; at 16:9 a 70 degree vertical fov is 102.4 degrees across.
const VFOV_DEG = 70;
const HFOV_DEG = 2 * Math.atan(Math.tan(VFOV_DEG * Math.PI / 360) * SIZE.width / SIZE.height) * 180 / Math.PI;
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

function pssKb(pid) {
  try {
    const m = /^Pss:\s+(\d+) kB/m.exec(fs.readFileSync(`/proc/${pid}/smaps_rollup`, 'utf8'));
    return m ? Number(m[1]) : 0;
  } catch {
    return 0;
  }
}

// One look at the tree: PSS total (MB) and the CPU ticks of each process.
function sampleTree(root, includeRoot) {
  const pids = processTree(root, includeRoot);
  let pss = 0;
  const ticks = new Map();
  for (const pid of pids) {
    pss += pssKb(pid);
    const st = readStat(pid);
    if (st) ticks.set(pid, st.ticks);
  }
  return { at: performance.now(), pss_mb: pss / 1024, ticks, count: pids.length };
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

// ---- the static server for Pannellum (127.0.0.1 only) ----
function startServer(imagePath) {
  const pannellumDir = path.join(here, 'node_modules', 'pannellum', 'build');
  const types = { '.html': 'text/html', '.js': 'text/javascript', '.css': 'text/css',
    '.jpg': 'image/jpeg', '.jpeg': 'image/jpeg', '.png': 'image/png' };
  const routes = {
    '/': path.join(here, 'page.html'),
    '/pannellum/pannellum.js': path.join(pannellumDir, 'pannellum.js'),
    '/pannellum/pannellum.css': path.join(pannellumDir, 'pannellum.css'),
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

// ---- Pannellum in Chromium ----
async function measurePannellum(args, port, runIndex) {
  const userDataDir = fs.mkdtempSync(path.join(os.tmpdir(), 'peer-chromium-'));
  const flags = ['--headless', '--no-sandbox', '--disable-background-networking', '--disable-component-update',
    '--disable-sync', '--no-first-run', '--disable-quic', `--window-size=${SIZE.width},${SIZE.height}`];
  const before = processTree(process.pid, false);
  if (before.length) die(`child processes already running before Chromium starts: ${before.join(' ')}`);

  const launchAt = epochMs();
  const context = await chromium.launchPersistentContext(userDataDir, {
    executablePath: CHROMIUM, headless: true, args: flags, viewport: SIZE, timeout: 60000,
  });
  const result = { side: 'pannellum', run: runIndex, loadavg_1min: os.loadavg()[0] };
  try {
    result.browser_ready_s = (epochMs() - launchAt) / 1000;
    const page = context.pages()[0] || await context.newPage();
    const consoleErrors = [];
    page.on('pageerror', (e) => consoleErrors.push(String(e)));
    await page.goto(`http://127.0.0.1:${port}/?hfov=${HFOV_DEG.toFixed(3)}`, { waitUntil: 'domcontentloaded', timeout: 60000 });
    await page.waitForFunction(() => window.peer && (window.peer.first_frame_at || window.peer.error),
      null, { timeout: 60000, polling: 10 });
    const atFirst = sampleTree(process.pid, false);
    const peer = await page.evaluate(() => window.peer);
    if (peer.error) throw new Error(`Pannellum: ${peer.error}`);
    if (consoleErrors.length) throw new Error(`page error: ${consoleErrors[0]}`);
    result.first_frame_s = (peer.load_at - launchAt) / 1000;        // the load event
    result.first_present_s = (peer.first_frame_at - launchAt) / 1000; // two frames later
    result.first_frame_cpu_s = ticksOf(atFirst) / CLK_TCK; // everything the tree did to get there
    result.gl = await page.evaluate(() => window.peerGlInfo());

    // The rotation window: the page turns the view per animation frame; here we sample the tree.
    const start = sampleTree(process.pid, false);
    const rotation = page.evaluate(([ms, speed]) => window.peerRotate(ms, speed), [args.window * 1000, YAW_DEG_PER_S]);
    const samples = await sampleUntil(rotation, process.pid, false, 1000);
    const rot = await rotation;
    const end = sampleTree(process.pid, false);
    result.frames = rot.frames;
    result.fps = (rot.frames - 1) / (rot.span_ms / 1000);
    result.cpu_cores = coresBetween(start, end);
    result.pss_mb = Math.max(start.pss_mb, end.pss_mb, ...samples.map((s) => s.pss_mb));
    result.processes = end.count;
    result.window_s = (end.at - start.at) / 1000;
    if (runIndex === 0) await page.screenshot({ path: path.join(args.out, 'pannellum.png') });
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
async function measurePanolight(args, runIndex, plain) {
  const bin = args.panolight;
  if (!bin || !fs.existsSync(bin)) throw new Error(`no panolight executable at '${bin}'`);
  const commands = panolightCommands(bin);
  if (!commands.includes('run')) {
    if (commands.includes('render')) return measurePanolightRender(args, runIndex);
    throw new Error(`${bin} has neither 'run' nor 'render' (it has: ${commands.join(' ') || 'none'})`);
  }
  const tag = `${plain ? 'plain' : 'demo'}-${runIndex}`;
  const trace = path.join(args.out, `panolight-trace-${tag}.jsonl`);
  fs.rmSync(trace, { force: true });
  // A config of our own, so nothing comes from /etc/panolight/panolight.toml: the demo pans as
  // fast as the Pannellum page turns; the plain view never falls into the demo.
  const config = path.join(args.out, `panolight-${plain ? 'plain' : 'demo'}.toml`);
  fs.writeFileSync(config, `# Written by scripts/peer/peer.mjs for the ${plain ? 'plain view (no demo, still sun)' : 'demo'}.\n` +
    (plain ? `[demo]\nstart = false\nidle_timeout_s = 0.0\n` : `[demo]\nstart = true\npan_deg_per_s = ${YAW_DEG_PER_S}.0\n`));
  // --duration counts from the display's opening, start-up included, so it cannot end a window
  // that starts at the first frame: the driver stops the player with SIGTERM (its clean stop,
  // exit 0) after the window; --duration is only a backstop.
  const duration = args.window + 120;
  const common = ['--config', config, '--display', 'headless', '--size', `${SIZE.width}x${SIZE.height}`,
    '--scene', args.scene, ...(plain ? ['--input', 'none'] : ['--demo']), '--clock', 'real', '--fov', String(VFOV_DEG)];
  const argv = ['run', ...common, '--duration', String(duration), '--trace', trace];
  const log = fs.openSync(path.join(args.out, `panolight-${tag}.log`), 'w');
  const launchAt = epochMs();
  const child = spawn(bin, argv, { stdio: ['ignore', log, log] });
  const exited = new Promise((resolve) => child.on('exit', (code, signal) => resolve({ code, signal })));
  let exit = null;
  exited.then((e) => { exit = e; });
  const result = { side: plain ? 'panolight_plain' : 'panolight', run: runIndex, loadavg_1min: os.loadavg()[0], command: `panolight ${argv.join(' ')}` };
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
  if (m) result.first_present_logged_s = Number(m[1]) / 1000; // from the display's opening, not the exec
  if (runIndex === 0) result.gl = { renderer: panolightGlRenderer(bin, common) };
  return result;
}

// STAND-IN until `panolight run` exists: one `panolight render` of the same view, launch to exit
// (open the display, load the panorama, light map, one view, read back, write a PNG). Its
// "first frame" is an upper bound of run's; PSS and CPU cover the whole short life; no fps.
async function measurePanolightRender(args, runIndex) {
  const png = path.join(args.out, 'panolight-render.png');
  const argv = ['render', '--scene', args.scene, '--view', `0,0,${VFOV_DEG}`, '--size', `${SIZE.width}x${SIZE.height}`,
    '--display', 'headless', '--out', png];
  const launchAt = epochMs();
  const child = spawn(args.panolight, argv, { stdio: ['ignore', 'pipe', 'pipe'] });
  let text = '';
  child.stdout.on('data', (d) => { text += d; });
  child.stderr.on('data', (d) => { text += d; });
  const exited = new Promise((resolve) => child.on('close', (code, signal) => resolve({ code, signal })));
  const first = sampleTree(child.pid, true);
  const samples = await sampleUntil(exited, child.pid, true, 10);
  const e = await exited;
  const wall = (epochMs() - launchAt) / 1000;
  fs.writeFileSync(path.join(args.out, `panolight-render-${runIndex}.log`), text);
  if (e.code !== 0) throw new Error(`panolight render exited with ${e.code ?? e.signal}: ${text.trim().split('\n').pop()}`);
  const last = samples.length ? samples[samples.length - 1] : first;
  return { side: 'panolight', run: runIndex, stand_in: true, command: `panolight ${argv.join(' ')}`,
    first_frame_s: wall, first_frame_cpu_s: ticksOf(last) / CLK_TCK, fps: NaN, cpu_cores: coresBetween(first, last), window_s: (last.at - first.at) / 1000,
    pss_mb: Math.max(first.pss_mb, ...samples.map((x) => x.pss_mb)), processes: last.count,
    gl: { renderer: 'see the run command, once it exists' } };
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

// ratio: how many times better panolight is (> 1: panolight better), so every row reads alike.
const METRICS = [
  { key: 'first_frame_s', label: 'launch to first frame (s)', better: 'lower', digits: 3 },
  // CPU seconds spent from launch to the first frame: start-up work, little disturbed by a busy machine.
  { key: 'first_frame_cpu_s', label: 'CPU to first frame (s)', better: 'lower', digits: 2 },
  { key: 'fps', label: 'frames per second, turning', better: 'higher', digits: 1 },
  { key: 'pss_mb', label: 'PSS, whole process tree (MB)', better: 'lower', digits: 0 },
  { key: 'cpu_cores', label: 'CPU while turning (cores)', better: 'lower', digits: 2 },
  // CPU time per frame: what a frame costs, the figure a busy shared machine disturbs least.
  { key: 'cpu_ms_per_frame', label: 'CPU per frame (ms)', better: 'lower', digits: 0 },
];
const withCpuPerFrame = (r) => ({ ...r, cpu_ms_per_frame: r.cpu_cores * 1000 / r.fps });

function csvField(s) {
  s = String(s);
  return /[",\n]/.test(s) ? `"${s.replace(/"/g, '""')}"` : s;
}

// Rows KEY (Pannellum against panolight's demo) and KEY_plain (against panolight's plain view,
// when measured); the Pannellum column is the same in both.
function writeResults(args, pann, pano, plain, panoError, setup) {
  pann = pann.map(withCpuPerFrame);
  pano = pano.map(withCpuPerFrame);
  plain = plain.map(withCpuPerFrame);
  const rows = [['metric', 'pannellum', 'panolight', 'ratio']];
  const table = [];
  const fmt = (x, d) => (Number.isFinite(x) ? x.toFixed(d) : 'NA');
  for (const [suffix, runs, note] of [['', pano, 'demo'], ['_plain', plain, 'plain']]) {
    if (suffix && !runs.length) continue;
    for (const m of METRICS) {
      const a = median(pann.map((r) => r[m.key]));
      const b = median(runs.map((r) => r[m.key]));
      const ratio = m.better === 'higher' ? b / a : a / b;
      rows.push([m.key + suffix, fmt(a, m.digits + 1), fmt(b, m.digits + 1), fmt(ratio, 2)]);
      table.push([`${m.label} [${note}]`, fmt(a, m.digits), fmt(b, m.digits), Number.isFinite(ratio) ? `${ratio.toFixed(1)}x` : 'NA']);
    }
  }
  rows.push(['gl_renderer', pann[0]?.gl?.renderer ?? 'NA', pano[0]?.gl?.renderer ?? 'NA', '']);
  rows.push(['runs', String(pann.length), String(pano.length), '']);
  rows.push(['command', 'chromium+pannellum', pano[0]?.stand_in ? 'STAND-IN: panolight render (one frame, no fps)' : 'panolight run', '']);
  fs.writeFileSync(path.join(args.out, 'peer.csv'), rows.map((r) => r.map(csvField).join(',')).join('\n') + '\n');
  fs.writeFileSync(path.join(args.out, 'peer.json'), JSON.stringify({ setup, pannellum: pann, panolight: pano,
    panolight_plain: plain, panolight_error: panoError }, null, 2) + '\n');

  const w = [40, 10, 10, 7];
  const line = (cells) => cells.map((c, i) => (i === 0 ? c.padEnd(w[i]) : c.padStart(w[i]))).join('  ');
  console.log(`\npeer: ${args.quick ? 'QUICK (timings not meaningful) ' : ''}median of ${args.runs} run(s), ` +
    `${SIZE.width}x${SIZE.height}, ${args.window} s turning at ${YAW_DEG_PER_S} deg/s, vertical fov ${VFOV_DEG} (hfov ${HFOV_DEG.toFixed(1)})`);
  console.log(line(['metric', 'Pannellum', 'panolight', 'ratio']));
  for (const r of table) console.log(line(r));
  console.log(`Pannellum GL: ${pann[0]?.gl?.renderer ?? 'NA'}`);
  console.log(`panolight GL: ${pano[0]?.gl?.renderer ?? 'NA'}`);
  if (panoError) console.log(`panolight: NOT MEASURED: ${panoError}`);
  if (pano[0]?.stand_in) console.log(`panolight: STAND-IN (no 'run' yet): ${pano[0].command}`);
  console.log(`[demo]: panolight's demo, view turning and the sun patch relit every frame; [plain]: no demo, still sun, no relighting`);
  console.log(`load average (1 min) before each side: ${[...pann, ...pano, ...plain].map((r) => r.loadavg_1min.toFixed(1)).join(' ')} on ${os.cpus().length} cores`);
  console.log(`ratio: how many times better panolight is (> 1: panolight better)`);
  console.log(`wrote ${path.join(args.out, 'peer.csv')} and peer.json`);
}

// The CSV check that --quick (CI) relies on: the header, and each metric row (KEY, and KEY_plain
// unless panolight ran as the stand-in) with four fields and positive numbers. The stand-in has
// no fps, so its fps and CPU-per-frame cells may be NA.
function checkCsv(file) {
  const lines = fs.readFileSync(file, 'utf8').trim().split('\n');
  if (lines[0] !== 'metric,pannellum,panolight,ratio') return `${file}:1: header is '${lines[0]}'`;
  const standIn = lines.some((l) => l.startsWith('command,') && l.includes('STAND-IN'));
  for (const suffix of standIn ? [''] : ['', '_plain']) {
    for (const m of METRICS) {
      const key = m.key + suffix;
      const i = lines.findIndex((l) => l.startsWith(`${key},`));
      if (i < 0) return `${file}: no row '${key}'`;
      const cells = lines[i].split(',');
      if (cells.length !== 4) return `${file}:${i + 1}: ${cells.length} fields, want 4`;
      for (const [j, c] of cells.slice(1).entries()) {
        if (standIn && (m.key === 'fps' || m.key === 'cpu_ms_per_frame') && j > 0 && c === 'NA') continue;
        const v = Number(c);
        if (!(Number.isFinite(v) && v > 0)) return `${file}:${i + 1}: '${c}' is not a positive number`;
      }
    }
  }
  return '';
}

async function main() {
  const args = parseArgs(process.argv.slice(2));
  fs.mkdirSync(args.out, { recursive: true });
  if (!args.image || !fs.existsSync(args.image)) die(`no panorama image '${args.image}'`);
  if (!fs.existsSync(CHROMIUM)) die(`${CHROMIUM} not found (apt-get install chromium)`);
  const chromiumVersion = execFileSync(CHROMIUM, ['--version']).toString().trim();
  const setup = { image: args.image, scene: args.scene, size: SIZE, vfov_deg: VFOV_DEG, hfov_deg: HFOV_DEG, yaw_deg_per_s: YAW_DEG_PER_S,
    window_s: args.window, runs: args.runs, quick: args.quick, chromium: chromiumVersion,
    pannellum: JSON.parse(fs.readFileSync(path.join(here, 'node_modules', 'pannellum', 'package.json'))).version,
    playwright_core: JSON.parse(fs.readFileSync(path.join(here, 'node_modules', 'playwright-core', 'package.json'))).version,
    cpus: os.cpus().length, loadavg_at_start: os.loadavg() };

  const server = await startServer(args.image);
  const port = server.address().port;
  const pann = [], pano = [], plain = [];
  let panoError = '';
  try {
    for (let i = 0; i < args.runs; i++) {
      console.log(`peer: run ${i + 1}/${args.runs}: Pannellum in Chromium ...`);
      pann.push(await measurePannellum(args, port, i));
      await sleep(1000);
      if (!panoError) {
        console.log(`peer: run ${i + 1}/${args.runs}: panolight ...`);
        try {
          const demo = await measurePanolight(args, i, false);
          pano.push(demo);
          if (!demo.stand_in) {
            await sleep(1000);
            console.log(`peer: run ${i + 1}/${args.runs}: panolight, plain view ...`);
            plain.push(await measurePanolight(args, i, true));
          }
        } catch (e) {
          panoError = e.message;
          console.error(`peer: panolight: ${panoError}`);
        }
      }
      await sleep(1000);
    }
  } finally {
    server.close();
  }
  writeResults(args, pann, pano, plain, panoError, setup);
  const bad = checkCsv(path.join(args.out, 'peer.csv'));
  if (bad) die(`CSV not well formed: ${bad}`);
  if (panoError) process.exit(1);
}

main().catch((e) => die(e.stack || String(e)));
