// The decentralized loop's radio (DESIGN.md §6), drawn under the trails: each step's links as thin
// grey lines, dashed red where a message over the link was lost. steps[k].links holds
// [robot a, robot b, dropped (0 or 1)]. replay_html.cpp puts this part in the page only for runs
// with a communication section.
const LINK = 'rgba(120, 120, 120, 0.5)', LINK_DROPPED = '#d62728';

function link(ctx, x0, y0, x1, y1, dropped) {
  ctx.beginPath(); ctx.moveTo(x0, y0); ctx.lineTo(x1, y1);
  ctx.strokeStyle = dropped ? LINK_DROPPED : LINK; ctx.lineWidth = dropped ? 1 : 0.8;
  ctx.setLineDash(dropped ? [3, 3] : []); ctx.stroke(); ctx.setLineDash([]);
}

function drawLinks(ctx, s) {
  for (const [a, b, dropped] of s.links || []) {
    const p = s.robots[a], q = s.robots[b];
    if (p && q && finite(p[0], p[1], q[0], q[1])) link(ctx, X(p[0]), Y(p[1]), X(q[0]), Y(q[1]), dropped === 1);
  }
}

