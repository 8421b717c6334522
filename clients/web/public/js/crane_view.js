// Linked top and side views of the crane: boom, cable and payload drawn from the joint angles,
// cable length and the two swing angles of a run's sample (the simulation runs on the server;
// this only draws its output). Geometry from the model: boom length and pivot offset.
const DEG = Math.PI / 180;

// Where the boom tip and payload are, in the slewing frame (radial, tangential, up) and world.
function pose(geometry, s) {
  const L = geometry.boom_length, r0 = geometry.pivot_offset || 0;
  const luff = s.luff * DEG, slew = s.slew * DEG;
  const th1 = s.swing_tangential * DEG, th2 = s.swing_radial * DEG;
  const tipR = r0 + L * Math.cos(luff), tipZ = L * Math.sin(luff);
  const cable = s.hoist;
  // Cable direction from the tip: tangential and radial deflections of a hanging cable.
  const dr = Math.sin(th2) * Math.cos(th1), dt = Math.sin(th1), dz = -Math.cos(th1) * Math.cos(th2);
  const loadR = tipR + cable * dr, loadT = cable * dt, loadZ = tipZ + cable * dz;
  const world = (r, t) => [r * Math.cos(slew) - t * Math.sin(slew), r * Math.sin(slew) + t * Math.cos(slew)];
  return { tipR, tipZ, loadR, loadT, loadZ, tipXY: world(tipR, 0), loadXY: world(loadR, loadT) };
}

function drawOne(ctx, p, scale, cx, cy, view, style) {
  ctx.strokeStyle = style.color; ctx.fillStyle = style.color; ctx.setLineDash(style.dash || []);
  ctx.lineWidth = 3;
  const P = view === 'top' ? (xy) => [cx + xy[0] * scale, cy - xy[1] * scale] : (rz) => [cx + rz[0] * scale, cy - rz[1] * scale];
  const base = P([0, 0]);
  const tip = view === 'top' ? P(p.tipXY) : P([p.tipR, p.tipZ]);
  const load = view === 'top' ? P(p.loadXY) : P([p.loadR, p.loadZ]);
  ctx.beginPath(); ctx.moveTo(...base); ctx.lineTo(...tip); ctx.stroke();
  ctx.lineWidth = 1; ctx.beginPath(); ctx.moveTo(...tip); ctx.lineTo(...load); ctx.stroke();
  ctx.setLineDash([]);
  ctx.beginPath(); ctx.arc(load[0], load[1], 6, 0, 2 * Math.PI); ctx.fill();
}

// samples: [{slew, luff, hoist, swing_tangential, swing_radial, color, dash}] drawn in order.
export function drawCrane(top, side, geometry, samples, target) {
  const reach = geometry.boom_length + (geometry.pivot_offset || 0) + 0.5;
  for (const [canvas, view] of [[top, 'top'], [side, 'side']]) {
    const ctx = canvas.getContext('2d');
    const W = canvas.width, H = canvas.height;
    ctx.clearRect(0, 0, W, H);
    const scale = view === 'top' ? Math.min(W, H) / (2.1 * reach) : Math.min(W / (1.1 * reach), H / (1.2 * reach));
    const cx = view === 'top' ? W / 2 : 20, cy = view === 'top' ? H / 2 : H - 20 - 0.25 * reach * scale;
    ctx.font = 'bold 12px sans-serif'; ctx.fillStyle = '#333';
    ctx.fillText(view === 'top' ? 'top view' : 'side view (boom plane)', 6, 14);
    ctx.strokeStyle = '#bbb'; ctx.lineWidth = 1;
    ctx.beginPath(); ctx.moveTo(0, cy); ctx.lineTo(W, cy); ctx.stroke();
    if (target) {
      const p = pose(geometry, { ...target, swing_tangential: 0, swing_radial: 0 });
      const at = view === 'top' ? [cx + p.loadXY[0] * scale, cy - p.loadXY[1] * scale] : [cx + p.loadR * scale, cy - p.loadZ * scale];
      ctx.strokeStyle = '#2b8a3e'; ctx.beginPath(); ctx.arc(at[0], at[1], 10, 0, 2 * Math.PI); ctx.stroke();
    }
    for (const s of samples) drawOne(ctx, pose(geometry, s), scale, cx, cy, view, s);
  }
}

// The sample of a run (JSON columns) at index i as an object.
export function sampleAt(run, i) {
  return {
    t: run.t[i], slew: run.slew[i], luff: run.luff[i], hoist: run.hoist[i],
    swing_tangential: run.swing_tangential[i], swing_radial: run.swing_radial[i],
  };
}
