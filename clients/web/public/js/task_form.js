// The task form shared by both modes: start, end, model, objective, max. duration. Reads the
// request the service takes and shows API errors at the field their path names.
// The joint fields of a configuration: name, unit, step, range.
const JOINTS = [['slew', '°', 0.1, -360, 360], ['luff', '°', 0.1, 0, 90], ['hoist', 'm', 0.01, 0.1, 3]];

// Fills the start and end fieldsets with their slew, luff and hoist inputs.
export function buildConfigurationFields(form) {
  for (const set of form.querySelectorAll('fieldset[data-configuration]')) {
    const values = set.dataset.values.split(',');
    JOINTS.forEach(([joint, unit, step, min, max], k) => {
      const path = `${set.dataset.configuration}.${joint}`;
      const label = document.createElement('label');
      label.append(`${joint[0].toUpperCase()}${joint.slice(1)} `);
      const input = Object.assign(document.createElement('input'), { name: path, type: 'number', step, min, max, value: values[k] });
      input.dataset.path = path;
      label.append(input, ` ${unit}`);
      set.append(label);
    });
  }
}

export function readTask(form) {
  const num = (name) => {
    const v = form.elements[name].value.trim();
    return v === '' ? undefined : Number(v);
  };
  const conf = (p) => ({ slew: num(`${p}.slew`), luff: num(`${p}.luff`), hoist: num(`${p}.hoist`) });
  const request = { start: conf('start'), end: conf('end'), model: form.elements.model.value,
    objective: form.elements.objective.value };
  const maxDuration = num('options.max_duration');
  if (maxDuration !== undefined) request.options = { max_duration: maxDuration };
  return request;
}

export function clearErrors(form) {
  form.querySelectorAll('.invalid').forEach((e) => e.classList.remove('invalid'));
  form.querySelectorAll('label .error').forEach((e) => e.remove());
  form.querySelector('[data-error-for=""]').textContent = '';
}

// The field the error's path names (or its nearest named parent, "start" for "start.luff"
// missing), else the form's general error line.
export function showError(form, error) {
  clearErrors(form);
  let path = error.path || '';
  let field = null;
  while (path && !(field = form.querySelector(`[data-path="${path}"]`))) {
    path = path.includes('.') ? path.slice(0, path.lastIndexOf('.')) : '';
  }
  if (!field) {
    form.querySelector('[data-error-for=""]').textContent = error.path ? `${error.path}: ${error.message}` : error.message;
    return;
  }
  field.classList.add('invalid');
  const msg = document.createElement('span');
  msg.className = 'error';
  msg.dataset.errorFor = field.dataset.path;
  msg.textContent = error.message;
  field.closest('label').appendChild(msg);
}
