// The interactive page: input handling and drawing only. Every verdict, analysis, minimal
// friction, quality, edge grasp and plan comes from the forceclosure library compiled to
// WebAssembly (crates/forceclosure-wasm); numbers typed are parsed by the library's parser
// and shown as the shortest decimal that reads back to the same f64.
import init, * as fc from './pkg/forceclosure_wasm.js';

const SVG = 'http://www.w3.org/2000/svg';
const $ = (id) => document.getElementById(id);

const POLYGONS = {
  triangle: [[0, 0], [4, 0], [0, 3]],
  square: [[0, 0], [2, 0], [2, 2], [0, 2]],
  hexagon: [0, 1, 2, 3, 4, 5].map((k) => [Math.cos((k * Math.PI) / 3), Math.sin((k * Math.PI) / 3)]),
  ell: [[0, 0], [3, 0], [3, 1], [1, 1], [1, 3], [0, 3]],
};

// A force-closure grasp at mu = 0.3 that needs friction (mu* is about 0.115), whose
// double-sided cones all miss the origin (no Section V move).
const DEFAULT_CONTACTS = [
  [2.5, 1.0, -1.0, 0.3],
  [0.5, 2.0, 0.4, -1.0],
  [0.6, -0.3, 0.3, 1.0],
];

const state = {
  mode: 'free',
  mu: 0.3,
  contacts: DEFAULT_CONTACTS.map((c) => c.slice()),
  polygonName: 'triangle',
  vertices: POLYGONS.triangle,
  fingers: [],
  bits: 6,
  analysis: null,
  plan: null,
  edgeVerdict: null,
  view: null,
  gaitStart: null,
  gaitGoal: null,
  gait: null,
  gaitIndex: 0,
};

// ---- numbers -------------------------------------------------------------------------

const show = (x) => fc.formatF64(x);

function flat(contacts) {
  return new Float64Array(contacts.flat());
}

function polygonJson() {
  return JSON.stringify({ vertices: state.vertices });
}

// ---- views: world <-> screen ---------------------------------------------------------

function fitView(points, size = 500, pad = 0.12) {
  let [x0, y0, x1, y1] = [Infinity, Infinity, -Infinity, -Infinity];
  for (const [x, y] of points) {
    if (!Number.isFinite(x) || !Number.isFinite(y)) continue;
    x0 = Math.min(x0, x); y0 = Math.min(y0, y); x1 = Math.max(x1, x); y1 = Math.max(y1, y);
  }
  if (!Number.isFinite(x0)) { x0 = -1; y0 = -1; x1 = 1; y1 = 1; }
  const span = Math.max(x1 - x0, y1 - y0, 1e-9) * (1 + 2 * pad);
  const cx = (x0 + x1) / 2, cy = (y0 + y1) / 2;
  const scale = size / span;
  return {
    scale,
    to: ([x, y]) => [size / 2 + (x - cx) * scale, size / 2 - (y - cy) * scale],
    from: ([u, v]) => [cx + (u - size / 2) / scale, cy - (v - size / 2) / scale],
    span,
  };
}

function primalView() {
  const pts = [[0, 0]];
  if (state.mode === 'free') {
    for (const c of state.contacts) pts.push([c[0], c[1]]);
  } else {
    pts.push(...state.vertices);
  }
  return fitView(pts);
}

function svgPoint(svg, event) {
  const p = svg.createSVGPoint();
  p.x = event.clientX; p.y = event.clientY;
  const q = p.matrixTransform(svg.getScreenCTM().inverse());
  return [q.x, q.y];
}

// ---- SVG helpers ---------------------------------------------------------------------

function el(name, attrs = {}, parent = null) {
  const e = document.createElementNS(SVG, name);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
  if (parent) parent.appendChild(e);
  return e;
}

function line(g, a, b, attrs) {
  return el('line', { x1: a[0], y1: a[1], x2: b[0], y2: b[1], ...attrs }, g);
}

function label(g, p, text, attrs = {}) {
  const t = el('text', { x: p[0] + 6, y: p[1] - 6, ...attrs }, g);
  t.textContent = text;
  return t;
}

function unit([x, y]) {
  const n = Math.hypot(x, y);
  return n > 0 && Number.isFinite(n) ? [x / n, y / n] : [x / 1e300, y / 1e300];
}

