// The page against the command: every verdict, analysis and region the page shows must be
// what `forceclosure` prints for the same f64 values, bit for bit (the same library, and
// its reported roundings use no platform libm: crates/forceclosure/src/portable.rs).
// Run `bash web/build.sh` and `cargo build --release -p forceclosure-cli` first (CI does
// both), then `npm test`.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { mkdirSync, statSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { gzipSync } from 'node:zlib';
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import {
  open, verdict, screenshot, runCommand, argsOf, resultsDir, webDir,
} from './browser.mjs';

let page; let errors; let close;

before(async () => {
  ({ page, errors, close } = await open());
});

after(async () => {
  await close();
});

const command = () => page.$eval('#command', (e) => e.value);
const analysis = () => page.evaluate(() => window.forceclosurePage.state.analysis);

// `forceclosure check`'s verdict for the page's command line.
function commandVerdict(line) {
  const out = runCommand(argsOf(line));
  if (out.startsWith('force closure')) return 'true';
  if (out.startsWith('not force closure')) return 'false';
  throw new Error(`unexpected output of ${line}: ${out}`);
}

// `forceclosure explain --json` for the page's command line.
function commandExplain(line) {
  const args = argsOf(line);
  assert.equal(args[0], 'check');
  return JSON.parse(runCommand(['explain', '--json', ...args.slice(1)]));
}

async function setGrasp(contacts, mu) {
  await page.evaluate(([c, m]) => window.forceclosurePage.setGrasp(c, m), [contacts, mu]);
}

// The screen position of a world point in the primal plane.
async function screenOf(world) {
  return page.evaluate(([x, y]) => {
    const svg = document.getElementById('primal');
    const [u, v] = window.forceclosurePage.state.view.to([x, y]);
    const p = svg.createSVGPoint();
    p.x = u; p.y = v;
    const q = p.matrixTransform(svg.getScreenCTM());
    return [q.x, q.y];
  }, world);
}

test('the page loads with no console errors and reports its size and time to first verdict', async () => {
  assert.deepEqual(errors, [], `console errors: ${errors.join('\n')}`);
  const metrics = await page.evaluate(() => {
    const wasm = performance.getEntriesByType('resource').find((r) => r.name.endsWith('.wasm'));
    return {
      first_verdict_ms: window.__firstVerdictMs,
      wasm_init_ms: window.__wasmInitMs,
      wasm_fetch_ms: wasm ? wasm.duration : null,
      wasm_transfer_bytes: wasm ? wasm.encodedBodySize : null,
    };
  });
  const module = join(webDir, 'pkg/forceclosure_wasm_bg.wasm');
  const bytes = statSync(module).size;
  assert.equal(metrics.wasm_transfer_bytes, bytes, 'the page loaded the built module');
  assert.ok(metrics.first_verdict_ms > 0);
  const gzipped = gzipSync(readFileSync(module), { level: 9 }).length;
  const report = { wasm_bytes: bytes, wasm_gzip_bytes: gzipped, ...metrics };
  mkdirSync(resultsDir, { recursive: true });
  writeFileSync(join(resultsDir, 'metrics.json'), `${JSON.stringify(report, null, 2)}\n`);
  console.log(`wasm module ${bytes} bytes (${gzipped} gzipped); first verdict ${metrics.first_verdict_ms.toFixed(1)} ms after navigation start (module init ${metrics.wasm_init_ms.toFixed(1)} ms)`);
});

