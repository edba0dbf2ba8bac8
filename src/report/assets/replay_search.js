// The search map (DESIGN.md §10), a faint heat layer under everything else: each step's
// s.search[c] is cell c's mass in hundredths of the step's heaviest cell (row-major from the
// origin), data.search = {cell, columns, rows}. replay_html.cpp puts this part in the page only
// for a run with a search map.
function drawSearch(ctx, s) {
  if (!s.search) return;
  const {cell, columns} = data.search;
  ctx.fillStyle = 'rgb(230, 85, 13)';
  s.search.forEach((share, c) => {
    if (share < 2) return;
    const x0 = (c % columns) * cell, y0 = Math.floor(c / columns) * cell;
    const x1 = Math.min(x0 + cell, data.world[0]), y1 = Math.min(y0 + cell, data.world[1]);
    ctx.globalAlpha = 0.35 * share / 100;
    ctx.fillRect(X(x0), Y(y1), (x1 - x0) * scale, (y1 - y0) * scale);
  });
  ctx.globalAlpha = 1;
}

