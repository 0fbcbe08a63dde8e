// Shared by the browser tests: the page served on a free port, Debian's Chromium driven by
// playwright-core, the page's console errors collected, and the command to compare with.
import { chromium } from 'playwright-core';
import { execFileSync } from 'node:child_process';
import { existsSync, mkdirSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { serve } from '../serve.mjs';

export const webDir = fileURLToPath(new URL('..', import.meta.url));
export const repoDir = fileURLToPath(new URL('../..', import.meta.url));
export const shotsDir = `${webDir}screenshots/`;
export const resultsDir = `${webDir}test-results/`;

// The command the page must agree with: FORCECLOSURE_BIN, or the workspace's release build.
export function forceclosureBin() {
  const bin = process.env.FORCECLOSURE_BIN || `${repoDir}target/release/forceclosure`;
  if (!existsSync(bin)) {
    throw new Error(`${bin} not found: build it with \`cargo build --release -p forceclosure-cli\` or set FORCECLOSURE_BIN`);
  }
  return bin;
}

export function runCommand(args, input) {
  return execFileSync(forceclosureBin(), args, { encoding: 'utf8', input });
}

// The page's command line as the argument list it stands for (the page writes no quotes).
export function argsOf(line) {
  const words = line.trim().split(/\s+/);
  if (words[0] !== 'forceclosure') throw new Error(`not a forceclosure command: ${line}`);
  return words.slice(1);
}

export async function open({ viewport = { width: 1280, height: 800 } } = {}) {
  if (!existsSync(`${webDir}pkg/forceclosure_wasm_bg.wasm`)) {
    throw new Error('web/pkg is missing: run `bash web/build.sh` (or `npm run build` in web/) first');
  }
  const server = await serve(0);
  const browser = await chromium.launch({
    executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
    args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-background-networking',
      '--disable-component-update', '--no-first-run', '--disable-quic', '--disable-sync'],
  });
  const page = await browser.newPage({ viewport });
  const errors = [];
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  page.on('pageerror', (e) => errors.push(String(e)));
  const url = `http://127.0.0.1:${server.address().port}/`;
  await page.goto(url);
  await page.waitForFunction(() => window.__firstVerdictMs !== undefined, null, { timeout: 20000 });
  const close = async () => { await browser.close(); server.close(); };
  return { page, errors, close, url, server };
}

export async function verdict(page) {
  return page.$eval('#verdict', (e) => e.dataset.forceClosure);
}

export async function screenshot(page, name) {
  mkdirSync(shotsDir, { recursive: true });
  await page.screenshot({ path: `${shotsDir}${name}.png`, fullPage: true });
}
