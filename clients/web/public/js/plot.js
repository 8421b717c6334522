// A small time-series plot on a <canvas>: several series over a shared time axis, with axis
// ranges, ticks, a title and a legend. Enough for the run plots without a charting library.
// The canvas' data-points attribute counts the points drawn (the browser tests read it).
const COLORS = ['#2a6ebb', '#d9480f', '#2b8a3e', '#862e9c', '#868e96', '#e8590c'];

function niceTicks(lo, hi, n) {
  const span = hi - lo || 1;
  const step0 = span / n;
  const mag = 10 ** Math.floor(Math.log10(step0));
  const step = [1, 2, 2.5, 5, 10].map((m) => m * mag).find((s) => s >= step0);
  const ticks = [];
  for (let v = Math.ceil(lo / step) * step; v <= hi + 1e-9 * span; v += step) ticks.push(+v.toPrecision(12));
  return ticks;
}

// series: [{name, t: [...], y: [...], color?, dash?}]
export function plot(canvas, title, unit, series) {
  const ctx = canvas.getContext('2d');
  const W = canvas.width, H = canvas.height, L = 52, R = 10, T = 36, B = 26;
  ctx.clearRect(0, 0, W, H);
  let t0 = Infinity, t1 = -Infinity, y0 = Infinity, y1 = -Infinity, points = 0;
  for (const s of series) {
    for (let i = 0; i < s.t.length; ++i) {
      t0 = Math.min(t0, s.t[i]); t1 = Math.max(t1, s.t[i]);
      y0 = Math.min(y0, s.y[i]); y1 = Math.max(y1, s.y[i]);
    }
  }
  if (!isFinite(t0)) { t0 = 0; t1 = 1; y0 = -1; y1 = 1; }
  if (t1 === t0) t1 = t0 + 1;
  if (y1 - y0 < 1e-9) { y0 -= 0.5; y1 += 0.5; }
  const pad = 0.05 * (y1 - y0); y0 -= pad; y1 += pad;
  const X = (t) => L + (t - t0) / (t1 - t0) * (W - L - R);
  const Y = (y) => T + (y1 - y) / (y1 - y0) * (H - T - B);

  ctx.font = '11px sans-serif'; ctx.fillStyle = '#333'; ctx.strokeStyle = '#e5e5e5'; ctx.lineWidth = 1;
  ctx.textAlign = 'right'; ctx.textBaseline = 'middle';
  for (const v of niceTicks(y0, y1, 5)) {
    ctx.beginPath(); ctx.moveTo(L, Y(v)); ctx.lineTo(W - R, Y(v)); ctx.stroke();
    ctx.fillText(String(v), L - 4, Y(v));
  }
  ctx.textAlign = 'center'; ctx.textBaseline = 'top';
  for (const v of niceTicks(t0, t1, 6)) {
    ctx.beginPath(); ctx.moveTo(X(v), T); ctx.lineTo(X(v), H - B); ctx.stroke();
    ctx.fillText(String(v), X(v), H - B + 3);
  }
  ctx.textAlign = 'left'; ctx.textBaseline = 'top'; ctx.font = 'bold 12px sans-serif';
  ctx.fillText(`${title} (${unit}) over t (s)`, L, 4);
  ctx.font = '11px sans-serif';
  let lx = L;
  series.forEach((s, k) => {
    const color = s.color || COLORS[k % COLORS.length];
    ctx.strokeStyle = color; ctx.lineWidth = 1.5; ctx.setLineDash(s.dash || []);
    ctx.beginPath();
    for (let i = 0; i < s.t.length; ++i) {
      if (i === 0) ctx.moveTo(X(s.t[i]), Y(s.y[i])); else ctx.lineTo(X(s.t[i]), Y(s.y[i]));
    }
    ctx.stroke(); ctx.setLineDash([]);
    points += s.t.length;
    // The legend: one row under the title.
    ctx.fillStyle = color; ctx.fillRect(lx, 24, 12, 3);
    ctx.fillStyle = '#333'; ctx.fillText(s.name, lx + 15, 20);
    lx += ctx.measureText(s.name).width + 28;
  });
  canvas.dataset.points = String(points);
}
