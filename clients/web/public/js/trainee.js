// Trainee mode: the trainee drives a live session (POST /v1/sessions/{id}/advance every tick)
// with the keyboard or a gamepad; the optimal maneuver for the same task plays as a grey ghost
// at the same time; at the end the score against it, with both swings plotted.
import { ApiError, call, maneuver, maneuverRun, sleep } from './api.js';
import { drawCrane, sampleAt } from './crane_view.js';
import { plot } from './plot.js';
import { clearErrors, readTask, showError } from './task_form.js';

const $ = (id) => document.getElementById(id);
const TICK_S = 0.04;  // one advance per 40 ms of wall time: 25 Hz, 4 samples at 100 Hz
// Full-stick rates: deg/s, deg/s, m/s.
const MAX_RATE = { slew: 10, luff: 6, hoist: 0.1 };
const KEYS = {
  ArrowLeft: ['slew', 1], ArrowRight: ['slew', -1], ArrowUp: ['luff', 1], ArrowDown: ['luff', -1],
  KeyW: ['hoist', -1], KeyS: ['hoist', 1],
};
const COLUMNS = ['t', 'slew', 'luff', 'hoist', 'swing_tangential', 'swing_radial'];

function sticks(pressed) {
  const r = { slew: 0, luff: 0, hoist: 0 };
  for (const code of pressed) { const [axis, sign] = KEYS[code]; r[axis] += sign; }
  const pad = [...(navigator.getGamepads ? navigator.getGamepads() : [])].find((g) => g);
  $('gamepad').textContent = pad ? pad.id : 'no gamepad';
  if (pad) {
    const dead = (v) => (Math.abs(v) < 0.1 ? 0 : v);
    r.slew += -dead(pad.axes[0] || 0); r.luff += -dead(pad.axes[1] || 0); r.hoist += dead(pad.axes[3] || 0);
  }
  const clamp = (v) => Math.max(-1, Math.min(1, v));
  return { slew_rate: clamp(r.slew) * MAX_RATE.slew, luff_rate: clamp(r.luff) * MAX_RATE.luff,
    hoist_rate: clamp(r.hoist) * MAX_RATE.hoist };
}

function scoreTable(score) {
  const rows = [
    ['Settle time (s)', (f) => f.settle_time_s],
    ['Commands end (s)', (f) => f.command_end_s],
    ['Residual swing tangential (°)', (f) => f.residual_amplitude_tangential_deg],
    ['Residual swing radial (°)', (f) => f.residual_amplitude_radial_deg],
    ['Slew error (°)', (f) => f.final_joint_error && f.final_joint_error.slew_deg],
    ['Luff error (°)', (f) => f.final_joint_error && f.final_joint_error.luff_deg],
    ['Hoist error (m)', (f) => f.final_joint_error && f.final_joint_error.hoist_m],
  ];
  const fmt = (v) => (typeof v === 'number' ? v.toFixed(3) : 'not settled');
  const table = document.createElement('table');
  table.className = 'score';
  table.innerHTML = '<tr><th></th><th>you</th><th>optimal</th></tr>';
  for (const [label, get] of rows) {
    const tr = document.createElement('tr');
    tr.innerHTML = `<th>${label}</th><td>${fmt(get(score.trainee))}</td><td>${fmt(get(score.optimal))}</td>`;
    table.append(tr);
  }
  return table;
}