test("the default grasp's verdict and whole analysis equal the command's", async () => {
  const line = await command();
  assert.match(line, /^forceclosure check --mu \S+( --contact=\S+){3}$/);
  assert.equal(await verdict(page), commandVerdict(line));
  assert.equal(await verdict(page), 'true', 'the default grasp is force closure');
  const fromPage = await analysis();
  const fromCommand = commandExplain(line);
  // Same f64 inputs, same library: the same JSON, witness and dual points included.
  assert.deepEqual(fromPage, fromCommand);
  assert.equal(fromPage.section_v.outcome, 'not_needed');
  // The bindings' single answers are the analysis's parts.
  const parts = await page.evaluate(() => {
    const { wasm, state } = window.forceclosurePage;
    const c = new Float64Array(state.contacts.flat());
    const mu = new Float64Array([state.mu]);
    return { min_mu: JSON.parse(wasm.minFriction(c, mu)), quality: JSON.parse(wasm.quality(c, mu)), verdict: wasm.isForceClosure(c, mu) };
  });
  assert.deepEqual(parts.min_mu, fromPage.min_mu);
  assert.deepEqual(parts.quality, fromPage.quality);
  assert.equal(parts.verdict, fromPage.force_closure);
  await screenshot(page, 'force-closure');
});

test('dragging a contact with the mouse across a known boundary flips the verdict', async () => {
  // Two opposed fingers, mu = 0.2: force closure while the line between the contacts stays
  // inside both cones, |y| / 2 < 0.2, so the boundary is at y = 0.4. The command says so:
  const pinch = (y) => `forceclosure check --mu 0.2 --contact=-1,0,1,0 --contact=1,${y},-1,0`;
  assert.equal(commandVerdict(pinch(0.39)), 'true');
  assert.equal(commandVerdict(pinch(0.41)), 'false');
  await setGrasp([[-1, 0, 1, 0], [1, 0, -1, 0]], 0.2);
  assert.equal(await verdict(page), 'true');
  const handle = page.locator('#primal .contact-handle[data-index="1"]');
  const box = await handle.boundingBox();
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await page.mouse.down();
  const seen = [];
  for (const y of [0.1, 0.2, 0.3, 0.35, 0.45, 0.5, 0.6, 0.8]) {
    const [u, v] = await screenOf([1, y]);
    await page.mouse.move(u, v, { steps: 2 });
    const c = await page.evaluate(() => window.forceclosurePage.state.contacts[1]);
    seen.push([c[1], await verdict(page)]);
  }
  await page.mouse.up();
  // Every position the drag passed through: the page's verdict is the command's, and it is
  // force closure exactly below the boundary.
  for (const [y, v] of seen) {
    assert.equal(v, String(Math.abs(y) < 0.4), `verdict at y = ${y}`);
  }
  assert.ok(seen.some(([, v]) => v === 'true') && seen.some(([, v]) => v === 'false'), 'the drag crossed the boundary');
  const line = await command();
  assert.equal(commandVerdict(line), 'false');
  assert.deepEqual(await analysis(), commandExplain(line));
  assert.equal((await analysis()).witness.kind, 'unresisted_wrench');
  await screenshot(page, 'not-force-closure');
});

test("the mu slider crosses the grasp's mu* where the command says", async () => {
  const grasp = [[2.5, 1.0, -1.0, 0.3], [0.5, 2.0, 0.4, -1.0], [0.6, -0.3, 0.3, 1.0]];
  await setGrasp(grasp, 0.3);
  const star = commandExplain(await command()).min_mu;
  assert.equal(star.question, 'shared_mu');
  const { lower, upper } = star;
  assert.ok(lower > 0 && upper > lower);
  const shown = await page.$eval('#mu-star', (e) => [e.dataset.lower, e.dataset.upper]);
  assert.ok(Object.is(Number(shown[0]), lower) && Object.is(Number(shown[1]), upper), `the page shows ${shown}`);
  // Sweep the slider from 0 to 0.3 by its own keyboard steps (0.001): force closure
  // exactly from the first value at or above upper.
  const slider = page.locator('#mu-slider');
  await slider.fill('0');
  await slider.focus();
  let flips = 0; let previous = null; let checked = 0;
  for (let k = 0; k <= 300; k += 1) {
    const mu = await page.evaluate(() => window.forceclosurePage.state.mu);
    const v = await verdict(page);
    assert.equal(v, String(mu >= upper), `slider at mu = ${mu}`);
    if (previous !== null && v !== previous) flips += 1;
    previous = v; checked += 1;
    await page.keyboard.press('ArrowRight');
  }
  assert.equal(flips, 1, 'one crossing');
  assert.equal(checked, 301);
  // The numeric field takes the bracket's two f64 values themselves.
  const field = page.locator('#mu');
  await field.fill(String(lower));
  await field.press('Enter');
  assert.equal(await verdict(page), 'false', `not force closure at mu = ${lower}`);
  await field.fill(String(upper));
  await field.press('Enter');
  assert.equal(await verdict(page), 'true', `force closure at mu = ${upper}`);
  assert.equal(commandVerdict(await command()), 'true');
});