function rotate([x, y], a) {
  const c = Math.cos(a), s = Math.sin(a);
  return [c * x - s * y, s * x + c * y];
}

// The two edges of a friction cone, as unit directions in world coordinates.
function coneEdges(n, mu) {
  const u = unit(n), a = Math.atan(mu);
  return [rotate(u, a), rotate(u, -a)];
}

// Convex hull of display points (drawing only: the verdict's hulls are the library's).
function hull(points) {
  const p = points.slice().sort((a, b) => a[0] - b[0] || a[1] - b[1]);
  if (p.length < 3) return p;
  const cross = (o, a, b) => (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
  const lower = [], upper = [];
  for (const q of p) {
    while (lower.length >= 2 && cross(lower[lower.length - 2], lower[lower.length - 1], q) <= 0) lower.pop();
    lower.push(q);
  }
  for (const q of p.slice().reverse()) {
    while (upper.length >= 2 && cross(upper[upper.length - 2], upper[upper.length - 1], q) <= 0) upper.pop();
    upper.push(q);
  }
  return lower.slice(0, -1).concat(upper.slice(0, -1));
}

// ---- the library's answers -----------------------------------------------------------

function currentContacts() {
  if (state.mode === 'free') return state.contacts;
  return state.edgeGrasp ? state.edgeGrasp.contacts : [];
}

function compute() {
  $('error').textContent = '';
  state.analysis = null;
  try {
    if (state.mode === 'polygon') {
      const edges = new Uint32Array(state.fingers.map((f) => f.edge));
      const params = new Float64Array(state.fingers.map((f) => f.s));
      state.edgeGrasp = JSON.parse(fc.edgeGrasp(polygonJson(), edges, params, new Float64Array([state.mu])));
      const key = `${polygonJson()}|${[...edges]}|${show(state.mu)}|${state.bits}`;
      if (state.planKey !== key) {
        state.plan = JSON.parse(fc.plan(polygonJson(), edges, new Float64Array([state.mu]), state.bits));
        state.planKey = key;
      }
    }
    const contacts = currentContacts();
    if (contacts.length > 0) {
      state.analysis = JSON.parse(fc.analyze(flat(contacts), new Float64Array([state.mu])));
    }
  } catch (e) {
    $('error').textContent = String(e.message || e);
  }
  render();
}

// ---- drawing -------------------------------------------------------------------------

function drawPrimal() {
  const svg = $('primal');
  svg.replaceChildren();
  const view = state.view || (state.view = primalView());
  const big = view.span * 4;
  const a = state.analysis;
  const g = el('g', {}, svg);
  // Axes through the coordinate origin.
  line(g, view.to([-big, 0]), view.to([big, 0]), { stroke: '#eee' });
  line(g, view.to([0, -big]), view.to([0, big]), { stroke: '#eee' });
  if (state.mode === 'polygon') {
    el('polygon', { points: state.vertices.map((v) => view.to(v).join(',')).join(' '), fill: '#f4f4f4', stroke: '#888' }, g);
    state.vertices.forEach((v, i) => {
      const w = state.vertices[(i + 1) % state.vertices.length];
      // A quarter along, where fingers (often at the middle) do not cover it.
      label(g, view.to([0.75 * v[0] + 0.25 * w[0], 0.75 * v[1] + 0.25 * w[1]]), `e${i}`, { fill: '#999' });
    });
    if (state.plan && state.plan.points) {
      state.plan.points.forEach(([p, q]) => {
        line(g, view.to(p), view.to(q), { stroke: 'var(--cone)', 'stroke-width': 8, 'stroke-linecap': 'round', opacity: 0.55, class: 'icr' });
      });
    }
  }
  const contacts = currentContacts();
  // Cones: the double-sided cone pale and long, the friction cone itself darker.
  contacts.forEach(([x, y, nx, ny]) => {
    const p = [x, y];
    const [e1, e2] = coneEdges([nx, ny], state.mu);
    const far = (e, t) => view.to([x + t * e[0], y + t * e[1]]);
    el('polygon', { points: [far(e1, -big), view.to(p), far(e2, -big)].map((q) => q.join(',')).join(' '), fill: 'var(--cone)', opacity: 0.08 }, g);
    el('polygon', { points: [far(e1, big), view.to(p), far(e2, big)].map((q) => q.join(',')).join(' '), fill: 'var(--cone)', opacity: 0.08 }, g);
    const len = view.span * 0.18;
    el('polygon', { points: [far(e1, len), view.to(p), far(e2, len)].map((q) => q.join(',')).join(' '), fill: 'var(--cone)', opacity: 0.35 }, g);
  });
  // The witness.
  if (a && a.witness.kind === 'equilibrium') {
    a.witness.forces.forEach((f, i) => {
      const [x, y] = contacts[i];
      const u = unit(f);
      line(g, view.to([x - big * u[0], y - big * u[1]]), view.to([x + big * u[0], y + big * u[1]]), { stroke: 'var(--witness)', 'stroke-dasharray': '5 4', class: 'line-of-action' });
    });
    if (a.witness.meeting_point) {
      el('circle', { cx: view.to(a.witness.meeting_point)[0], cy: view.to(a.witness.meeting_point)[1], r: 5, fill: 'var(--witness)' }, g);
      label(g, view.to(a.witness.meeting_point), 'lines meet');
    }
  } else if (a && a.witness.kind === 'unresisted_wrench') {
    const [fx, fy, t] = a.witness.wrench;
    const f2 = fx * fx + fy * fy;
    if (f2 > 0) {
      // The line of action of the unresisted force (torque t about the coordinate origin).
      const q = [(t * fy) / f2, (-t * fx) / f2];
      const u = unit([fx, fy]);
      const tail = view.to([q[0] - 0.25 * view.span * u[0], q[1] - 0.25 * view.span * u[1]]);
      const head = view.to(q);
      line(g, view.to([q[0] - big * u[0], q[1] - big * u[1]]), view.to([q[0] + big * u[0], q[1] + big * u[1]]), { stroke: 'var(--separator)', 'stroke-dasharray': '2 4' });
      line(g, tail, head, { stroke: 'var(--separator)', 'stroke-width': 3, 'marker-end': 'url(#arrow)' });
      label(g, head, 'unresisted force');
    } else {
      label(g, view.to([0, 0]), t > 0 ? 'unresisted torque (counter-clockwise)' : 'unresisted torque (clockwise)', { fill: 'var(--separator)' });
    }
  }
  const defs = el('defs', {}, svg);
  const marker = el('marker', { id: 'arrow', viewBox: '0 0 10 10', refX: 9, refY: 5, markerWidth: 6, markerHeight: 6, orient: 'auto-start-reverse' }, defs);
  el('path', { d: 'M 0 0 L 10 5 L 0 10 z', fill: 'var(--separator)' }, marker);
  // Origins.
  const o = view.to([0, 0]);
  line(g, [o[0] - 6, o[1]], [o[0] + 6, o[1]], { stroke: '#000' });
  line(g, [o[0], o[1] - 6], [o[0], o[1] + 6], { stroke: '#000' });
  label(g, o, 'O');
  if (a && (a.origin[0] !== 0 || a.origin[1] !== 0)) {
    const m = view.to(a.origin);
    el('circle', { cx: m[0], cy: m[1], r: 6, fill: 'none', stroke: '#000', 'stroke-width': 2, class: 'moved-origin' }, g);
    label(g, m, "O' (Section V)");
  }
  // Contacts and normal handles, last so they are on top.
  contacts.forEach(([x, y, nx, ny], i) => {
    const p = view.to([x, y]);
    const u = unit([nx, ny]);
    const h = [p[0] + 40 * u[0], p[1] - 40 * u[1]];
    line(g, p, h, { stroke: '#444', 'stroke-width': 1.5 });
    // On a polygon the edge fixes the normal: no handle to turn it.
    if (state.mode === 'free') {
      const handle = el('circle', { cx: h[0], cy: h[1], r: 6, fill: '#fff', stroke: '#444', class: 'handle normal-handle', tabindex: 0, 'data-index': i, role: 'slider', 'aria-label': `normal of contact ${i + 1}: drag or use the arrow keys to turn` }, g);
      handle.addEventListener('pointerdown', (ev) => startDrag(ev, i, 'normal'));
      handle.addEventListener('keydown', (ev) => keyTurn(ev, i));
    }
    const dot = el('circle', { cx: p[0], cy: p[1], r: 8, fill: '#333', class: 'handle contact-handle', tabindex: 0, 'data-index': i, role: 'button', 'aria-label': `contact ${i + 1}: drag or use the arrow keys to move` }, g);
    dot.addEventListener('pointerdown', (ev) => startDrag(ev, i, 'point'));
    dot.addEventListener('keydown', (ev) => keyMove(ev, i));
    // A gait's fingers keep their numbers as fingers come and go.
    const name = state.mode === 'polygon' && state.fingers[i] && state.fingers[i].label !== undefined ? state.fingers[i].label + 1 : i + 1;
    label(g, p, String(name), { 'font-weight': 'bold' });
  });
}

function drawDual() {
  const svg = $('dual');
  svg.replaceChildren();
  const a = state.analysis;
  if (!a) return;
  const pts = a.dual_points.filter((d) => d.point).map((d) => d.point);
  const view = fitView([[0, 0], ...pts]);
  const g = el('g', {}, svg);
  const big = view.span * 4;
  line(g, view.to([-big, 0]), view.to([big, 0]), { stroke: '#eee' });
  line(g, view.to([0, -big]), view.to([0, big]), { stroke: '#eee' });
  const colour = (s) => (s === '+' ? 'var(--positive)' : s === '-' ? 'var(--negative)' : '#888');
  for (const sign of ['+', '-']) {
    const h = hull(a.dual_points.filter((d) => d.point && d.sign === sign).map((d) => d.point));
    if (h.length >= 2) {
      el('polygon', { points: h.map((q) => view.to(q).join(',')).join(' '), fill: colour(sign), 'fill-opacity': 0.15, stroke: colour(sign), 'stroke-opacity': 0.5, class: `hull hull-${sign === '+' ? 'positive' : 'negative'}` }, g);
    }
  }
  // Lemma 2: each contact's two edge dual points bound its segment, of one sign.
  const byEdge = Object.fromEntries(a.dual_points.map((d) => [d.edge, d]));
  const n = a.contacts.length;
  for (let i = 1; i <= n; i += 1) {
    const p = byEdge[`${i}+`], m = byEdge[`${i}-`];
    if (!p || !m || !p.point || !m.point) continue;
    const seg = a.segments && a.segments.find((s) => s.contact === i);
    const sign = seg ? seg.sign : p.sign === m.sign ? p.sign : '0';
    line(g, view.to(p.point), view.to(m.point), { stroke: colour(sign), 'stroke-width': 3, class: 'segment' });
    label(g, view.to([(p.point[0] + m.point[0]) / 2, (p.point[1] + m.point[1]) / 2]), `S${i}`, { fill: colour(sign) });
  }
  for (const d of a.dual_points) {
    if (!d.point) continue;
    const q = view.to(d.point);
    el('circle', { cx: q[0], cy: q[1], r: 4, fill: colour(d.sign), class: 'dual-point' }, g);
    label(g, q, d.edge, { fill: colour(d.sign) });
  }
  if (a.condition.kind === 'separated') {
    const [u, v] = a.condition.through.map((e) => byEdge[e] && byEdge[e].point);
    if (u && v) {
      const d = unit([v[0] - u[0], v[1] - u[1]]);
      line(g, view.to([u[0] - big * d[0], u[1] - big * d[1]]), view.to([u[0] + big * d[0], u[1] + big * d[1]]), { stroke: 'var(--separator)', 'stroke-dasharray': '6 4', class: 'separator' });
    }
  }
  if (a.witness.kind === 'equilibrium' && a.witness.dual_point) {
    const q = view.to(a.witness.dual_point);
    el('circle', { cx: q[0], cy: q[1], r: 7, fill: 'none', stroke: 'var(--witness)', 'stroke-width': 3, class: 'meeting' }, g);
    label(g, q, 'interiors meet', { fill: 'var(--witness)' });
  }
  const o = view.to([0, 0]);
  line(g, [o[0] - 5, o[1]], [o[0] + 5, o[1]], { stroke: '#000' });
  line(g, [o[0], o[1] - 5], [o[0], o[1] + 5], { stroke: '#000' });
}

const SECTION_V = {
  not_needed: 'origin outside every double-sided cone: not needed',
  moved: 'origin inside a cone: moved',
  orientations_cover_all_directions: 'origin inside a cone, orientations cover every direction: generalised test',
  unrepresentable: 'origin inside a cone, gap thinner than f64: generalised test',
};

const CONDITION = {
  holds: 'both signs present and the hulls\u2019 relative interiors meet',
  all_same_sign: 'every dual point has one sign: every force turns the same way',
  collinear: 'all dual points on one line: the wrenches span at most a plane',
  separated: 'a line separates the positive and negative dual points',
};

function render() {
  const a = state.analysis;
  const banner = $('verdict');
  let verdict = a ? a.force_closure : null;
  if (state.mode === 'polygon' && state.edgeGrasp) verdict = state.edgeGrasp.force_closure;
  banner.dataset.forceClosure = verdict === null ? '' : String(verdict);
  banner.className = `verdict ${verdict === null ? '' : verdict ? 'yes' : 'no'}`;
  if (verdict === null) {
    banner.textContent = 'no verdict: fix the input';
  } else {
    banner.textContent = verdict ? 'FORCE CLOSURE: every external wrench is resisted' : 'NOT force closure: some external wrench cannot be resisted';
    if (state.mode === 'polygon' && a && a.force_closure !== verdict) {
      banner.textContent += ' (exact on the edges; the rounded contacts below say otherwise)';
    }
  }
  if (a) {
    const m = a.min_mu;
    const name = m.question === 'shared_mu' ? '\u03bc*' : '\u03bb*';
    $('mu-star').textContent = m.lower !== null && m.upper !== null
      ? `${name} in (${show(m.lower)}, ${show(m.upper)}]`
      : m.upper !== null ? `${name} = ${show(m.upper)} (${m.note})` : m.note;
    $('mu-star').dataset.lower = m.lower === null ? '' : show(m.lower);
    $('mu-star').dataset.upper = m.upper === null ? '' : show(m.upper);
    $('epsilon').textContent = show(a.quality.epsilon_l1);
    $('section-v').textContent = SECTION_V[a.section_v.outcome] || a.section_v.outcome;
    $('section-v').dataset.outcome = a.section_v.outcome;
    $('condition').textContent = `${a.method === 'proposition_3' ? 'Proposition 3' : 'sign split'}: ${CONDITION[a.condition.kind] || a.condition.kind}`;
  }
  drawPrimal();
  drawDual();
  renderTables();
  renderCommand();
  if (window.__firstVerdictMs === undefined && verdict !== null) {
    window.__firstVerdictMs = performance.now();
  }
}

function renderCommand() {
  try {
    const contacts = currentContacts();
    $('command').value = contacts.length ? fc.checkCommand(flat(contacts), state.mu) : '';
  } catch (e) {
    $('command').value = '';
  }
  const pc = $('plan-command');
  pc.hidden = state.mode !== 'polygon';
  if (state.mode === 'polygon') {
    const edges = state.fingers.map((f) => f.edge).join(',');
    pc.value = `echo '${polygonJson()}' > polygon.json && forceclosure plan polygon.json --mu ${show(state.mu)} --edges ${edges} --bits ${state.bits}`;
    if (state.gaitStart && state.gaitGoal) {
      const g = (fs) => fs.map((f) => `${f.edge}:${show(f.s)}`).join(',');
      pc.value += `\nforceclosure gait polygon.json --mu ${show(state.mu)} --hold ${state.gaitStart.length} --bits ${state.bits} --from ${g(state.gaitStart)} --to ${g(state.gaitGoal)}`;
    }
  }
}

// ---- tables --------------------------------------------------------------------------

function numberInput(value, onSet, name) {
  const input = document.createElement('input');
  input.type = 'text';
  input.inputMode = 'decimal';
  input.value = show(value);
  input.setAttribute('aria-label', name);
  input.name = name;
  input.addEventListener('change', () => {
    try {
      const v = fc.parseF64(input.value);
      input.classList.remove('bad');
      onSet(v);
    } catch (e) {
      input.classList.add('bad');
      $('error').textContent = `${name}: ${e.message || e}`;
    }
  });
  return input;
}

function renderTables() {
  if (state.mode === 'free') {
    const body = $('contacts').tBodies[0];
    const active = document.activeElement;
    if (active && body.contains(active)) return; // keep the field being typed in
    body.replaceChildren();
    state.contacts.forEach((c, i) => {
      const tr = document.createElement('tr');
      const th = document.createElement('td');
      th.textContent = String(i + 1);
      tr.appendChild(th);
      ['x', 'y', 'nx', 'ny'].forEach((field, k) => {
        const td = document.createElement('td');
        td.appendChild(numberInput(c[k], (v) => { state.contacts[i][k] = v; compute(); }, `contact ${i + 1} ${field}`));
        tr.appendChild(td);
      });
      const td = document.createElement('td');
      const remove = document.createElement('button');
      remove.type = 'button';
      remove.textContent = 'remove';
      remove.setAttribute('aria-label', `remove contact ${i + 1}`);
      remove.addEventListener('click', () => { state.contacts.splice(i, 1); state.view = null; compute(); });
      td.appendChild(remove);
      tr.appendChild(td);
      body.appendChild(tr);
    });
  } else {
    const body = $('icr-table').tBodies[0];
    body.replaceChildren();
    const icr = state.plan && state.plan.icr;
    state.fingers.forEach((f, i) => {
      const tr = document.createElement('tr');
      const cells = [String(f.label !== undefined ? f.label + 1 : i + 1), String(f.edge), show(f.s), icr ? show(icr.lower[i]) : '\u2013', icr ? show(icr.upper[i]) : '\u2013'];
      cells.forEach((t) => { const td = document.createElement('td'); td.textContent = t; tr.appendChild(td); });
      body.appendChild(tr);
    });
    const p = state.plan;
    let text = '';
    if (p) {
      if (!p.possible) text = `No force-closure grasp on edges ${p.edges.join(', ')}: proved (${p.proof.replaceAll('_', ' ')}).`;
      else if (p.icr) text = `Widest certified region on the 2^-${state.bits} grid: width ${show(p.width)}; every grasp with each finger inside its green stretch is force closure.`;
      else text = 'Force-closure grasps exist on these edges, but no region on this grid: try more bits.';
    }
    $('plan-summary').textContent = text;
  }
}

// ---- input ---------------------------------------------------------------------------

function nearestOnBoundary(w) {
  let best = null;
  state.vertices.forEach((a, i) => {
    const b = state.vertices[(i + 1) % state.vertices.length];
    const d = [b[0] - a[0], b[1] - a[1]];
    const t = Math.min(1, Math.max(0, ((w[0] - a[0]) * d[0] + (w[1] - a[1]) * d[1]) / (d[0] * d[0] + d[1] * d[1])));
    const q = [a[0] + t * d[0], a[1] + t * d[1]];
    const dist = Math.hypot(q[0] - w[0], q[1] - w[1]);
    if (!best || dist < best.dist) best = { edge: i, s: t, dist };
  });
  return best;
}

function startDrag(event, i, what) {
  event.preventDefault();
  const svg = $('primal');
  event.target.focus();
  const move = (ev) => {
    const w = state.view.from(svgPoint(svg, ev));
    if (state.mode === 'polygon') {
      if (what !== 'point') return;
      const q = nearestOnBoundary(w);
      state.fingers[i] = { edge: q.edge, s: q.s };
    } else if (what === 'point') {
      state.contacts[i][0] = w[0];
      state.contacts[i][1] = w[1];
    } else {
      const c = state.contacts[i];
      state.contacts[i][2] = w[0] - c[0];
      state.contacts[i][3] = w[1] - c[1];
    }
    compute();
  };
  const up = () => {
    document.removeEventListener('pointermove', move);
    document.removeEventListener('pointerup', up);
    const again = document.querySelector(`#primal .${what === 'point' ? 'contact' : 'normal'}-handle[data-index="${i}"]`);
    if (again) again.focus();
  };
  document.addEventListener('pointermove', move);
  document.addEventListener('pointerup', up);
}

function refocus(kind, i) {
  const h = document.querySelector(`#primal .${kind}-handle[data-index="${i}"]`);
  if (h) h.focus();
}

function keyMove(event, i) {
  const dirs = { ArrowLeft: [-1, 0], ArrowRight: [1, 0], ArrowUp: [0, 1], ArrowDown: [0, -1] };
  if (event.key === '[' || event.key === ']') { keyTurn(event, i); return; }
  const d = dirs[event.key];
  if (!d) return;
  event.preventDefault();
  if (state.mode === 'polygon') {
    const f = state.fingers[i];
    const step = (event.shiftKey ? 8 : 1) / 64;
    const n = state.vertices.length;
    let s = f.s + (d[0] + d[1]) * step, edge = f.edge;
    if (s > 1) { edge = (edge + 1) % n; s -= 1; }
    if (s < 0) { edge = (edge + n - 1) % n; s += 1; }
    state.fingers[i] = { edge, s };
  } else {
    const step = state.view.span / (event.shiftKey ? 20 : 200);
    state.contacts[i][0] += d[0] * step;
    state.contacts[i][1] += d[1] * step;
  }
  compute();
  refocus('contact', i);
}

function keyTurn(event, i) {
  const turn = { ArrowLeft: 1, ArrowUp: 1, '[': 1, ArrowRight: -1, ArrowDown: -1, ']': -1 }[event.key];
  if (!turn || state.mode === 'polygon') return;
  event.preventDefault();
  const c = state.contacts[i];
  const n = rotate([c[2], c[3]], turn * (event.shiftKey ? 0.1 : 0.01));
  c[2] = n[0]; c[3] = n[1];
  compute();
  refocus(event.target.classList.contains('normal-handle') ? 'normal' : 'contact', i);
}

function setMu(v, fromSlider = false) {
  state.mu = v;
  $('mu').value = show(v);
  if (!fromSlider) $('mu-slider').value = String(Math.min(2, Math.max(0, v)));
  compute();
}

function setPolygon(vertices) {
  state.vertices = vertices;
  $('polygon-json').value = JSON.stringify(vertices);
  placeFingers();
}

function placeFingers() {
  const count = Number($('finger-count').value);
  const n = state.vertices.length;
  state.fingers = Array.from({ length: count }, (_, i) => ({ edge: Math.floor((i * n) / count) % n, s: 0.5 }));
  state.planKey = null;
  state.view = null;
  compute();
}

function setMode(mode) {
  state.mode = mode;
  $('free-controls').hidden = mode !== 'free';
  $('polygon-controls').hidden = mode !== 'polygon';
  state.view = null;
  if (mode === 'polygon' && state.fingers.length === 0) { setPolygon(POLYGONS[state.polygonName]); return; }
  compute();
}

function best() {
  try {
    const count = Number($('finger-count').value);
    const plans = JSON.parse(fc.planPolygon(polygonJson(), count, new Float64Array([state.mu]), state.bits, 1));
    const p = plans[0];
    if (!p || !p.icr) { $('error').textContent = 'no tuple of edges has a region on this grid'; return; }
    state.fingers = p.edges.map((edge, i) => ({ edge, s: (p.icr.lower[i] + p.icr.upper[i]) / 2 }));
    state.plan = p;
    state.planKey = null;
    compute();
  } catch (e) {
    $('error').textContent = String(e.message || e);
  }
}

function wire() {
  $('mu-slider').addEventListener('input', () => setMu(fc.parseF64($('mu-slider').value), true));
  $('mu').addEventListener('change', () => {
    try { setMu(fc.parseF64($('mu').value)); } catch (e) { $('error').textContent = `mu: ${e.message || e}`; }
  });
  $('add-contact').addEventListener('click', () => {
    const v = state.view || primalView();
    const c = v.from([250, 250]);
    state.contacts.push([c[0], c[1], 1, 0]);
    compute();
  });
  $('fit').addEventListener('click', () => { state.view = null; compute(); });
  $('copy').addEventListener('click', async () => {
    $('command').select();
    try { await navigator.clipboard.writeText($('command').value); } catch (e) { document.execCommand('copy'); }
  });
  for (const r of document.querySelectorAll('input[name="mode"]')) {
    r.addEventListener('change', () => setMode(r.value));
  }
  $('polygon-select').addEventListener('change', () => {
    state.polygonName = $('polygon-select').value;
    setPolygon(POLYGONS[state.polygonName]);
  });
  $('finger-count').addEventListener('change', placeFingers);
  $('bits').addEventListener('change', () => {
    const b = Number($('bits').value);
    if (Number.isInteger(b) && b >= 1 && b <= 12) { state.bits = b; compute(); } else { $('error').textContent = 'grid bits: a whole number from 1 to 12'; }
  });
  $('best').addEventListener('click', best);
  $('gait-start').addEventListener('click', () => recordGait('gaitStart'));
  $('gait-goal').addEventListener('click', () => recordGait('gaitGoal'));
  $('gait-find').addEventListener('click', findGait);
  $('gait-prev').addEventListener('click', () => showGaitStep(state.gaitIndex - 1));
  $('gait-next').addEventListener('click', () => showGaitStep(state.gaitIndex + 1));
  $('apply-polygon').addEventListener('click', () => {
    try {
      const v = JSON.parse($('polygon-json').value);
      fc.plan(JSON.stringify({ vertices: v }), new Uint32Array([0]), new Float64Array([state.mu]), 1);
      setPolygon(v);
    } catch (e) {
      $('error').textContent = `vertices: ${e.message || e}`;
    }
  });
}

// ---- finger gaits -------------------------------------------------------------------

// The fingers moved to the nearest points m / 2^bits strictly inside their edges.
function snapFingers() {
  const scale = 2 ** state.bits;
  state.fingers = state.fingers.map((f) => ({ edge: f.edge, s: Math.min(scale - 1, Math.max(1, Math.round(f.s * scale))) / scale }));
  state.planKey = null;
}

function recordGait(which) {
  snapFingers();
  state[which] = state.fingers.map((f) => ({ ...f }));
  state.gait = null;
  compute();
  renderGait();
}

// Fingers numbered from 1 as on the plane (the JSON's are 0-based, like its edges).
const STEP_TEXT = {
  place: (s) => `place finger ${s.finger + 1} on edge ${s.edge} at ${show(s.s)}`,
  lift: (s) => `lift finger ${s.finger + 1}`,
  slide: (s) => `slide finger ${s.finger + 1} along edge ${s.edge} from ${show(s.from)} to ${show(s.to)}`,
};

function renderGait() {
  const g = state.gait;
  const where = (f) => (f ? f.map((x) => `${x.edge}:${show(x.s)}`).join(', ') : 'not set');
  let text = `start ${where(state.gaitStart)}; goal ${where(state.gaitGoal)}.`;
  const list = $('gait-steps');
  list.replaceChildren();
  if (g && g.found) {
    text += ` ${g.steps.length} steps (${g.explored} grasps explored); every grasp held on the way is force closure, slides included.`;
    ['start', ...g.steps.map((s) => STEP_TEXT[s.step](s))].forEach((t, i) => {
      const li = document.createElement('li');
      li.textContent = t;
      if (i === state.gaitIndex) li.className = 'current';
      list.appendChild(li);
    });
  } else if (g) {
    text += ` No gait: ${g.message}`;
  }
  $('gait-summary').textContent = text;
  $('gait-prev').disabled = !(g && g.found && state.gaitIndex > 0);
  $('gait-next').disabled = !(g && g.found && state.gaitIndex < g.steps.length);
}

function showGaitStep(i) {
  const g = state.gait;
  state.gaitIndex = i;
  state.fingers = g.grasps[i].flatMap((f, label) => (f === null ? [] : [{ edge: f.edge, s: f.s, label }]));
  state.planKey = null;
  compute();
  renderGait();
}

function findGait() {
  if (!state.gaitStart || !state.gaitGoal) {
    $('error').textContent = 'finger gait: set a start and a goal first';
    return;
  }
  try {
    const start = state.gaitStart, goal = state.gaitGoal;
    state.gait = JSON.parse(fc.gait(polygonJson(), state.mu, start.length,
      new Uint32Array(start.map((f) => f.edge)), new Float64Array(start.map((f) => f.s)),
      new Uint32Array(goal.map((f) => f.edge)), new Float64Array(goal.map((f) => f.s)),
      state.bits, 0, true));
    if (state.gait.found) showGaitStep(0); else renderGait();
  } catch (e) {
    $('error').textContent = `finger gait: ${e.message || e}`;
  }
}

// For the browser tests and for the console: the state, and a way to set a grasp.
window.forceclosurePage = {
  state,
  wasm: fc,
  setGrasp(contacts, mu) {
    setMode('free');
    document.querySelector('input[name="mode"][value="free"]').checked = true;
    state.contacts = contacts.map((c) => c.slice());
    state.view = null;
    setMu(mu);
  },
  setFingers(fingers) { state.fingers = fingers.map((f) => ({ ...f })); compute(); },
};

async function main() {
  const t0 = performance.now();
  await init();
  window.__wasmInitMs = performance.now() - t0;
  $('version').textContent = `forceclosure ${fc.version()}`;
  wire();
  compute();
}

main().catch((e) => { $('verdict').textContent = `the library did not load: ${e.message || e}`; });