export function setupTrainee(form, geometryOf) {
  let session = null, task = null, history = null, ghost = null, timer = 0, busy = false;
  const pressed = new Set();

  const active = () => session && !$('trainee').hidden;
  window.addEventListener('keydown', (e) => {
    if (!active() || !KEYS[e.code]) return;
    e.preventDefault(); pressed.add(e.code);
  });
  window.addEventListener('keyup', (e) => { pressed.delete(e.code); });
  window.addEventListener('blur', () => pressed.clear());

  const draw = (state) => {
    const crane = [];
    if (ghost) {
      let i = ghost.t.findIndex((x) => x >= state.t);
      if (i < 0) i = ghost.t.length - 1;
      crane.push({ ...sampleAt(ghost, i), color: '#adb5bd', dash: [5, 4] });
    }
    crane.push({ ...state, color: '#d9480f' });
    drawCrane($('tr-top'), $('tr-side'), geometryOf(task.model), crane, task.end);
    const list = $('tr-state');
    list.replaceChildren();
    for (const [k, unit] of [['t', 's'], ['slew', '°'], ['luff', '°'], ['hoist', 'm'], ['swing_tangential', '°'], ['swing_radial', '°']]) {
      const dt = document.createElement('dt'); dt.textContent = k.replace('_', ' ');
      const dd = document.createElement('dd'); dd.dataset.state = k; dd.dataset.value = String(state[k]);
      dd.textContent = `${state[k].toFixed(3)} ${unit}`;
      list.append(dt, dd);
    }
    plot($('tr-plot-swing'), 'Your swing', 'deg', [
      { name: 'tangential', t: history.t, y: history.swing_tangential },
      { name: 'radial', t: history.t, y: history.swing_radial },
    ]);
  };

  const step = async () => {
    if (busy || !session) return;
    busy = true;
    try {
      const a = (await call('POST', `${session.url}/advance`, { duration_s: TICK_S, ...sticks(pressed) })).body;
      for (const c of COLUMNS) history[c].push(...a.run[c]);
      draw(a.state);
    } catch (e) {
      stop(); $('train-state').textContent = `session ended: ${e.message}`;
    } finally { busy = false; }
  };
  const stop = () => { clearInterval(timer); timer = 0; };

  const loadGhost = async () => {
    try {
      const m = await maneuver(task, (job) => {
        $('train-state').textContent = `driving; optimal maneuver: ${job.state} ${Math.round(100 * (job.progress || 0))} %`;
      });
      ghost = await maneuverRun(m);
      $('train-state').textContent = 'driving; the grey crane is the optimal maneuver';
    } catch (e) {
      $('train-state').textContent = `driving; no optimal maneuver: ${e.message}`;
    }
  };

  $('train-start').addEventListener('click', async () => {
    clearErrors(form);
    stop();
    task = readTask(form);
    ghost = null;
    $('tr-score').replaceChildren();
    $('tr-plot-compare').hidden = true;
    try {
      session = (await call('POST', '/v1/sessions', { model: task.model, start: task.start })).body;
    } catch (e) {
      if (e instanceof ApiError) { showError(form, e); return; }
      throw e;
    }
    history = Object.fromEntries(COLUMNS.map((c) => [c, []]));
    document.body.dataset.session = session.id;
    $('train-finish').disabled = false;
    draw(session.state);
    loadGhost();
    timer = setInterval(step, TICK_S * 1000);
    $('tr-top').focus();
  });

  $('train-finish').addEventListener('click', async () => {
    stop();
    while (busy) await sleep(10);
    $('train-finish').disabled = true;
    const body = { end: task.end, objective: task.objective };
    if (task.options) body.options = task.options;
    let score;
    try {
      for (;;) {
        score = (await call('POST', `${session.url}/score`, body)).body;
        if (score.optimal.ready) break;
        $('train-state').textContent = 'scoring: waiting for the optimal maneuver…';
        await sleep(300);
      }
    } catch (e) {
      if (e instanceof ApiError) showError(form, e);
      return;
    }
    $('train-state').textContent = 'scored';
    const h = document.createElement('h3'); h.textContent = 'Your score against the optimal maneuver';
    $('tr-score').replaceChildren(h, scoreTable(score));
    $('tr-score').dataset.ready = 'true';
    const series = [
      { name: 'you tangential', t: history.t, y: history.swing_tangential, color: '#d9480f' },
      { name: 'you radial', t: history.t, y: history.swing_radial, color: '#f08c00' },
    ];
    if (ghost) {
      series.push({ name: 'optimal tangential', t: ghost.t, y: ghost.swing_tangential, color: '#2a6ebb', dash: [5, 3] });
      series.push({ name: 'optimal radial', t: ghost.t, y: ghost.swing_radial, color: '#74c0fc', dash: [5, 3] });
    }
    $('tr-plot-compare').hidden = false;
    plot($('tr-plot-compare'), 'Swing: you and the optimal maneuver', 'deg', series);
  });
}
