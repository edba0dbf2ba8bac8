'use strict';
(function () {
const body = document.body;
const selfcheck = location.hash === '#selfcheck';
const data = JSON.parse(document.getElementById('replay-data').textContent);
const steps = data.steps;
const last = Math.max(steps.length - 1, 0);
const dt = data.dt > 0 ? data.dt : 1;
const trailSteps = Math.max(0, Math.round(data.trail_seconds / dt));
// Okabe-Ito, as in the SVG figures; robots by status in the order of data.statuses.
const COLOUR = {assigned: '#0072B2', idle: '#E69F00', failed: '#999999', truth: '#000000',
                estimate: '#D55E00', team: '#009E73', grid: '#e6e6e6', axis: '#333333', background: '#ffffff'};
const STATUS_COLOUR = [COLOUR.assigned, COLOUR.idle, COLOUR.failed];
const CHI2_95 = data.ellipse_chi_square;  // the library's chi_square_95_2dof: the ellipses hold 95%
const FONT = '12px "DejaVu Sans", Arial, Helvetica, sans-serif';

// ---- drawing helpers ----------------------------------------------------------------------

// Backing store at device resolution, drawing in CSS pixels: crisp on high-DPI screens.
function setup(canvas, width, height) {
  const ratio = window.devicePixelRatio || 1;
  canvas.width = Math.round(width * ratio);
  canvas.height = Math.round(height * ratio);
  canvas.style.width = width + 'px';
  canvas.style.height = height + 'px';
  const ctx = canvas.getContext('2d');
  ctx.setTransform(ratio, 0, 0, ratio, 0, 0);
  return ctx;
}

// 1-2-5 tick step giving at most maxIntervals intervals over `span`, and the ticks in [lo, hi].
function niceTicks(lo, hi, maxIntervals) {
  const n = Math.max(1, maxIntervals), span = hi - lo > 0 ? hi - lo : 1;
  let step = 1;
  search: for (let base = Math.pow(10, Math.floor(Math.log10(span / n))); ; base *= 10) {
    for (const m of [1, 2, 5]) { step = m * base; if (span / step <= n + 1e-9) break search; }
  }
  const decimals = Math.max(0, -Math.floor(Math.log10(step) + 1e-9));
  const values = [];
  for (let k = Math.ceil(lo / step - 1e-9); k * step <= hi + 1e-9 * step; ++k) values.push(k * step);
  return {step, values, label: v => (Math.abs(v) < 1e-12 ? 0 : v).toFixed(decimals)};
}

// Four significant digits without exponent clutter for ordinary magnitudes.
function num(v) { return v === null || !Number.isFinite(v) ? '–' : String(Number(v.toPrecision(4))); }

function triangle(ctx, x, y, theta, fill) {
  // Screen y points down, so a world heading theta is the screen angle -theta.
  const c = Math.cos(-theta), s = Math.sin(-theta);
  const at = (a, b) => [x + a * c - b * s, y + a * s + b * c];
  ctx.beginPath();
  ctx.moveTo(...at(9, 0)); ctx.lineTo(...at(-5.5, 5.5)); ctx.lineTo(...at(-5.5, -5.5)); ctx.closePath();
  ctx.fillStyle = fill; ctx.fill();
  ctx.strokeStyle = '#222222'; ctx.lineWidth = 0.8; ctx.setLineDash([]); ctx.stroke();
}

function cross(ctx, x, y, size, colour, width, diagonal) {
  ctx.beginPath();
  if (diagonal) { ctx.moveTo(x - size, y - size); ctx.lineTo(x + size, y + size); ctx.moveTo(x - size, y + size); ctx.lineTo(x + size, y - size); }
  else { ctx.moveTo(x - size, y); ctx.lineTo(x + size, y); ctx.moveTo(x, y - size); ctx.lineTo(x, y + size); }
  ctx.strokeStyle = colour; ctx.lineWidth = width; ctx.setLineDash([]); ctx.stroke();
}

function dot(ctx, x, y, r, colour) {
  ctx.beginPath(); ctx.arc(x, y, r, 0, 2 * Math.PI); ctx.fillStyle = colour; ctx.fill();
}

// 95% confidence ellipse of a 2x2 covariance [pxx pxy; pxy pyy], in pixels at `scale` px/m.
function ellipse(ctx, x, y, pxx, pxy, pyy, scale) {
  const mid = (pxx + pyy) / 2, radius = Math.hypot((pxx - pyy) / 2, pxy);
  const major = Math.sqrt(CHI2_95 * Math.max(mid + radius, 0)) * scale;
  const minor = Math.sqrt(CHI2_95 * Math.max(mid - radius, 0)) * scale;
  if (!Number.isFinite(major) || major > 1e5) return;
  ctx.beginPath();
  ctx.ellipse(x, y, major, Math.max(minor, 0.5), -0.5 * Math.atan2(2 * pxy, pxx - pyy), 0, 2 * Math.PI);
  ctx.fillStyle = 'rgba(213, 94, 0, 0.08)'; ctx.fill();
  ctx.strokeStyle = COLOUR.estimate; ctx.lineWidth = 1.2; ctx.setLineDash([]); ctx.stroke();
}

const finite = (...values) => values.every(v => typeof v === 'number' && Number.isFinite(v));

// ---- the top view ---------------------------------------------------------------------------

// The view covers the world and everything that really moved (estimates may stray, they are clipped).
let xmin = 0, xmax = data.world[0], ymin = 0, ymax = data.world[1];
for (const s of steps) {
  for (const p of s.robots.concat(s.targets)) {
    if (!finite(p[0], p[1])) continue;
    xmin = Math.min(xmin, p[0]); xmax = Math.max(xmax, p[0]); ymin = Math.min(ymin, p[1]); ymax = Math.max(ymax, p[1]);
  }
}
const pad = 0.03 * Math.max(xmax - xmin, ymax - ymin, 1);
xmin -= pad; xmax += pad; ymin -= pad; ymax += pad;
const scale = Math.min(560 / (xmax - xmin), 560 / (ymax - ymin));  // px per metre, equal on both axes
const plotW = (xmax - xmin) * scale, plotH = (ymax - ymin) * scale;
const M = {left: 58, top: 14, bottom: 46, gap: 18, legend: 200};
const worldW = Math.ceil(M.left + plotW + M.gap + M.legend), worldH = Math.ceil(M.top + plotH + M.bottom);
const worldCanvas = document.getElementById('world');
const wctx = setup(worldCanvas, worldW, worldH);
document.getElementById('figure').style.maxWidth = worldW + 'px';
const X = x => M.left + (x - xmin) * scale, Y = y => M.top + plotH - (y - ymin) * scale;
const xTicks = niceTicks(xmin, xmax, Math.floor(plotW / 60)), yTicks = niceTicks(ymin, ymax, Math.floor(plotH / 50));

// Ticks of length `tick` and their labels along the bottom and the left of a plot box.
function labelAxes(ctx, box, xt, yt, X, Y, tick) {
  const bottom = box.top + box.h;
  ctx.fillStyle = '#222222'; ctx.font = FONT; ctx.beginPath();
  ctx.textAlign = 'center'; ctx.textBaseline = 'top';
  for (const v of xt.values) { ctx.moveTo(X(v), bottom); ctx.lineTo(X(v), bottom + tick); ctx.fillText(xt.label(v), X(v), bottom + tick + 3); }
  ctx.textAlign = 'right'; ctx.textBaseline = 'middle';
  for (const v of yt.values) { ctx.moveTo(box.left, Y(v)); ctx.lineTo(box.left - tick, Y(v)); ctx.fillText(yt.label(v), box.left - tick - 3, Y(v)); }
  ctx.stroke();
}

// The axis titles: centred on the baseline `xTitleY`, and rotated at `yTitleX` beside the box.
function titleAxes(ctx, box, xTitle, yTitle, xTitleY, yTitleX) {
  ctx.textAlign = 'center'; ctx.textBaseline = 'alphabetic';
  ctx.fillText(xTitle, box.left + box.w / 2, xTitleY);
  ctx.save(); ctx.translate(yTitleX, box.top + box.h / 2); ctx.rotate(-Math.PI / 2); ctx.fillText(yTitle, 0, 0); ctx.restore();
}

function drawAxes(ctx) {
  ctx.fillStyle = COLOUR.background; ctx.fillRect(0, 0, worldW, worldH);
  ctx.lineWidth = 1; ctx.setLineDash([]);
  ctx.strokeStyle = COLOUR.grid; ctx.beginPath();
  for (const v of xTicks.values) { ctx.moveTo(X(v), M.top); ctx.lineTo(X(v), M.top + plotH); }
  for (const v of yTicks.values) { ctx.moveTo(M.left, Y(v)); ctx.lineTo(M.left + plotW, Y(v)); }
  ctx.stroke();
  // The world boundary, dashed: things may leave it.
  ctx.strokeStyle = '#8c8c8c'; ctx.setLineDash([5, 4]);
  ctx.strokeRect(X(0), Y(data.world[1]), data.world[0] * scale, data.world[1] * scale);
  ctx.setLineDash([]); ctx.strokeStyle = COLOUR.axis;
  ctx.strokeRect(M.left, M.top, plotW, plotH);
  labelAxes(ctx, {left: M.left, top: M.top, w: plotW, h: plotH}, xTicks, yTicks, X, Y, 5);
  titleAxes(ctx, {left: M.left, top: M.top, w: plotW, h: plotH}, 'x (m)', 'y (m)', worldH - 8, 16);
}

function drawLegend(ctx) {
  const x = M.left + plotW + M.gap, row = 22;
  let y = M.top + 10;
  const entry = (draw, text) => {
    draw(x + 14, y);
    ctx.fillStyle = '#222222'; ctx.font = FONT; ctx.textAlign = 'left'; ctx.textBaseline = 'middle';
    ctx.fillText(text, x + 34, y);
    y += row;
  };
  const line = (colour, dash, width) => (cx, cy) => {
    ctx.beginPath(); ctx.moveTo(cx - 12, cy); ctx.lineTo(cx + 12, cy);
    ctx.strokeStyle = colour; ctx.lineWidth = width; ctx.setLineDash(dash); ctx.stroke(); ctx.setLineDash([]);
  };
  entry((cx, cy) => triangle(ctx, cx, cy, 0, COLOUR.assigned), 'robot, in a team');
  entry((cx, cy) => triangle(ctx, cx, cy, 0, COLOUR.idle), 'robot, idle');
  entry((cx, cy) => { triangle(ctx, cx, cy, 0, COLOUR.failed); cross(ctx, cx, cy, 5, '#222222', 1.5, true); }, 'robot, failed');
  entry(line(COLOUR.team, [5, 3], 1.2), 'team member \u2192 estimate');
  entry((cx, cy) => dot(ctx, cx, cy, 3.5, COLOUR.truth), 'target, true');
  entry((cx, cy) => cross(ctx, cx, cy, 5, COLOUR.estimate, 2, false), 'target, estimate');
  entry((cx, cy) => { ctx.beginPath(); ctx.ellipse(cx, cy, 11, 6, 0.3, 0, 2 * Math.PI); ctx.fillStyle = 'rgba(213, 94, 0, 0.08)'; ctx.fill();
                      ctx.strokeStyle = COLOUR.estimate; ctx.lineWidth = 1.2; ctx.stroke(); }, '95% covariance');
{{regions_legend}}{{links_legend}}{{tracks_legend}}{{search_legend}}  if (trailSteps > 0) {
    entry(line('rgba(0, 114, 178, 0.45)', [], 1.5), 'robot trail (' + num(data.trail_seconds) + ' s)');
    entry(line('rgba(0, 0, 0, 0.4)', [], 1.5), 'target trail');
  }
}

function trail(ctx, k, pick, colour) {
  ctx.strokeStyle = colour; ctx.lineWidth = 1.5; ctx.setLineDash([]);
  const count = steps[k][pick].length;
  for (let i = 0; i < count; ++i) {
    ctx.beginPath();
    let pen = false;
    for (let j = Math.max(0, k - trailSteps); j <= k; ++j) {
      const p = steps[j][pick][i];
      if (!p || !finite(p[0], p[1])) { pen = false; continue; }
      if (pen) ctx.lineTo(X(p[0]), Y(p[1])); else ctx.moveTo(X(p[0]), Y(p[1]));
      pen = true;
    }
    ctx.stroke();
  }
}

{{regions}}{{links}}{{tracks}}{{search}}function drawWorld(k) {
  const ctx = wctx;
  drawAxes(ctx);
  drawLegend(ctx);
  const s = steps[k];
  if (!s) return;
  ctx.save();
  ctx.beginPath(); ctx.rect(M.left, M.top, plotW, plotH); ctx.clip();
{{search_draw}}{{regions_draw}}{{links_draw}}  if (trailSteps > 0) {
    trail(ctx, k, 'targets', 'rgba(0, 0, 0, 0.4)');
    trail(ctx, k, 'robots', 'rgba(0, 114, 178, 0.45)');
  }
{{tracks_draw}}  for (const g of s.targets) if (finite(g[2], g[3], g[4], g[5], g[6])) ellipse(ctx, X(g[2]), Y(g[3]), g[4], g[5], g[6], scale);
  ctx.strokeStyle = COLOUR.team; ctx.lineWidth = 1.2; ctx.setLineDash([5, 3]); ctx.beginPath();
  for (const r of s.robots) {
    const g = r[4] >= 0 ? s.targets[r[4]] : undefined;
    if (g && finite(r[0], r[1], g[2], g[3])) { ctx.moveTo(X(r[0]), Y(r[1])); ctx.lineTo(X(g[2]), Y(g[3])); }
  }
  ctx.stroke(); ctx.setLineDash([]);
  for (const g of s.targets) if (finite(g[0], g[1])) dot(ctx, X(g[0]), Y(g[1]), 3.5, COLOUR.truth);
  for (const g of s.targets) if (finite(g[2], g[3])) cross(ctx, X(g[2]), Y(g[3]), 5, COLOUR.estimate, 2, false);
  for (const r of s.robots) {
    if (!finite(r[0], r[1])) continue;
    triangle(ctx, X(r[0]), Y(r[1]), finite(r[2]) ? r[2] : 0, STATUS_COLOUR[r[3]] || COLOUR.idle);
    if (r[3] === 2) cross(ctx, X(r[0]), Y(r[1]), 5, '#222222', 1.5, true);
  }
  ctx.restore();
}

// ---- the charts -----------------------------------------------------------------------------

const chartW = Math.max(300, Math.floor((worldW - 16) / 2)), chartH = 220;
const times = steps.map(s => s.t);

function makeChart(id, values, title, yLabel) {
  const ctx = setup(document.getElementById(id), chartW, chartH);
  const m = {left: 64, right: 16, top: 26, bottom: 42};
  const w = chartW - m.left - m.right, h = chartH - m.top - m.bottom;
  const tmax = times.length && times[times.length - 1] > 0 ? times[times.length - 1] : 1;
  const vmax = values.reduce((a, v) => (finite(v) ? Math.max(a, v) : a), 0) || 1;
  const yStep = niceTicks(0, vmax, 4).step, ymax = Math.ceil(vmax / yStep - 1e-9) * yStep;
  const xt = niceTicks(0, tmax, Math.floor(w / 55)), yt = niceTicks(0, ymax, 4);
  const cx = t => m.left + t / tmax * w, cy = v => m.top + h - v / ymax * h;
  return function draw(k) {
    ctx.fillStyle = COLOUR.background; ctx.fillRect(0, 0, chartW, chartH);
    ctx.lineWidth = 1; ctx.setLineDash([]); ctx.strokeStyle = COLOUR.grid; ctx.beginPath();
    for (const v of xt.values) { ctx.moveTo(cx(v), m.top); ctx.lineTo(cx(v), m.top + h); }
    for (const v of yt.values) { ctx.moveTo(m.left, cy(v)); ctx.lineTo(m.left + w, cy(v)); }
    ctx.stroke();
    ctx.strokeStyle = COLOUR.axis; ctx.strokeRect(m.left, m.top, w, h);
    labelAxes(ctx, {left: m.left, top: m.top, w, h}, xt, yt, cx, cy, 4);
    titleAxes(ctx, {left: m.left, top: m.top, w, h}, 'time (s)', yLabel, chartH - 6, 14);
    ctx.font = 'bold ' + FONT; ctx.textAlign = 'left'; ctx.fillText(title, m.left, 17);
    // The whole run, then the cursor at the shown step.
    ctx.strokeStyle = COLOUR.assigned; ctx.lineWidth = 1.8; ctx.beginPath();
    let pen = false;
    values.forEach((v, i) => {
      if (!finite(v, times[i])) { pen = false; return; }
      if (pen) ctx.lineTo(cx(times[i]), cy(v)); else ctx.moveTo(cx(times[i]), cy(v));
      pen = true;
    });
    ctx.stroke();
    if (k < times.length) {
      ctx.strokeStyle = COLOUR.estimate; ctx.lineWidth = 1.2; ctx.beginPath();
      ctx.moveTo(cx(times[k]), m.top); ctx.lineTo(cx(times[k]), m.top + h); ctx.stroke();
      if (finite(values[k])) {
        dot(ctx, cx(times[k]), cy(values[k]), 3.5, COLOUR.estimate);
        ctx.font = FONT; ctx.fillStyle = COLOUR.estimate; ctx.textAlign = 'right';
        ctx.fillText(num(values[k]), m.left + w - 4, 17);
      }
    }
  };
}

const drawTrace = makeChart('trace-chart', data.trace, 'Mean covariance trace', 'mean tr(P) (m\u00B2)');
const drawError = makeChart('error-chart', data.error, 'Mean estimation error', 'err_T (m)');

// ---- playback -------------------------------------------------------------------------------

const playButton = document.getElementById('play'), slider = document.getElementById('slider');
const speedSelect = document.getElementById('speed'), readout = document.getElementById('readout');
slider.max = String(last);
let shown = -1, position = 0, playing = false, generation = 0;

function show(k) {
  k = Math.min(Math.max(Math.floor(k), 0), last);
  shown = k;
  slider.value = String(k);
  drawWorld(k);
  drawTrace(k);
  drawError(k);
  const s = steps[k];
  if (!s) { readout.textContent = 'no steps recorded'; return; }
  const count = [0, 0, 0], covered = new Set();
  for (const r of s.robots) { count[r[3]] = (count[r[3]] || 0) + 1; if (r[4] >= 0) covered.add(r[4]); }
  readout.textContent = 'step ' + k + ' / ' + last + '  \u00B7  t = ' + s.t.toFixed(2) + ' s  \u00B7  planned value ' +
      num(s.value) + ' (' + num(1000 * s.seconds) + ' ms)  \u00B7  robots: ' + count[0] + ' in teams, ' + count[1] +
      ' idle, ' + count[2] + ' failed  \u00B7  targets uncovered: ' + (s.targets.length - covered.size);
}

// requestAnimationFrame does not fire under headless Chromium's virtual time, so the self-check
// drives the same loop with timers.
const nextFrame = selfcheck ? f => setTimeout(() => f(performance.now()), 16) : f => requestAnimationFrame(f);

function setPlaying(on) {
  if (on === playing) return;
  playing = on;
  playButton.textContent = on ? 'Pause' : 'Play';
  if (!on) return;
  if (position >= last) { position = 0; show(0); }
  const mine = ++generation;  // a loop left over from an earlier play stops itself
  let before = null;
  nextFrame(function frame(now) {
    if (!playing || mine !== generation) return;
    // `speed` simulated seconds per wall-clock second.
    if (before !== null) position = Math.min(last, position + (now - before) / 1000 * Number(speedSelect.value) / dt);
    before = now;
    if (Math.floor(position) !== shown) show(position);
    if (position >= last) setPlaying(false); else nextFrame(frame);
  });
}

playButton.addEventListener('click', () => setPlaying(!playing));
slider.addEventListener('input', () => { position = Number(slider.value); show(position); });
document.addEventListener('keydown', event => {
  if (event.target instanceof HTMLInputElement || event.target instanceof HTMLSelectElement) return;
  if (event.key === ' ') { event.preventDefault(); setPlaying(!playing); }
  else if (event.key === 'ArrowRight' || event.key === 'ArrowLeft') {
    setPlaying(false);
    position = Math.min(Math.max(shown + (event.key === 'ArrowRight' ? 1 : -1), 0), last);
    show(position);
  }
});
// "#step=N" opens the page at step N, e.g. for a linked or screenshotted moment of the run.
const linked = /^#step=(\d+)$/.exec(location.hash);
position = linked ? Math.min(Number(linked[1]), last) : 0;
show(position);

// ---- self-check (#selfcheck) ----------------------------------------------------------------

if (selfcheck) {
  const report = outcome => { if (!String(body.dataset.selfcheck || '').startsWith('error')) body.dataset.selfcheck = outcome; };
  report('running');
  const start = shown;
  playButton.click();
  let polls = 0;
  const poll = () => {
    if (last > 0 && shown === start && ++polls < 200) { setTimeout(poll, 25); return; }
    setPlaying(false);
    const pixels = wctx.getImageData(0, 0, worldCanvas.width, worldCanvas.height).data;
    let drawn = 0;  // pixels that differ from the white background
    for (let i = 0; i < pixels.length; i += 4) if (pixels[i] !== 255 || pixels[i + 1] !== 255 || pixels[i + 2] !== 255) ++drawn;
    const problems = [];
    if (last > 0 && shown === start) problems.push('step did not advance');
    if (drawn <= 500) problems.push('canvas blank (' + drawn + ' drawn pixels)');
{{tracks_check}}    body.dataset.step = String(shown);
    report(problems.length ? 'fail: ' + problems.join('; ') : 'ok');
  };
  setTimeout(poll, 25);
}
})();