test('typed coordinates round-trip exactly, and bad ones are named and refused', async () => {
  await setGrasp([[2.5, 1.0, -1.0, 0.3], [0.5, 2.0, 0.4, -1.0], [0.6, -0.3, 0.3, 1.0]], 0.3);
  const typed = {
    'contact 1 x': '0.1',
    'contact 1 y': '0.30000000000000004',
    'contact 2 x': '1.0000000000000002',
    'contact 2 nx': '-2.5e-3',
    'contact 3 y': '-123456.78901234567',
    'contact 3 ny': '4.9406564584124654e-324',
  };
  for (const [name, text] of Object.entries(typed)) {
    const input = page.locator(`input[name="${name}"]`);
    await input.fill(text);
    await input.press('Enter');
  }
  await page.locator('#fit').click();
  const contacts = await page.evaluate(() => window.forceclosurePage.state.contacts);
  const fields = ['x', 'y', 'nx', 'ny'];
  for (const [name, text] of Object.entries(typed)) {
    const [, i, field] = name.split(' ');
    const value = contacts[Number(i) - 1][fields.indexOf(field)];
    // Node's parser and the library's (Rust's) both round correctly: the same f64.
    assert.ok(Object.is(value, Number(text)), `${name}: ${text} became ${value}`);
    const shown = await page.locator(`input[name="${name}"]`).inputValue();
    assert.ok(Object.is(Number(shown), value), `${name} shows ${shown}`);
  }
  // The command reads back the same bits: its explanation is the page's.
  const line = await command();
  const fromCommand = commandExplain(line);
  fromCommand.contacts.forEach((c, i) => {
    const [x, y, nx, ny] = contacts[i];
    assert.ok(Object.is(c.p[0], x) && Object.is(c.p[1], y), `contact ${i + 1} point`);
    assert.ok(Object.is(c.n[0], nx) && Object.is(c.n[1], ny), `contact ${i + 1} normal`);
  });
  assert.deepEqual(await analysis(), fromCommand);
  // Bad input: named, refused, the last good value kept.
  const before = await command();
  const bad = page.locator('input[name="contact 2 y"]');
  await bad.fill('two');
  await bad.press('Enter');
  assert.match(await page.$eval('#error', (e) => e.textContent), /contact 2 y: "two" is not a number/);
  assert.equal(await command(), before);
  await bad.fill('NaN');
  await bad.press('Enter');
  assert.match(await page.$eval('#error', (e) => e.textContent), /contact 2, point y \(p2y\): is NaN/);
  assert.equal(await page.$eval('#verdict', (e) => e.dataset.forceClosure), '');
  await bad.fill('2');
  await bad.press('Enter');
  assert.equal(await page.$eval('#error', (e) => e.textContent), '');
});

