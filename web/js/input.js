// Input: dragging, the keyboard, the mode, the polygon, the friction, and wiring the controls.
import * as fc from '../pkg/forceclosure_wasm.js';
import { $, POLYGONS, polygonVertices, show, state } from './state.js';
import { primalView, rotate, svgPoint } from './geometry.js';
import { compute } from './compute.js';
import { findGait, recordGait, showGaitStep } from './gait.js';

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

export function startDrag(event, i, what) {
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

export function keyMove(event, i) {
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

export function keyTurn(event, i) {
  const turn = { ArrowLeft: 1, ArrowUp: 1, '[': 1, ArrowRight: -1, ArrowDown: -1, ']': -1 }[event.key];
  if (!turn || state.mode === 'polygon') return;
  event.preventDefault();
  const c = state.contacts[i];
  const n = rotate([c[2], c[3]], turn * (event.shiftKey ? 0.1 : 0.01));
  c[2] = n[0]; c[3] = n[1];
  compute();
  refocus(event.target.classList.contains('normal-handle') ? 'normal' : 'contact', i);
}

export function setMu(v, fromSlider = false) {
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

export function setMode(mode) {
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
    const plans = JSON.parse(fc.planPolygon(polygonVertices(), count, new Float64Array([state.mu]), state.bits, 1));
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

export function wire() {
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
  $('apply-polygon').addEventListener('click', () => useOutline($('polygon-json').value, ''));
  // A pasted outline is used at once; a dropped file, on the box or on the figure, too.
  $('polygon-json').addEventListener('paste', () => setTimeout(() => useOutline($('polygon-json').value, ''), 0));
  for (const target of [$('polygon-json'), $('primal')]) {
    target.addEventListener('dragover', (e) => { if (state.mode === 'polygon') e.preventDefault(); });
    target.addEventListener('drop', async (e) => {
      const file = e.dataTransfer && e.dataTransfer.files[0];
      if (state.mode !== 'polygon' || !file) return;
      e.preventDefault();
      useOutline(await file.text(), file.name);
    });
  }
}

// An outline typed, pasted or dropped: a JSON list of [x, y] pairs, or any polygon file
// `forceclosure plan` reads (SVG, GeoJSON, WKT, `{"vertices": ...}`), by the same reader
// (`forceclosure_report::outline`: the format by the file's extension, else by the
// text); what it removed is said under the box.
function useOutline(text, name) {
  try {
    let list = null;
    try { list = JSON.parse(text); } catch (e) { list = null; }
    let vertices; let notes = [];
    if (Array.isArray(list)) {
      if (!list.every((p) => Array.isArray(p) && p.length === 2)) throw new Error('expected a list of [x, y] pairs');
      fc.checkPolygon(new Float64Array(list.flat()));
      vertices = list;
    } else {
      ({ vertices, notes } = JSON.parse(fc.readOutline(text, name)));
    }
    $('error').textContent = '';
    $('outline-notes').textContent = notes.join('; ');
    setPolygon(vertices);
  } catch (e) {
    $('error').textContent = `vertices: ${e.message || e}`;
  }
}
