// The part of the viewport that no panel covers, for framing the dancer: of the boxes whose
// edges are the viewport's and the panels' (less a gap), the one clear of every panel that holds
// the largest dancer, a box `aspect` times as wide as it is tall.
export function freeArea(width, height, panels, { aspect = 0.85, gap = 8 } = {}) {
  const xs = [0, width], ys = [0, height];
  for (const r of panels) {
    xs.push(r.left - gap, r.right + gap);
    ys.push(r.top - gap, r.bottom + gap);
  }
  const inside = (v, max) => v >= 0 && v <= max;
  const cx = [...new Set(xs.filter((v) => inside(v, width)))].sort((a, b) => a - b);
  const cy = [...new Set(ys.filter((v) => inside(v, height)))].sort((a, b) => a - b);
  const clear = (x0, y0, x1, y1) => panels.every((r) => r.right <= x0 || r.left >= x1 || r.bottom <= y0 || r.top >= y1);
  let best = { x: 0, y: 0, width, height }, bestScore = -1;
  for (let i = 0; i < cx.length; ++i) for (let j = i + 1; j < cx.length; ++j) {
    for (let k = 0; k < cy.length; ++k) for (let l = k + 1; l < cy.length; ++l) {
      const [x0, x1, y0, y1] = [cx[i], cx[j], cy[k], cy[l]];
      const score = Math.min((x1 - x0) / aspect, y1 - y0);
      // The bigger dancer wins; of equals, the roomier box.
      if (score > bestScore + 1e-9 || (Math.abs(score - bestScore) <= 1e-9 && (x1 - x0) * (y1 - y0) > best.width * best.height)) {
        if (!clear(x0, y0, x1, y1)) continue;
        bestScore = score;
        best = { x: x0, y: y0, width: x1 - x0, height: y1 - y0 };
      }
    }
  }
  return best;
}