test('a contact moves and turns from the keyboard', async () => {
  await setGrasp([[-1, 0, 1, 0], [1, 0, -1, 0]], 0.2);
  const handle = page.locator('#primal .contact-handle[data-index="1"]');
  await handle.focus();
  for (let k = 0; k < 5; k += 1) await page.keyboard.press('ArrowUp');
  const moved = await page.evaluate(() => window.forceclosurePage.state.contacts[1]);
  assert.ok(moved[1] > 0, 'the contact moved up');
  assert.equal(await page.evaluate(() => document.activeElement.dataset.index), '1', 'focus stays on the contact');
  await page.keyboard.press(']');
  const turned = await page.evaluate(() => window.forceclosurePage.state.contacts[1]);
  assert.notEqual(turned[3], moved[3], 'the normal turned');
  assert.equal(await verdict(page), commandVerdict(await command()));
});

test("dragging a normal's handle turns the normal", async () => {
  await setGrasp([[-1, 0, 1, 0], [1, 0, -1, 0]], 0.2);
  assert.equal(await verdict(page), 'true');
  const handle = page.locator('#primal .normal-handle[data-index="0"]');
  const box = await handle.boundingBox();
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await page.mouse.down();
  // Round to straight up from contact 1: its force can no longer push along the pinch.
  const [u, v] = await screenOf([-1, 0.5]);
  await page.mouse.move(u, v, { steps: 6 });
  await page.mouse.up();
  const [x, y, nx, ny] = await page.evaluate(() => window.forceclosurePage.state.contacts[0]);
  assert.deepEqual([x, y], [-1, 0], 'the contact stayed');
  assert.ok(ny > 0 && Math.abs(nx) < 0.05 * ny, `the normal points up (${nx}, ${ny})`);
  assert.equal(await verdict(page), 'false');
  assert.equal(commandVerdict(await command()), 'false');
});

test('a Section V case: the origin inside a cone moves, as the command says', async () => {
  const around = [[1, 0, -1, 0], [-0.5, 0.9, 0.5, -0.9], [-0.5, -0.9, 0.5, 0.9]];
  await setGrasp(around, 0.3);
  const a = await analysis();
  assert.equal(a.section_v.outcome, 'moved');
  assert.deepEqual(a, commandExplain(await command()));
  assert.equal(await page.locator('#primal .moved-origin').count(), 1);
  assert.match(await page.$eval('#section-v', (e) => e.textContent), /moved/);
  await screenshot(page, 'section-v');
});

test('contacts can be added and removed, and any number of them is decided', async () => {
  await setGrasp([[-1, 0, 1, 0], [1, 0, -1, 0]], 0.2);
  await page.locator('#add-contact').click();
  await page.locator('#add-contact').click();
  assert.equal(await page.locator('#contacts tbody tr').count(), 4);
  let line = await command();
  assert.equal((line.match(/--contact=/g) || []).length, 4);
  assert.equal(await verdict(page), commandVerdict(line));
  assert.deepEqual(await analysis(), commandExplain(line));
  await page.locator('button[aria-label="remove contact 1"]').click();
  line = await command();
  assert.equal((line.match(/--contact=/g) || []).length, 3);
  assert.equal(await verdict(page), commandVerdict(line));
});

// The page's polygon as a file for the command.
function polygonFile(vertices) {
  const dir = join(tmpdir(), `fc-web-${process.pid}`);
  mkdirSync(dir, { recursive: true });
  const file = join(dir, 'polygon.json');
  writeFileSync(file, JSON.stringify({ vertices }));
  return file;
}

// `forceclosure plan` on the page's polygon, as JSON objects.
function commandPlan(vertices, args) {
  return runCommand(['plan', polygonFile(vertices), ...args]).trim().split('\n').map((l) => JSON.parse(l));
}

