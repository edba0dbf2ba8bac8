// Tracking from detections (DESIGN.md §9), drawn over the trails: the step's detections and its
// tracks. steps[k].detections holds [target (-1: clutter), x, y, ...]: one point for a
// range-and-bearing detection, the polyline of a bearing's ray or a range's arc otherwise;
// steps[k].tracks holds [id, confirmed (0 or 1), the target GOSPA paired it with (-1: none), x, y,
// P_xx, P_xy, P_yy]; a robot's sixth field is the id of the track its team was planned for.
// replay_html.cpp puts this part in the page only for runs that tracked detections.
const DETECTION = '#56B4E9', CLUTTER = '#8c8c8c', UNPAIRED = '#666666', FALSE_TRACK = '#d62728';
let drawnDetections = 0, drawnTracks = 0;  // by the last frame, for the self-check

// `points` in pixels, [x, y, ...]: a dot, or a small grey × for clutter (a track's cross is a +);
// a ray or an arc as a thin line, dashed for clutter.
function detectionMark(ctx, points, clutter) {
  const colour = clutter ? CLUTTER : DETECTION;
  if (points.length === 2) {
    if (clutter) cross(ctx, points[0], points[1], 2.5, colour, 1.1, true);
    else dot(ctx, points[0], points[1], 2.2, colour);
    return;
  }
  ctx.beginPath();
  ctx.moveTo(points[0], points[1]);
  for (let n = 2; n + 1 < points.length; n += 2) ctx.lineTo(points[n], points[n + 1]);
  ctx.strokeStyle = colour; ctx.lineWidth = 0.8; ctx.setLineDash(clutter ? [2, 2] : []); ctx.stroke(); ctx.setLineDash([]);
}

function drawDetections(ctx, s) {
  drawnDetections = 0;
  for (const d of s.detections || []) {
    const points = [];
    for (let n = 1; n + 1 < d.length; n += 2) if (finite(d[n], d[n + 1])) points.push(X(d[n]), Y(d[n + 1]));
    if (points.length === 0) continue;
    detectionMark(ctx, points, d[0] < 0);
    ++drawnDetections;
  }
}

// A track at pixel (x, y) with covariance [pxx pxy; pxy pyy] (m²): its 95% ellipse and a cross,
// orange once GOSPA pairs it with a target ('paired'), grey and dashed while 'tentative', grey in
// a red ring when confirmed with no target ('false'); confirmed tracks carry their id.
function trackMark(ctx, x, y, pxx, pxy, pyy, look, id) {
  const colour = look === 'paired' ? COLOUR.estimate : UNPAIRED;
  // The axes as ellipse() finds them; that one draws only the orange solid ellipse.
  const mid = (pxx + pyy) / 2, radius = Math.hypot((pxx - pyy) / 2, pxy);
  const major = Math.sqrt(CHI2_95 * Math.max(mid + radius, 0)) * scale;
  const minor = Math.sqrt(CHI2_95 * Math.max(mid - radius, 0)) * scale;
  if (Number.isFinite(major) && major <= 1e5) {
    ctx.beginPath();
    ctx.ellipse(x, y, major, Math.max(minor, 0.5), -0.5 * Math.atan2(2 * pxy, pxx - pyy), 0, 2 * Math.PI);
    ctx.fillStyle = look === 'paired' ? 'rgba(213, 94, 0, 0.08)' : 'rgba(102, 102, 102, 0.08)'; ctx.fill();
    ctx.strokeStyle = colour; ctx.lineWidth = 1.2; ctx.setLineDash(look === 'tentative' ? [4, 3] : []); ctx.stroke();
    ctx.setLineDash([]);
  }
  cross(ctx, x, y, look === 'tentative' ? 3.5 : 5, colour, look === 'tentative' ? 1.2 : 2, false);
  if (look === 'false') {
    ctx.beginPath(); ctx.arc(x, y, 8, 0, 2 * Math.PI);
    ctx.strokeStyle = FALSE_TRACK; ctx.lineWidth = 1.5; ctx.stroke();
  }
  // A false track is often a second one on a target's: its id goes below, the other's above.
  if (look !== 'tentative') {
    const below = look === 'false', ty = below ? y + 5 : y - 4;
    ctx.font = FONT; ctx.textAlign = 'left'; ctx.textBaseline = below ? 'top' : 'bottom';
    ctx.strokeStyle = '#ffffff'; ctx.lineWidth = 3; ctx.strokeText(String(id), x + 7, ty);
    ctx.fillStyle = below ? FALSE_TRACK : colour; ctx.fillText(String(id), x + 7, ty);
  }
}

// The lines of the teams to the tracks they were planned for, then the tracks, tentative under
// confirmed.
function drawTracks(ctx, s) {
  drawnTracks = 0;
  const tracks = s.tracks || [];
  ctx.strokeStyle = COLOUR.team; ctx.lineWidth = 1.2; ctx.setLineDash([5, 3]); ctx.beginPath();
  for (const r of s.robots) {
    const t = r[5] >= 0 ? tracks.find(t => t[0] === r[5]) : undefined;
    if (t && finite(r[0], r[1], t[3], t[4])) { ctx.moveTo(X(r[0]), Y(r[1])); ctx.lineTo(X(t[3]), Y(t[4])); }
  }
  ctx.stroke(); ctx.setLineDash([]);
  for (const confirmed of [0, 1]) {
    for (const t of tracks) {
      if (t[1] !== confirmed || !finite(t[3], t[4], t[5], t[6], t[7])) continue;
      trackMark(ctx, X(t[3]), Y(t[4]), t[5], t[6], t[7], confirmed === 0 ? 'tentative' : t[2] >= 0 ? 'paired' : 'false', t[0]);
      ++drawnTracks;
    }
  }
}

function trackLegend(ctx, entry) {
  // Covariances whose ellipse is 11 by 5 pixels at this page's scale.
  const wide = Math.pow(11 / scale, 2) / CHI2_95, narrow = Math.pow(5 / scale, 2) / CHI2_95;
  entry((cx, cy) => trackMark(ctx, cx - 4, cy + 3, wide, 0, narrow, 'paired', 7), 'track, confirmed (id)');
  entry((cx, cy) => trackMark(ctx, cx, cy, wide, 0, narrow, 'tentative', 0), 'track, tentative');
  entry((cx, cy) => trackMark(ctx, cx - 4, cy - 3, wide, 0, narrow, 'false', 9), 'track, false (no target)');
  entry((cx, cy) => { detectionMark(ctx, [cx - 5, cy + 2], false); detectionMark(ctx, [cx + 4, cy - 2], false); },
        'detection, of a target');
  entry((cx, cy) => { detectionMark(ctx, [cx - 5, cy + 2], true); detectionMark(ctx, [cx + 4, cy - 2], true); },
        'detection, clutter');
}

// The self-check's part: the frame shown drew every detection and track of its step.
function checkTrackLayers(problems) {
  const s = steps[shown] || {};
  const detections = (s.detections || []).length, tracks = (s.tracks || []).length;
  body.dataset.detections = String(drawnDetections);
  body.dataset.tracks = String(drawnTracks);
  if (drawnDetections !== detections) problems.push('detections drawn: ' + drawnDetections + ' of ' + detections);
  if (drawnTracks !== tracks) problems.push('tracks drawn: ' + drawnTracks + ' of ' + tracks);
}

