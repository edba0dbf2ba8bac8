// Sensing regions (DESIGN.md §7), drawn faintly under everything else: a disc, or a wedge about
// the heading for a field of view, reaching past the view's edges when the range is unlimited.
// data.sensing[i] is robot i's [max_range (null: unlimited), fov]. replay_html.cpp puts this
// part in the page only when some robot has a limit.
const REGION_FILL = 'rgba(0, 114, 178, 0.06)', REGION_EDGE = 'rgba(0, 114, 178, 0.3)';
const unlimitedReach = Math.hypot(xmax - xmin, ymax - ymin);  // metres

function region(ctx, x, y, theta, reach, fov) {
  ctx.beginPath();
  if (fov >= 2 * Math.PI) ctx.arc(x, y, reach, 0, 2 * Math.PI);
  // Screen angles turn clockwise: the wedge about the world heading theta spans -theta ± fov / 2.
  else { ctx.moveTo(x, y); ctx.arc(x, y, reach, -theta - fov / 2, -theta + fov / 2); ctx.closePath(); }
  ctx.fillStyle = REGION_FILL; ctx.fill();
  ctx.strokeStyle = REGION_EDGE; ctx.lineWidth = 0.8; ctx.setLineDash([]); ctx.stroke();
}

// A failed robot senses nothing; a robot without limits would only tint the whole view.
function drawRegions(ctx, s) {
  s.robots.forEach((r, i) => {
    const limits = data.sensing[i];
    if (!limits || (limits[0] === null && limits[1] >= 2 * Math.PI) || r[3] === 2 || !finite(r[0], r[1], r[2])) return;
    const reach = (limits[0] === null ? unlimitedReach : limits[0]) * scale;
    region(ctx, X(r[0]), Y(r[1]), r[2], reach, limits[1]);
  });
}

