// The results page: no framework, no network beyond this server (the CSP says so too).
'use strict';

// The README's example request.
const EXAMPLE = {
  subject: { mass_kg: 74.4, stature_cm: 178.4, hip_to_hip_cm: 16.7, femur_cm: 42.8, leg_cm: 41.2 },
  strength: { groups: { knee_flexors: 0.6225, knee_extensors: 0.561, hip_abductors: 0.554, hip_adductors: 0.593 } },
  task: 'one_foot_braking',
  posture: { convention: 'seed', hip_flexion: 121.5, hip_abduction: 94.6, knee: 144.3, ankle: 88.7 },
  pedal: { force_x_N: 603.1, force_y_N: 347.6, torque_z_Nm: 33.6 },
  criterion: 'minmax',
};

const GROUPS = {
  knee_flexors: ['#1f77b4', 'knee flexors'],
  knee_extensors: ['#d62728', 'knee extensors'],
  hip_abductors: ['#2ca02c', 'hip abductors'],
  hip_adductors: ['#9467bd', 'hip adductors'],
  none: ['#7f7f7f', 'no group'],
};
const TOKEN_KEY = 'legforce.token';
const SVG = 'http://www.w3.org/2000/svg';

const $ = (id) => document.getElementById(id);

function el(tag, attrs, text) {
  const e = document.createElementNS(SVG, tag);
  for (const [k, v] of Object.entries(attrs || {})) e.setAttribute(k, String(v));
  if (text !== undefined) e.textContent = text;
  return e;
}

function html(tag, attrs, text) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs || {})) e.setAttribute(k, String(v));
  if (text !== undefined) e.textContent = text;
  return e;
}

function fmt(x, digits) {
  return Number(x).toFixed(digits === undefined ? 1 : digits);
}

// Activation 0 (blue) to 1 and beyond (red).
function activationColour(a) {
  const t = Math.max(0, Math.min(1, a));
  return 'hsl(' + Math.round(220 * (1 - t)) + ', 80%, ' + Math.round(60 - 15 * t) + '%)';
}

function token() {
  return sessionStorage.getItem(TOKEN_KEY) || '';
}

function showTokenState() {
  const s = $('token-state');
  s.className = '';
  s.textContent = token() ? 'token set for this tab' : 'no token yet';
}

async function api(method, path, body) {
  const headers = { 'Content-Type': 'application/json', Accept: 'application/json' };
  if (token()) headers.Authorization = 'Bearer ' + token();
  const resp = await fetch(path, { method, headers, body: body === undefined ? undefined : JSON.stringify(body) });
  const text = await resp.text();
  let json = null;
  try { json = JSON.parse(text); } catch (e) { /* shown below as text */ }
  if (!resp.ok) {
    const id = resp.headers.get('x-request-id');
    const detail = json && json.detail ? json.detail : text;
    throw new Error(method + ' ' + path + ': ' + resp.status + ' ' + detail + (id ? ' (request id ' + id + ')' : ''));
  }
  return json;
}

function legsOf(p) {
  return ['right', 'left'].filter((s) => p.muscles.some((m) => m.side === s));
}

