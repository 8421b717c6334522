// Maneuver explorer: the task through POST /v1/maneuvers with live job progress, then the
// maneuver's run (POST /v1/simulate) animated and plotted, its key figures and a CSV download.
import { ApiError, maneuver, maneuverRun } from './api.js';
import { drawCrane, sampleAt } from './crane_view.js';
import { plot } from './plot.js';
import { clearErrors, readTask, showError } from './task_form.js';

const $ = (id) => document.getElementById(id);

// Measured joint rates as the run's difference quotients (display only).
function rate(t, y) {
  return y.map((_, i) => {
    const a = Math.max(0, i - 1), b = Math.min(y.length - 1, i + 1);
    return b > a ? (y[b] - y[a]) / (t[b] - t[a]) : 0;
  });
}

function figure(list, key, label, value, unit, digits) {
  const dt = document.createElement('dt');
  dt.textContent = label;
  const dd = document.createElement('dd');
  dd.dataset.figure = key;
  dd.dataset.value = value === null || value === undefined ? '' : String(value);
  dd.textContent = typeof value === 'number' ? `${value.toFixed(digits)} ${unit}` : 'not within the window';
  list.append(dt, dd);
}

function showFigures(m) {
  const list = $('ex-figures');
  list.replaceChildren();
  const r = m.result;
  const metrics = (r.metrics && (r.metrics.servo || r.metrics.model)) || {};
  const residual = Math.max(metrics.residual_fraction_tangential_pct ?? NaN, metrics.residual_fraction_radial_pct ?? NaN);
  figure(list, 'duration_s', 'Duration', r.duration_s ?? r.duration, 's', 3);
  figure(list, 'residual_pct', 'Residual swing', Number.isFinite(residual) ? residual : null, '% of peak', 3);
  figure(list, 'settle_time_s', 'Settle time', metrics.settle_time_s, 's', 3);
  figure(list, 'solver', 'Solver', null, '', 0);
  list.lastChild.textContent = m.solver_version;
  list.lastChild.dataset.value = m.solver_version;
}

function showPlots(run) {
  const t = run.t;
  plot($('ex-plot-rates'), 'Joint rates', 'deg/s', [
    { name: 'slew cmd', t, y: run.cmd_slew_rate, dash: [4, 3] },
    { name: 'slew', t, y: rate(t, run.slew) },
    { name: 'luff cmd', t, y: run.cmd_luff_rate, dash: [4, 3] },
    { name: 'luff', t, y: rate(t, run.luff) },
  ]);
  plot($('ex-plot-joints'), 'Joint angles', 'deg', [
    { name: 'slew', t, y: run.slew }, { name: 'luff', t, y: run.luff },
  ]);
  plot($('ex-plot-swing'), 'Swing', 'deg', [
    { name: 'tangential', t, y: run.swing_tangential }, { name: 'radial', t, y: run.swing_radial },
  ]);
}

export function setupExplorer(form, geometryOf) {
  let run = null, request = null, frame = 0, playing = false, t0 = 0;

  const draw = (i) => {
    const s = sampleAt(run, i);
    drawCrane($('ex-top'), $('ex-side'), geometryOf(request.model), [{ ...s, color: '#2a6ebb' }], request.end);
    $('ex-time').textContent = `t = ${s.t.toFixed(2)} s`;
    $('ex-top').dataset.t = String(s.t);
  };
  const tick = (now) => {
    if (!playing) return;
    const t = (now - t0) / 1000;
    let i = run.t.findIndex((x) => x >= t);
    if (i < 0) { i = run.t.length - 1; playing = false; $('ex-play').textContent = 'Play'; }
    draw(i);
    if (playing) frame = requestAnimationFrame(tick);
  };
  $('ex-play').addEventListener('click', () => {
    playing = !playing;
    $('ex-play').textContent = playing ? 'Pause' : 'Play';
    if (playing) { t0 = performance.now(); frame = requestAnimationFrame(tick); } else cancelAnimationFrame(frame);
  });

  form.addEventListener('submit', async (ev) => {
    ev.preventDefault();
    clearErrors(form);
    request = readTask(form);
    const progress = $('progress');
    progress.hidden = false; progress.value = 0;
    $('job-state').textContent = 'submitting…';
    try {
      const m = await maneuver(request, (job) => {
        progress.value = job.progress || 0;
        $('job-state').textContent = `job ${job.id}: ${job.state} ${Math.round(100 * (job.progress || 0))} %`;
      });
      $('job-state').textContent = 'done';
      progress.value = 1;
      run = await maneuverRun(m);
      showFigures(m);
      showPlots(run);
      draw(0);
      $('ex-play').disabled = false;
      const csv = await maneuverRun(m, 'csv');
      const link = $('ex-csv');
      link.href = URL.createObjectURL(new Blob([csv], { type: 'text/csv' }));
      link.hidden = false;
      document.body.dataset.maneuverKey = m.key;
    } catch (e) {
      progress.hidden = true;
      $('job-state').textContent = '';
      if (e instanceof ApiError) showError(form, e); else throw e;
    }
  });
}
