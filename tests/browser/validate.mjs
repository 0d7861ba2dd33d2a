#!/usr/bin/env node
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The Khronos glTF validator (npm gltf-validator) on .glb/.gltf files: fails when any report
// has an error; warnings, infos and hints are printed but allowed.
//
//   node tests/browser/validate.mjs [--min-files N] FILE_OR_DIR...
//       validates the files given and the .glb/.gltf files directly inside the folders given
//   node tests/browser/validate.mjs --meshpress BIN --corpus SHARED/corpus/ogre --out DIR
//       [--meshes a.mesh,b.mesh,...]
//       first publishes each corpus mesh twice (Draco and --no-draco) into DIR, then
//       validates exactly those files and compares the validator's triangle count with the
//       publish report
//
// It fails too when fewer files than expected were validated (at least one; with --min-files
// at least N; when publishing, all of them), so that it never passes having checked nothing.
// Exit status: 0 all valid, 1 an error or a missing file, 2 bad usage.

import fs from 'node:fs';
import path from 'node:path';
import { CORPUS_MESHES, parseOptions, publish, requireFromViewer, stem } from './common.mjs';

const USAGE = 'usage: node tests/browser/validate.mjs [--min-files N] FILE_OR_DIR...\n' +
  '       node tests/browser/validate.mjs --meshpress BIN --corpus DIR --out DIR ' +
  '[--meshes a.mesh,...]';
const SEVERITY = ['error', 'warning', 'info', 'hint'];
const SHOWN_PER_CODE = 5;

// The files to validate: the files named, and the .glb/.gltf files inside the folders named.
function collect(paths) {
  const files = [];
  for (const p of paths) {
    const stat = fs.statSync(p, { throwIfNoEntry: false });
    if (!stat) throw new Error(`no such file or folder: ${p}`);
    if (stat.isDirectory()) {
      for (const name of fs.readdirSync(p).sort()) {
        if (/\.(glb|gltf)$/i.test(name)) files.push(path.join(p, name));
      }
    } else {
      files.push(p);
    }
  }
  return files;
}

// Validates one file; prints its issues; resolves the validator's report.
async function validate(validator, file) {
  const bytes = new Uint8Array(fs.readFileSync(file));
  const report = await validator.validateBytes(bytes, {
    uri: path.basename(file),
    maxIssues: 0, // all of them
    // A .gltf (or a .glb that points outside itself) may name files beside it.
    externalResourceFunction: (uri) => fs.promises.readFile(
      path.resolve(path.dirname(file), decodeURIComponent(uri))),
  });
  const { numErrors, numWarnings, numInfos, numHints, messages, truncated } = report.issues;
  const info = report.info ?? {};
  console.log(`${numErrors ? 'FAIL' : 'ok  '}  ${file}: ${numErrors} errors, ${numWarnings} ` +
    `warnings, ${numInfos} infos, ${numHints} hints; ${info.drawCallCount ?? '?'} draw calls, ` +
    `${info.totalTriangleCount ?? '?'} triangles, ${info.totalVertexCount ?? '?'} vertices` +
    `${info.extensionsUsed?.length ? `; extensions ${info.extensionsUsed.join(' ')}` : ''}`);
  // Every kind of issue, its first few instances and how many more there are.
  const shown = new Map();
  for (const m of messages) {
    const n = (shown.get(m.code) ?? 0) + 1;
    shown.set(m.code, n);
    if (n > SHOWN_PER_CODE) continue;
    const where = `${m.pointer ? ` (${m.pointer})` : ''}` +
      `${m.offset !== undefined ? ` (offset ${m.offset})` : ''}`;
    console.log(`        ${SEVERITY[m.severity] ?? m.severity} ${m.code}: ${m.message}${where}`);
  }
  for (const [code, n] of shown) {
    if (n > SHOWN_PER_CODE) console.log(`        ... ${n - SHOWN_PER_CODE} more ${code}`);
  }
  if (truncated) console.log('        (issues truncated)');
  return report;
}

async function main() {
  let parsed;
  try {
    parsed = parseOptions(process.argv.slice(2), {
      meshpress: 'value', corpus: 'value', out: 'value', meshes: 'value', 'min-files': 'value',
      help: 'flag',
    });
  } catch (error) {
    console.error(`${error.message}\n${USAGE}`);
    return 2;
  }
  const { options, positional } = parsed;
  if (options.help) {
    console.log(USAGE);
    return 0;
  }
  const publishing = options.meshpress !== undefined;
  if (publishing ? !(options.corpus && options.out) || positional.length : !positional.length) {
    console.error(USAGE);
    return 2;
  }
  const validator = requireFromViewer('gltf-validator');
  console.log(`gltf-validator ${validator.version()}`);

  const problems = [];
  let files;
  // Per file published: the report's triangle count, to compare with the validator's.
  const expected = new Map();
  let expectedCount = Math.max(1, Number(options['min-files'] ?? 1));
  if (publishing) {
    const binary = path.resolve(options.meshpress);
    const corpus = path.resolve(options.corpus);
    const out = path.resolve(options.out);
    fs.mkdirSync(out, { recursive: true });
    const meshes = options.meshes ? options.meshes.split(',').filter(Boolean) : CORPUS_MESHES;
    expectedCount = meshes.length * 2;
    files = [];
    for (const mesh of meshes) {
      for (const draco of [true, false]) {
        const glb = path.join(out, `${stem(mesh)}${draco ? '' : '.no-draco'}.glb`);
        try {
          const { report } = await publish(binary, path.join(corpus, mesh), glb,
            draco ? [] : ['--no-draco']);
          files.push(glb);
          expected.set(glb, report.triangles);
        } catch (error) {
          problems.push(`publish ${mesh}${draco ? '' : ' --no-draco'} failed`);
          console.log(`FAIL  ${error.message.split('\n').join('\n        ')}`);
        }
      }
    }
  } else {
    try {
      files = collect(positional);
    } catch (error) {
      console.error(error.message);
      return 1;
    }
  }

  let valid = 0;
  let invalid = 0;
  for (const file of files) {
    let report;
    try {
      report = await validate(validator, file);
    } catch (error) {
      // The validator rejects only when it cannot read the input at all.
      console.log(`FAIL  ${file}: the validator could not read it: ${error}`);
      invalid += 1;
      continue;
    }
    let ok = report.issues.numErrors === 0;
    const triangles = report.info?.totalTriangleCount;
    if (expected.has(file) && triangles !== expected.get(file)) {
      console.log(`FAIL  ${file}: the validator counts ${triangles} triangles, the publish ` +
        `report ${expected.get(file)}`);
      ok = false;
    }
    if (ok) valid += 1;
    else invalid += 1;
  }
  if (files.length < expectedCount) {
    problems.push(`validated ${files.length} files, expected ${expectedCount}`);
  }
  for (const p of problems) console.log(`FAIL  ${p}`);
  console.log(`validate: ${valid} passed, ${invalid + problems.length} failed`);
  return invalid === 0 && problems.length === 0 && valid >= expectedCount ? 0 : 1;
}

process.exitCode = await main();
