// The service's HTTP API as the page uses it: JSON in and out, errors as ApiError carrying the
// body's {code, message, path}.
export class ApiError extends Error {
  constructor(status, error) {
    super(error.message || `HTTP ${status}`);
    this.status = status;
    this.code = error.code || '';
    this.path = error.path || '';
  }
}

export async function call(method, url, body) {
  const res = await fetch(url, {
    method,
    headers: body === undefined ? {} : { 'Content-Type': 'application/json' },
    body: body === undefined ? undefined : JSON.stringify(body),
  });
  const text = await res.text();
  const json = text && (res.headers.get('Content-Type') || '').includes('json') ? JSON.parse(text) : text;
  if (!res.ok) throw new ApiError(res.status, (json && json.error) || { message: text });
  return { status: res.status, body: json, headers: res.headers };
}

export const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

// A maneuver request's result: from the cache at once, or by polling its job; onProgress(job).
export async function maneuver(request, onProgress) {
  let answer = await call('POST', '/v1/maneuvers', request);
  if (answer.status === 200) return answer.body;
  let job = answer.body;
  while (job.state === 'queued' || job.state === 'running') {
    onProgress(job);
    await sleep(250);
    job = (await call('GET', job.url)).body;
  }
  onProgress(job);
  if (job.state !== 'done') throw new ApiError(500, { message: `job ${job.state}: ${job.error || ''}` });
  return (await call('GET', job.maneuver_url)).body;
}

// The run of a maneuver's command history on the model from start (POST /v1/simulate).
export async function maneuverRun(m, format) {
  const csv = await (await fetch(`${m.url}?format=csv`)).text();
  const req = m.request;
  const body = { model: req.model, start: req.start, commands_csv: csv };
  if (format === 'csv') {
    const res = await fetch('/v1/simulate?format=csv', {
      method: 'POST', headers: { 'Content-Type': 'application/json' }, body: JSON.stringify(body),
    });
    return res.text();
  }
  return (await call('POST', '/v1/simulate', body)).body.run;
}
