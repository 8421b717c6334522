// The page: loads the model presets into the task form, switches between the explorer and the
// trainee mode.
import { call } from './api.js';
import { setupExplorer } from './explorer.js';
import { buildConfigurationFields } from './task_form.js';
import { setupTrainee } from './trainee.js';

const form = document.getElementById('task');
const geometries = {};
const geometryOf = (model) => geometries[model] || Object.values(geometries)[0];

async function loadModels() {
  const { models } = (await call('GET', '/v1/models')).body;
  const select = form.elements.model;
  for (const m of models) {
    geometries[m.name] = m.model.geometry;
    select.add(new Option(m.name, m.name));
  }
}

function switchTo(mode) {
  for (const tab of document.querySelectorAll('.tab')) tab.classList.toggle('active', tab.dataset.mode === mode);
  document.getElementById('explorer').hidden = mode !== 'explorer';
  document.getElementById('trainee').hidden = mode !== 'trainee';
  for (const e of document.querySelectorAll('.explorer-only')) e.hidden = mode !== 'explorer';
  for (const e of document.querySelectorAll('.trainee-only')) e.hidden = mode !== 'trainee';
}

for (const tab of document.querySelectorAll('.tab')) tab.addEventListener('click', () => switchTo(tab.dataset.mode));
buildConfigurationFields(form);
setupExplorer(form, geometryOf);
setupTrainee(form, geometryOf);
loadModels().then(() => { document.body.dataset.ready = 'true'; });
