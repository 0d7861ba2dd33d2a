#!/usr/bin/env node
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Browser test of `meshpress publish`: publishes corpus meshes to .glb (Draco, and one with
// --no-draco), loads each in tools/viewer in Debian's headless Chromium (playwright-core),
// and checks that what three.js loaded (triangles, material names, per-mesh names and
// triangle counts) equals the publish report; saves a screenshot per file into OUT and
// checks it shows something; loads two files side by side once.
//
//   node tests/browser/browser_test.mjs --meshpress BIN --corpus SHARED/corpus/ogre --out DIR
//        [--meshes a.mesh,b.mesh,...] [--verbose: print what every page logged]
//
// Exit status: 0 when every check passed, 1 when one failed, 2 when the test could not run.

import fs from 'node:fs';
import path from 'node:path';
import {
  CORPUS_MESHES, EXPECTED_WARNINGS, NO_DRACO_MESH, VIEWER_DIR, checkPublishedFile, parseOptions,
  publish, requireFromViewer, stem,
} from './common.mjs';
import { startServer, waitUntilAnswers } from './static_server.mjs';

const USAGE = 'usage: node tests/browser/browser_test.mjs --meshpress BIN --corpus DIR ' +
  '--out DIR [--meshes a.mesh,b.mesh,...] [--verbose]';

const CHROMIUM = '/usr/bin/chromium';
const CHROMIUM_ARGS = [
  '--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
  '--disable-background-networking', '--disable-component-update', '--disable-sync',
];
// Software WebGL (SwiftShader) on 2 cores: generous, but bounded.
const PAGE_TIMEOUT_MS = 180_000;
// The viewer's background colour (tools/viewer/viewer.js), and how a screenshot region must
// differ from it: a share of the pixels, in more than a few colours (shading).
const BACKGROUND = [0x1e, 0x22, 0x28];
const MIN_FOREGROUND = 0.005;
const MIN_COLOURS = 8;
// The viewer's label sits at the top left: the pixel check skips that band.
const LABEL_BAND = 64;

// Runs in the page: decodes a PNG screenshot with the browser's own decoder and, for each of
// `regions` side-by-side columns, the share of pixels that are not the background colour
// and the number of distinct colours (5 bits a channel).
async function pixelStats({ base64, regions, background, skipTop }) {
  const bytes = Uint8Array.from(atob(base64), (c) => c.charCodeAt(0));
  const bitmap = await createImageBitmap(new Blob([bytes], { type: 'image/png' }));
  const canvas = new OffscreenCanvas(bitmap.width, bitmap.height);
  const context = canvas.getContext('2d');
  context.drawImage(bitmap, 0, 0);
  const { data, width, height } = context.getImageData(0, 0, bitmap.width, bitmap.height);
  const stats = [];
  for (let r = 0; r < regions; r++) {
    // A few pixels in from each edge: the border between two views is not a region's.
    const x0 = Math.floor((r * width) / regions) + 4;
    const x1 = Math.floor(((r + 1) * width) / regions) - 4;
    const colours = new Set();
    let foreground = 0;
    let total = 0;
    for (let y = skipTop; y < height; y++) {
      for (let x = x0; x < x1; x++) {
        const i = (y * width + x) * 4;
        const distance = Math.abs(data[i] - background[0]) + Math.abs(data[i + 1] - background[1]) +
          Math.abs(data[i + 2] - background[2]);
        if (distance > 24) foreground += 1;
        total += 1;
        colours.add(((data[i] >> 3) << 10) | ((data[i + 1] >> 3) << 5) | (data[i + 2] >> 3));
      }
    }
    stats.push({ foreground: foreground / total, colours: colours.size });
  }
  return { width, height, regions: stats };
}

// Opens the viewer on the given URLs (one or two), waits for its title, and returns the
// title, window.meshpressResult, the screenshot's pixel statistics and what the page logged.
async function viewInBrowser(context, base, urls, screenshotPath) {
  const page = await context.newPage();
  const log = [];
  page.on('console', (m) => {
    // SwiftShader's performance notes ('GL Driver Message ... GPU stall due to ReadPixels')
    // are no finding about the file.
    const kind = m.type();
    if ((kind === 'error' || kind === 'warning') && !m.text().includes('GL Driver Message')) {
      log.push(`console.${kind}: ${m.text()}`);
    }
  });
  page.on('pageerror', (error) => log.push(`page error: ${error.message}`));
  page.on('requestfailed', (r) => {
    log.push(`request failed: ${r.url()} (${r.failure()?.errorText})`);
  });
  page.on('response', (r) => {
    if (r.status() >= 400) log.push(`HTTP ${r.status()}: ${r.url()}`);
  });
  try {
    await page.setViewportSize({ width: 640 * urls.length, height: 560 });
    const query = urls.map((url, i) => `${'ab'[i]}=${encodeURIComponent(url)}`).join('&');
    await page.goto(`${base}/viewer/index.html?${query}`, { waitUntil: 'load' });
    try {
      await page.waitForFunction(() => /^meshpress-viewer: (ready|error)/.test(document.title),
        null, { timeout: PAGE_TIMEOUT_MS, polling: 200 });
    } catch (error) {
      return { title: await page.title(), timedOut: true, log: [...log] };
    }
    const title = await page.title();
    const result = await page.evaluate(() => window.meshpressResult ?? null);
    const png = await page.screenshot({ path: screenshotPath });
    const pixels = await page.evaluate(pixelStats, {
      base64: png.toString('base64'), regions: urls.length, background: BACKGROUND,
      skipTop: LABEL_BAND,
    });
    // A copy: closing the page aborts what is still open, which is no finding.
    return { title, result, pixels, log: [...log] };
  } finally {
    await page.close();
  }
}

// What the page counted against the report; a list of problems.
function compareWithReport(file, report, { draco }) {
  const problems = [];
  if (file.triangles !== report.triangles) {
    problems.push(`triangles: page ${file.triangles}, report ${report.triangles}`);
  }
  const pageMaterials = [...new Set(file.materials)].sort();
  const reportMaterials = [...new Set(report.materials)].sort();
  if (JSON.stringify(pageMaterials) !== JSON.stringify(reportMaterials)) {
    problems.push(`materials: page ${JSON.stringify(pageMaterials)}, report ` +
      `${JSON.stringify(reportMaterials)}`);
  }
  const pick = (m) => ({ name: m.name, material: m.material, triangles: m.triangles });
  const pageMeshes = file.meshes.map(pick);
  const reportMeshes = report.meshes.map(pick);
  if (JSON.stringify(pageMeshes) !== JSON.stringify(reportMeshes)) {
    const key = (m) => JSON.stringify(m);
    const sameSet = JSON.stringify(pageMeshes.map(key).sort()) ===
      JSON.stringify(reportMeshes.map(key).sort());
    if (sameSet) {
      problems.push('meshes: the same meshes, in a different order: page ' +
        `${pageMeshes.map((m) => m.name).join(', ')}; report ` +
        `${reportMeshes.map((m) => m.name).join(', ')}`);
    } else {
      if (pageMeshes.length !== reportMeshes.length) {
        problems.push(`meshes: page ${pageMeshes.length}, report ${reportMeshes.length}`);
      }
      const n = Math.max(pageMeshes.length, reportMeshes.length);
      for (let i = 0; i < n; i++) {
        if (key(pageMeshes[i]) !== key(reportMeshes[i])) {
          problems.push(`mesh ${i}: page ${key(pageMeshes[i]) ?? 'none'}, report ` +
            `${key(reportMeshes[i]) ?? 'none'}`);
        }
      }
    }
  }
  for (const m of file.meshes) {
    if (m.node !== m.mesh) {
      problems.push(`mesh ${JSON.stringify(m.name)}: glTF node name ${JSON.stringify(m.node)} ` +
        `!= mesh name ${JSON.stringify(m.mesh)}`);
    }
  }
  if (file.nonTriangleObjects) {
    problems.push(`${file.nonTriangleObjects} line or point objects in the scene`);
  }
  if (file.draco !== draco) {
    problems.push(`the page saw ${file.draco ? 'a' : 'no'} Draco-compressed file, expected ` +
      `${draco ? 'Draco' : 'none'}`);
  }
  return problems;
}

// '12.3 % drawn' (each region), for the log.
function drawn(view) {
  const regions = view.pixels?.regions ?? [];
  return regions.map((r) => `${(r.foreground * 100).toFixed(1)} %`).join(' | ') + ' drawn';
}

// The browser side of one case: loads `entries` ({url, report, draco}) and compares.
async function checkInBrowser(context, base, entries, screenshotPath, verbose) {
  const view = await viewInBrowser(context, base, entries.map((e) => e.url), screenshotPath);
  const problems = [];
  if (view.timedOut) {
    problems.push(`the viewer did not finish within ${PAGE_TIMEOUT_MS / 1000} s (title ` +
      `'${view.title}')`);
  } else if (view.title !== 'meshpress-viewer: ready') {
    problems.push(`viewer: ${view.title}`);
  } else if (!view.result || !Array.isArray(view.result.files) ||
             view.result.files.length !== entries.length) {
    problems.push(`viewer: window.meshpressResult has no ${entries.length} files: ` +
      `${JSON.stringify(view.result)?.slice(0, 300)}`);
  } else {
    entries.forEach((entry, i) => {
      const file = view.result.files[i];
      const prefix = entries.length > 1 ? `${'ab'[i]}=${path.basename(entry.url)}: ` : '';
      if (file.url !== entry.url) problems.push(`${prefix}page reports url ${file.url}`);
      for (const p of compareWithReport(file, entry.report, entry)) problems.push(prefix + p);
    });
    // One mesh with and without Draco: the same meshes, materials and triangle counts.
    if (entries.length === 2 && entries[0].mesh === entries[1].mesh) {
      const [a, b] = view.result.files.map((f) => JSON.stringify(
        f.meshes.map((m) => [m.name, m.material, m.triangles])));
      if (a !== b) problems.push(`a and b are one mesh but differ: ${a} vs ${b}`);
    }
    view.pixels.regions.forEach((region, i) => {
      const where = entries.length > 1 ? `screenshot, ${i === 0 ? 'left' : 'right'} half`
        : 'screenshot';
      if (region.foreground < MIN_FOREGROUND || region.colours < MIN_COLOURS) {
        problems.push(`${where} looks empty: ${(region.foreground * 100).toFixed(2)} % of ` +
          `pixels differ from the background, ${region.colours} colours (${screenshotPath})`);
      }
    });
  }
  // What the page logged: shown with the problems, or always under --verbose.
  const notes = view.log.map((l) => `page: ${l}`);
  if (problems.length) problems.push(...notes.map((n) => `  ${n}`));
  return { problems, notes: verbose && !problems.length ? notes : [], view, drawn: drawn(view) };
}

async function main() {
  let parsed;
  try {
    parsed = parseOptions(process.argv.slice(2),
      { meshpress: 'value', corpus: 'value', out: 'value', meshes: 'value', verbose: 'flag',
        help: 'flag' });
  } catch (error) {
    console.error(`${error.message}\n${USAGE}`);
    return 2;
  }
  const { options } = parsed;
  if (options.help) {
    console.log(USAGE);
    return 0;
  }
  if (!options.meshpress || !options.corpus || !options.out) {
    console.error(USAGE);
    return 2;
  }
  const binary = path.resolve(options.meshpress);
  const corpus = path.resolve(options.corpus);
  const out = path.resolve(options.out);
  const meshes = options.meshes ? options.meshes.split(',').filter(Boolean) : CORPUS_MESHES;
  for (const mesh of meshes) {
    if (!fs.existsSync(path.join(corpus, mesh))) {
      console.error(`no corpus mesh ${path.join(corpus, mesh)}`);
      return 2;
    }
  }
  if (!fs.existsSync(CHROMIUM)) {
    console.error(`${CHROMIUM} not found (Debian's chromium package: tools/install-deps.sh)`);
    return 2;
  }
  fs.mkdirSync(out, { recursive: true });
  let chromium;
  try {
    ({ chromium } = requireFromViewer('playwright-core'));
  } catch (error) {
    console.error(error.message);
    return 2;
  }

  let passed = 0;
  let failed = 0;
  const record = (label, problems, notes = []) => {
    if (problems.length === 0) {
      passed += 1;
      console.log(`ok    ${label}`);
      for (const n of notes) console.log(`        ${n.split('\n').join('\n          ')}`);
    } else {
      failed += 1;
      console.log(`FAIL  ${label}`);
      for (const p of problems) console.log(`        ${p.split('\n').join('\n          ')}`);
    }
  };

  const summary = () => {
    console.log(`browser_test: ${passed} passed, ${failed} failed`);
    return failed === 0 && passed > 0 ? 0 : 1;
  };

  // 1. Publish: every mesh with Draco, one also with --no-draco.
  const cases = [];
  const jobs = meshes.map((mesh) => ({ mesh, draco: true }));
  const plainMesh = meshes.includes(NO_DRACO_MESH) ? NO_DRACO_MESH : meshes[0];
  jobs.push({ mesh: plainMesh, draco: false });
  for (const job of jobs) {
    const name = `${stem(job.mesh)}${job.draco ? '' : '.no-draco'}`;
    const label = `publish ${job.mesh}${job.draco ? '' : ' --no-draco'}`;
    const glb = path.join(out, `${name}.glb`);
    let published;
    try {
      published = await publish(binary, path.join(corpus, job.mesh), glb,
        job.draco ? [] : ['--no-draco']);
    } catch (error) {
      record(label, [error.message]);
      continue;
    }
    const problems = checkPublishedFile(glb, published.report, { draco: job.draco });
    const stderr = published.result.stderr.trim();
    if (stderr) console.log(`      ${label}: ${stderr.split('\n').join('\n      ')}`);
    const warning = EXPECTED_WARNINGS.get(job.mesh);
    if (warning && !warning.test(stderr)) {
      problems.push(`expected a warning matching ${warning} on stderr (skinned mesh), got ` +
        `${JSON.stringify(stderr)}`);
    }
    record(`${label}: report and glTF structure (${published.report.triangles} triangles, ` +
      `${published.report.meshes?.length} meshes, ${fs.statSync(glb).size} bytes)`, problems);
    cases.push({ name, mesh: job.mesh, draco: job.draco, url: `/out/${name}.glb`,
      report: published.report });
  }

  // 2. The browser: every published file alone, then two side by side.
  let server;
  let browser;
  try {
    if (cases.length === 0) {
      record('browser', ['nothing was published: no browser check possible']);
      return summary();
    }
    server = await startServer({ '/viewer/': VIEWER_DIR, '/out/': out });
    const base = `http://127.0.0.1:${server.address().port}`;
    await waitUntilAnswers(`${base}/viewer/index.html`);
    browser = await chromium.launch({ executablePath: CHROMIUM, args: CHROMIUM_ARGS,
      headless: true });
    console.log(`      ${base}, Chromium ${browser.version()}`);
    const context = await browser.newContext();
    // Nothing but the test's own server: any other request is refused.
    await context.route('**/*', (route) => (route.request().url().startsWith(`${base}/`)
      ? route.continue() : route.abort('blockedbyclient')));

    for (const c of cases) {
      const screenshot = path.join(out, `${c.name}.png`);
      const { problems, notes, view, drawn: share } = await checkInBrowser(context, base, [c],
        screenshot, options.verbose);
      const file = view.result?.files?.[0];
      const seen = file ? `${file.triangles} triangles, ${file.meshes.length} meshes, ` +
        `${file.materials.length} materials${file.draco ? ', Draco' : ''}` : view.title;
      record(`viewer ${c.name}.glb: ${seen} -> ${path.basename(screenshot)} (${share})`, problems,
        notes);
    }

    // Side by side: the same mesh with and without Draco when both were published.
    const plain = cases.find((c) => !c.draco);
    const pair = [cases.find((c) => c.draco && c.mesh === plain?.mesh) ?? cases[0],
      plain ?? cases[cases.length - 1]];
    const screenshot = path.join(out, 'side-by-side.png');
    const { problems, notes, drawn: share } = await checkInBrowser(context, base, pair,
      screenshot, options.verbose);
    record(`viewer side by side ${pair.map((c) => `${c.name}.glb`).join(' | ')} -> ` +
      `${path.basename(screenshot)} (${share})`, problems, notes);
  } catch (error) {
    record('browser', [error.stack ?? String(error)]);
  } finally {
    if (browser) await browser.close().catch((e) => console.log(`closing Chromium: ${e.message}`));
    if (server) {
      server.closeAllConnections();
      await new Promise((resolve) => server.close(resolve));
    }
  }

  return summary();
}

process.exitCode = await main();