test("polygon mode shows the planner's regions, equal to `forceclosure plan`'s", async () => {
  await page.locator('input[name="mode"][value="polygon"]').check();
  for (const shape of ['triangle', 'square', 'hexagon', 'ell']) {
    await page.locator('#polygon-select').selectOption(shape);
    const s = await page.evaluate(() => {
      const st = window.forceclosurePage.state;
      return { vertices: st.vertices, edges: st.fingers.map((f) => f.edge), plan: st.plan, bits: st.bits, mu: st.mu };
    });
    const [expected] = commandPlan(s.vertices, ['--mu', String(s.mu), '--edges', s.edges.join(','), '--bits', String(s.bits)]);
    assert.deepEqual(s.plan, expected, `${shape}: the tuple ${s.edges}`);
    // What the table shows is that plan's region.
    if (expected.icr) {
      const rows = await page.$$eval('#icr-table tbody tr', (trs) => trs.map((tr) => [...tr.cells].map((c) => c.textContent)));
      rows.forEach((r, i) => {
        assert.ok(Object.is(Number(r[3]), expected.icr.lower[i]) && Object.is(Number(r[4]), expected.icr.upper[i]), `${shape} finger ${i + 1}`);
      });
      assert.equal(await page.locator('#primal .icr').count(), s.edges.length);
    }
    // The sentence under the table is the report's wording of that row.
    const summary = await page.$eval('#plan-summary', (e) => e.textContent);
    assert.match(summary, expected.icr ? /^Widest certified region on the 2\^-\d+ grid: width / : /^(No force-closure grasp|Force-closure grasps exist)/, shape);
    // The widest region of all tuples is `plan --rank`'s first row; its centre holds.
    await page.locator('#best').click();
    const best = await page.evaluate(() => window.forceclosurePage.state.plan);
    const [first] = commandPlan(s.vertices, ['--mu', String(s.mu), '--fingers', '3', '--bits', String(s.bits), '--rank']);
    assert.deepEqual(best, first, `${shape}: the widest tuple`);
    assert.equal(await verdict(page), 'true', `${shape}: the region's centre is force closure`);
    if (shape === 'triangle') await screenshot(page, 'polygon');
  }
  // From the keyboard: a focused finger steps 1/64 along its edge, into the next edge
  // past its end.
  await page.evaluate(() => window.forceclosurePage.setFingers([{ edge: 0, s: 0.5 }, { edge: 1, s: 0.5 }, { edge: 2, s: 62 / 64 }]));
  await page.locator('#primal .contact-handle[data-index="0"]').focus();
  await page.keyboard.press('ArrowRight');
  await page.locator('#primal .contact-handle[data-index="2"]').focus();
  await page.keyboard.press('ArrowRight');
  await page.keyboard.press('ArrowRight');
  await page.keyboard.press('ArrowRight');
  const stepped = await page.evaluate(() => window.forceclosurePage.state.fingers);
  assert.deepEqual(stepped[0], { edge: 0, s: 0.5 + 1 / 64 });
  assert.deepEqual(stepped[2], { edge: 3, s: 1 / 64 }, 'past the end of edge 2, onto edge 3');
  // A finger dragged off its region, along the boundary, to another edge.
  await page.locator('#polygon-select').selectOption('square');
  await page.evaluate(() => window.forceclosurePage.setFingers([{ edge: 0, s: 0.5 }, { edge: 2, s: 0.5 }, { edge: 1, s: 0.5 }]));
  const before = await page.evaluate(() => window.forceclosurePage.state.plan.edges);
  const finger = page.locator('#primal .contact-handle[data-index="2"]');
  const box = await finger.boundingBox();
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await page.mouse.down();
  const [u, v] = await screenOf([0.0, 1.5]);
  await page.mouse.move(u, v, { steps: 8 });
  await page.mouse.up();
  const after = await page.evaluate(() => window.forceclosurePage.state);
  assert.equal(after.fingers[2].edge, 3, 'the finger slid onto the left edge');
  assert.notDeepEqual(after.plan.edges, before);
  const [expected] = commandPlan(after.vertices, ['--mu', String(after.mu), '--edges', after.fingers.map((f) => f.edge).join(','), '--bits', String(after.bits)]);
  assert.deepEqual(after.plan, expected, 'after the drag');
});