// One leg's bars: force (N) and activation side by side, sorted by force, the min/max level marked.
function barChart(p, side) {
  const muscles = p.muscles.filter((m) => m.side === side).slice().sort((a, b) => b.force_N - a.force_N || a.name.localeCompare(b.name));
  const rowH = 16, labelW = 165, forceW = 260, gap = 24, actW = 200, top = 34;
  const width = labelW + forceW + gap + actW + 20;
  const height = top + rowH * muscles.length + 30;
  const maxF = Math.max(1, ...muscles.map((m) => m.force_N));
  const actMax = Math.max(1, p.max_activation) * 1.05;
  const svg = el('svg', { class: 'bars', 'data-side': side, width, height, viewBox: '0 0 ' + width + ' ' + height, role: 'img' });
  svg.appendChild(el('text', { x: labelW, y: 14 }, 'force, N (max ' + fmt(maxF) + ')'));
  svg.appendChild(el('text', { x: labelW + forceW + gap, y: 14 }, 'activation (force / strength)'));
  muscles.forEach((m, i) => {
    const y = top + i * rowH;
    const colour = GROUPS[m.group || 'none'][0];
    svg.appendChild(el('text', { x: labelW - 6, y: y + rowH - 4, 'text-anchor': 'end' }, m.name));
    const g = el('g', { class: 'muscle-row', 'data-muscle': m.name });
    g.appendChild(el('rect', {
      class: 'force-bar', x: labelW, y: y + 2, height: rowH - 4, width: Math.max(0.5, forceW * m.force_N / maxF), fill: colour,
      'data-muscle': m.name, 'data-side': side, 'data-group': m.group || 'none', 'data-force-n': m.force_N,
    }));
    g.appendChild(el('rect', {
      class: 'activation-bar', x: labelW + forceW + gap, y: y + 2, height: rowH - 4, width: Math.max(0.5, actW * m.activation / actMax), fill: colour, 'fill-opacity': 0.6,
      'data-muscle': m.name, 'data-side': side, 'data-activation': m.activation,
    }));
    g.appendChild(el('title', {}, m.name + ': ' + fmt(m.force_N) + ' N, activation ' + fmt(m.activation, 3) + ', strength ' + fmt(m.strength_N) + ' N'));
    svg.appendChild(g);
  });
  const levelX = labelW + forceW + gap + actW * p.max_activation / actMax;
  const bottom = top + rowH * muscles.length;
  svg.appendChild(el('line', { class: 'minmax-level', x1: levelX, x2: levelX, y1: top - 4, y2: bottom + 4, stroke: '#000', 'stroke-dasharray': '4 3', 'data-level': p.max_activation }));
  svg.appendChild(el('text', { x: levelX, y: bottom + 18, 'text-anchor': 'middle' }, 'min/max level ' + fmt(p.max_activation, 3)));
  const oneX = labelW + forceW + gap + actW / actMax;
  svg.appendChild(el('line', { x1: oneX, x2: oneX, y1: top - 4, y2: bottom + 4, stroke: '#b00020', 'stroke-width': 0.8 }));
  const box = html('div', { class: 'chart' });
  box.appendChild(html('h3', {}, side + ' leg: 35 muscles, sorted by force'));
  box.appendChild(svg);
  return box;
}

function legend() {
  const d = html('div', { class: 'legend' });
  for (const [colour, name] of Object.values(GROUPS)) {
    const s = html('span');
    const i = html('i');
    i.style.background = colour;
    s.appendChild(i);
    s.appendChild(document.createTextNode(name));
    d.appendChild(s);
  }
  return d;
}

// The sagittal view (x forward to the right, y up) of one leg's geometry.
function legDrawing(geo, p, side) {
  const act = {};
  for (const m of p.muscles) if (m.side === side) act[m.name] = m.activation;
  const pts = geo.bodies.map((b) => b.origin_m);
  for (const m of geo.muscles) for (const path of m.paths_m) pts.push(...path);
  const xs = pts.map((q) => q[0]), ys = pts.map((q) => q[1]);
  const minX = Math.min(...xs), maxX = Math.max(...xs), minY = Math.min(...ys), maxY = Math.max(...ys);
  const W = 380, pad = 20;
  const s = (W - 2 * pad) / Math.max(maxX - minX, maxY - minY);
  const H = Math.round((maxY - minY) * s + 2 * pad);
  const X = (q) => pad + (q[0] - minX) * s, Y = (q) => H - pad - (q[1] - minY) * s;
  const svg = el('svg', { class: 'leg-view', 'data-side': side, width: W, height: H, viewBox: '0 0 ' + W + ' ' + H, role: 'img' });
  const muscles = el('g', { class: 'muscles' });
  for (const m of geo.muscles) {
    const a = act[m.name];
    for (const path of m.paths_m) {
      const line = el('polyline', {
        class: 'muscle-path', points: path.map((q) => fmt(X(q), 2) + ',' + fmt(Y(q), 2)).join(' '), fill: 'none',
        stroke: activationColour(a === undefined ? 0 : a), 'stroke-width': 2, 'stroke-linecap': 'round', 'data-muscle': m.name,
        'data-activation': a === undefined ? '' : a,
      });
      line.appendChild(el('title', {}, m.name + ': activation ' + (a === undefined ? '?' : fmt(a, 3))));
      muscles.appendChild(line);
    }
  }
  svg.appendChild(muscles);
  svg.appendChild(el('polyline', { class: 'bones', points: geo.bodies.map((b) => fmt(X(b.origin_m), 2) + ',' + fmt(Y(b.origin_m), 2)).join(' '), fill: 'none', stroke: '#333', 'stroke-width': 5, 'stroke-opacity': 0.5 }));
  for (const b of geo.bodies) {
    const c = el('circle', { class: 'joint', cx: fmt(X(b.origin_m), 2), cy: fmt(Y(b.origin_m), 2), r: 4, fill: '#333', 'data-body': b.name, 'data-x-m': b.origin_m[0], 'data-y-m': b.origin_m[1] });
    c.appendChild(el('title', {}, b.name));
    svg.appendChild(c);
  }
  const box = html('div', { class: 'leg' });
  const q = p.model_posture_deg[side];
  box.appendChild(html('h3', {}, side + ' leg: hip flexion ' + fmt(q.hip_flexion) + ', knee ' + fmt(q.knee_angle) + ', ankle ' + fmt(q.ankle_angle) + ' deg'));
  box.appendChild(svg);
  return box;
}

function table(caption, columns, rows) {
  const t = html('table');
  t.appendChild(html('caption', {}, caption));
  const head = html('tr');
  for (const c of columns) head.appendChild(html('th', {}, c));
  t.appendChild(head);
  for (const r of rows) {
    const tr = html('tr');
    r.forEach((v, i) => tr.appendChild(html('td', {}, i === 0 || typeof v !== 'number' ? String(v) : fmt(v))));
    t.appendChild(tr);
  }
  return t;
}

function tables(p) {
  const out = $('tables');
  out.replaceChildren();
  for (const side of legsOf(p)) {
    const jm = p.joint_moments_Nm[side] || {};
    out.appendChild(table(side + ': joint moments the muscles supply, N·m', ['coordinate', 'N·m'], Object.entries(jm)));
    const sup = (p.supports_Nm && p.supports_Nm[side]) || {};
    out.appendChild(table(side + ': supports, N·m', ['coordinate', 'N·m'], Object.keys(sup).length ? Object.entries(sup) : [['(none)', '']]));
    const jr = (p.joint_reactions_N && p.joint_reactions_N[side]) || {};
    out.appendChild(table(side + ': joint reactions, N (x, y, z)', ['joint', 'x', 'y', 'z'], Object.entries(jr).map(([k, v]) => [k, ...v])));
    const seat = p.seat_reactions_N && p.seat_reactions_N[side];
    if (seat) {
      out.appendChild(table(side + ': seat reaction under the thigh, N', ['', 'N'], [['normal', seat.normal_N], ['tangential 1', seat.tangential_N[0]], ['tangential 2', seat.tangential_N[1]]]));
    }
  }
}

async function predict() {
  const status = $('status');
  status.className = '';
  let body;
  try {
    body = JSON.parse($('body').value);
  } catch (e) {
    status.className = 'error';
    status.textContent = 'the request is not JSON: ' + e.message;
    return;
  }
  status.textContent = 'solving...';
  try {
    const p = await api('POST', '/v1/predictions', body);
    window.lastPrediction = p;
    const summary = $('summary');
    summary.replaceChildren();
    summary.appendChild(html('p', { id: 'max-activation', 'data-value': p.max_activation },
      'min/max level (largest activation): ' + fmt(p.max_activation, 4) + (p.within_strength ? ', within strength' : ', beyond strength (above 1)')));
    summary.appendChild(html('p', {}, 'task ' + (p.task || 'load case') + ', criterion ' + p.criterion + ', solver ' + p.solver.status + ' in ' + p.solver.iterations + ' iterations'));
    summary.appendChild(legend());
    const charts = $('charts');
    charts.replaceChildren(...legsOf(p).map((s) => barChart(p, s)));
    tables(p);
    const legs = $('legs');
    legs.replaceChildren();
    for (const side of legsOf(p)) {
      const req = { side, posture_deg: p.model_posture_deg[side] };
      if (p.subject) req.segment_lengths_m = p.subject.segment_lengths_m;
      const geo = await api('POST', '/v1/leg-geometry', req);
      legs.appendChild(legDrawing(geo, p, side));
    }
    $('results').hidden = false;
    status.textContent = 'done';
    document.body.setAttribute('data-state', 'done');
  } catch (e) {
    status.className = 'error';
    status.textContent = e.message;
    document.body.setAttribute('data-state', 'error');
  }
}

const PROFILE_GROUPS = ['knee_flexors', 'knee_extensors', 'hip_abductors', 'hip_adductors'];
const FIGURES = ['figure_4_5.svg', 'factors_vs_table_4_2.svg', 'knee_capacity.svg', 'belt_sensitivity.svg'];

async function loadSubjects() {
  const status = $('subjects-status');
  status.className = '';
  status.textContent = 'loading...';
  try {
    const select = $('subject');
    select.replaceChildren();
    let cursor = null;
    do {
      const page = await api('GET', '/v1/subjects?limit=100' + (cursor ? '&cursor=' + encodeURIComponent(cursor) : ''));
      for (const s of page.subjects) {
        select.appendChild(html('option', { value: s.id }, '#' + s.id + (s.name ? ' ' + s.name : '')));
      }
      cursor = page.next_cursor;
    } while (cursor);
    status.textContent = select.options.length + ' subjects';
    $('use-subject').disabled = select.options.length === 0;
    if (select.options.length) await showProfiles();
  } catch (e) {
    status.className = 'error';
    status.textContent = e.message;
  }
}