test("polygon mode finds finger gaits equal to `forceclosure gait`'s, and steps through them", async () => {
  await page.locator('input[name="mode"][value="polygon"]').check();
  await page.locator('#polygon-select').selectOption('square');
  await page.locator('#finger-count').selectOption('2');
  await page.locator('#bits').fill('3');
  await page.locator('#bits').press('Enter');
  await page.locator('#mu').fill('1.2');
  await page.locator('#mu').press('Enter');
  // Start: the pinch the page places (edges 0 and 2, middles); goal: edges 1 and 3.
  await page.locator('#gait-start').click();
  await page.evaluate(() => window.forceclosurePage.setFingers([{ edge: 1, s: 0.5 }, { edge: 3, s: 0.5 }]));
  await page.locator('#gait-goal').click();
  await page.locator('#gait-find').click();
  const s = await page.evaluate(() => {
    const st = window.forceclosurePage.state;
    return { vertices: st.vertices, gait: st.gait, start: st.gaitStart, goal: st.gaitGoal };
  });
  assert.deepEqual(s.start, [{ edge: 0, s: 0.5 }, { edge: 2, s: 0.5 }]);
  const expected = JSON.parse(runCommand(['gait', polygonFile(s.vertices), '--mu', '1.2', '--hold', '2', '--bits', '3', '--from', '0:0.5,2:0.5', '--to', '1:0.5,3:0.5']));
  assert.equal(expected.found, true);
  assert.deepEqual(s.gait, expected);
  // The page's own gait line is that command.
  const line = (await page.$eval('#plan-command', (e) => e.value)).split('\n')[1];
  assert.equal(line, 'forceclosure gait polygon.json --mu 1.2 --hold 2 --bits 3 --from 0:0.5,2:0.5 --to 1:0.5,3:0.5');
  // Every grasp held on the way: the page's exact verdict on the edges is force closure,
  // with the fingers the gait says.
  assert.equal(await page.locator('#gait-steps li').count(), expected.steps.length + 1);
  for (let i = 0; i <= expected.steps.length; i += 1) {
    const held = expected.grasps[i].filter((f) => f !== null);
    const shown = await page.evaluate(() => window.forceclosurePage.state.fingers);
    const labels = expected.grasps[i].flatMap((f, label) => (f === null ? [] : [label]));
    assert.deepEqual(shown, held.map((f, k) => ({ edge: f.edge, s: f.s, label: labels[k] })), `step ${i}`);
    assert.equal(await verdict(page), 'true', `grasp ${i} holds`);
    assert.equal(await page.locator('#primal .contact-handle').count(), held.length);
    if (i === 1) await screenshot(page, 'gait');
    if (i < expected.steps.length) await page.locator('#gait-next').click();
  }
  assert.ok(await page.locator('#gait-next').isDisabled());
  // No gait: mu 0.5 leaves bottom-top and left-right unconnected; the page says why.
  await page.locator('#mu').fill('0.5');
  await page.locator('#mu').press('Enter');
  await page.locator('#gait-find').click();
  assert.equal(await page.evaluate(() => window.forceclosurePage.state.gait.reason), 'not_connected');
  assert.match(await page.$eval('#gait-summary', (e) => e.textContent), /No gait: the goal is not reachable/);
});