/// A line per strength group over the profile versions.
function profileChart(profiles) {
  const W = 420, H = 220, L = 50, B = 30, T = 10, R = 10;
  const svg = el('svg', { class: 'profile-chart', width: W, height: H, viewBox: '0 0 ' + W + ' ' + H });
  const values = profiles.flatMap((p) => PROFILE_GROUPS.map((g) => p.group_factors[g]));
  const top = Math.max(1, ...values) * 1.1;
  const n = profiles.length;
  const x = (i) => L + (n > 1 ? (i * (W - L - R)) / (n - 1) : (W - L - R) / 2);
  const y = (v) => H - B - (v / top) * (H - B - T);
  svg.appendChild(el('line', { x1: L, y1: H - B, x2: W - R, y2: H - B, stroke: '#888' }));
  svg.appendChild(el('line', { x1: L, y1: T, x2: L, y2: H - B, stroke: '#888' }));
  for (const v of [0, top / 2, top]) svg.appendChild(el('text', { x: 4, y: y(v) + 4 }, fmt(v, 2)));
  profiles.forEach((p, i) => svg.appendChild(el('text', { x: x(i) - 6, y: H - 10 }, 'v' + p.version)));
  for (const g of PROFILE_GROUPS) {
    const pts = profiles.map((p, i) => x(i) + ',' + y(p.group_factors[g])).join(' ');
    svg.appendChild(el('polyline', { class: 'profile-line', 'data-group': g, points: pts, fill: 'none', stroke: GROUPS[g][0], 'stroke-width': 2 }));
    profiles.forEach((p, i) => svg.appendChild(el('circle', { class: 'profile-point', 'data-group': g, 'data-version': p.version, 'data-value': p.group_factors[g], cx: x(i), cy: y(p.group_factors[g]), r: 3, fill: GROUPS[g][0] })));
  }
  return svg;
}

async function showProfiles() {
  const id = $('subject').value;
  const out = $('profiles');
  out.replaceChildren();
  if (!id) return;
  const profiles = [];
  let cursor = null;
  do {
    const page = await api('GET', '/v1/subjects/' + id + '/strength-profiles?limit=100' + (cursor ? '&cursor=' + encodeURIComponent(cursor) : ''));
    profiles.push(...page.profiles);
    cursor = page.next_cursor;
  } while (cursor);
  if (!profiles.length) {
    out.appendChild(html('p', { id: 'no-profiles' }, 'subject #' + id + ' has no strength profile yet (POST /v1/subjects/' + id + '/strength-tuning)'));
    return;
  }
  const rows = profiles.map((p) => ['v' + p.version, p.created_at, ...PROFILE_GROUPS.map((g) => p.group_factors[g]), p.session_ids.join(', ')]);
  const t = table('strength profiles of subject #' + id + ' (group factors, dimensionless)', ['version', 'created', ...PROFILE_GROUPS, 'sessions'], rows);
  t.id = 'profile-table';
  out.appendChild(t);
  const legendRow = html('p', { class: 'legend' }, '');
  for (const g of PROFILE_GROUPS) {
    const sp = html('span', {}, '');
    const swatch = html('i');
    swatch.style.background = GROUPS[g][0];
    sp.appendChild(swatch);
    sp.appendChild(document.createTextNode(g));
    legendRow.appendChild(sp);
  }
  out.appendChild(legendRow);
  out.appendChild(profileChart(profiles));
}

function useSubject() {
  let body;
  try {
    body = JSON.parse($('body').value);
  } catch (e) {
    body = JSON.parse(JSON.stringify(EXAMPLE));
  }
  delete body.subject;
  delete body.strength;
  body.subject_id = Number($('subject').value);
  body.profile = 'current';
  $('body').value = JSON.stringify(body, null, 2);
}

function showFigures() {
  const out = $('figures');
  out.replaceChildren(...FIGURES.map((f) => {
    const fig = html('figure', {}, '');
    fig.appendChild(html('img', { class: 'figure', src: '/web/validation/' + f, alt: f, width: 560 }));
    fig.appendChild(html('figcaption', {}, f));
    return fig;
  }));
}

function init() {
  $('body').value = JSON.stringify(EXAMPLE, null, 2);
  $('save-token').addEventListener('click', () => {
    const t = $('token').value.trim();
    if (t) sessionStorage.setItem(TOKEN_KEY, t); else sessionStorage.removeItem(TOKEN_KEY);
    $('token').value = '';
    showTokenState();
  });
  $('predict').addEventListener('click', predict);
  $('load-subjects').addEventListener('click', loadSubjects);
  $('subject').addEventListener('change', () => showProfiles().catch((e) => { $('subjects-status').className = 'error'; $('subjects-status').textContent = e.message; }));
  $('use-subject').addEventListener('click', useSubject);
  showFigures();
  showTokenState();
}

init();