test('an outline dropped or pasted on the page is read as `forceclosure plan` reads the file', async () => {
  await page.locator('input[name="mode"][value="polygon"]').check();
  await page.locator('#finger-count').selectOption('3');
  await page.locator('#mu').fill('0.5');
  await page.locator('#mu').press('Enter');
  const dir = join(tmpdir(), `fc-web-${process.pid}`);
  mkdirSync(dir, { recursive: true });
  const planOf = (file, s) => JSON.parse(runCommand(['plan', file, '--mu', String(s.mu), '--edges', s.edges.join(','), '--bits', String(s.bits)]));
  const shown = () => page.evaluate(() => {
    const st = window.forceclosurePage.state;
    return { vertices: st.vertices, edges: st.fingers.map((f) => f.edge), plan: st.plan, bits: st.bits, mu: st.mu };
  });
  // The L-shape as a drawing tool writes it: a group's transform, relative commands, a
  // straight run along the bottom; dropped as a file on the vertices box.
  const svg = '<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 10 10"><g transform="translate(1 2)"><path d="m 0 0 h 2 h 2 v 1 h -3 v 3 h -1 z"/></g></svg>';
  const svgFile = join(dir, 'l.svg');
  writeFileSync(svgFile, svg);
  await page.evaluate((text) => {
    const dt = new DataTransfer();
    dt.items.add(new File([text], 'l.svg', { type: 'image/svg+xml' }));
    document.getElementById('polygon-json').dispatchEvent(new DragEvent('drop', { dataTransfer: dt, bubbles: true, cancelable: true }));
  }, svg);
  await page.waitForFunction(() => window.forceclosurePage.state.vertices.length === 6);
  let s = await shown();
  assert.deepEqual(s.vertices, [[1, 2], [5, 2], [5, 3], [2, 3], [2, 6], [1, 6]]);
  assert.deepEqual(s.plan, planOf(svgFile, s), 'the dropped drawing plans as the command plans the file');
  const notes = await page.$eval('#outline-notes', (e) => e.textContent);
  assert.match(notes, /vertex 1 lies on the straight edge between its neighbours: merged/);
  assert.match(notes, /planning on 6 vertices, the file's vertices 0, 2-6/);
  // A triangle as shapely's to_geojson writes it, pasted.
  const geojson = '{"type":"Polygon","coordinates":[[[0.0,0.0],[3.0,0.0],[0.0,4.0],[0.0,0.0]]]}';
  const geoFile = join(dir, 'triangle.geojson');
  writeFileSync(geoFile, geojson);
  await page.locator('#polygon-json').fill(geojson);
  await page.locator('#polygon-json').dispatchEvent('paste');
  await page.waitForFunction(() => window.forceclosurePage.state.vertices.length === 3);
  s = await shown();
  assert.deepEqual(s.vertices, [[0, 0], [3, 0], [0, 4]]);
  assert.deepEqual(s.plan, planOf(geoFile, s));
  assert.equal(await page.$eval('#error', (e) => e.textContent), '');
  // A curve and a self-intersecting ring are refused as the command refuses them.
  const curve = '<svg xmlns="http://www.w3.org/2000/svg">\n<path d="M 0 0 L 4 0 C 5 1 5 3 4 4 L 0 4 Z"/></svg>';
  await page.locator('#polygon-json').fill(curve);
  await page.locator('#apply-polygon').click();
  assert.match(await page.$eval('#error', (e) => e.textContent), /^vertices: pasted outline: line 2: <path>: path segment 3 is a cubic curve/);
  await page.locator('#polygon-json').fill('POLYGON ((0 0, 1 1, 1 0, 0 1, 0 0))');
  await page.locator('#apply-polygon').click();
  assert.match(await page.$eval('#error', (e) => e.textContent), /edges 0 and 2 intersect/);
  assert.deepEqual((await shown()).vertices, [[0, 0], [3, 0], [0, 4]], 'a refused outline changes nothing');
});

test('the page is readable on a phone-sized viewport', async () => {
  const phone = await open({ viewport: { width: 390, height: 844 } });
  try {
    assert.deepEqual(phone.errors, []);
    const overflow = await phone.page.evaluate(() => document.documentElement.scrollWidth - window.innerWidth);
    assert.ok(overflow <= 0, `no horizontal scrolling (overflow ${overflow}px)`);
    const widths = await phone.page.evaluate(() => ['primal', 'dual'].map((id) => document.getElementById(id).getBoundingClientRect().width));
    for (const w of widths) assert.ok(w >= 300, `each plane at least 300 px wide (${w})`);
    await screenshot(phone.page, 'phone');
  } finally {
    await phone.close();
  }
});
