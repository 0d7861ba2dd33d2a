// SPDX-License-Identifier: GPL-3.0-or-later
//
// What the browser test and the validator test share: the corpus meshes they publish, how
// they run `meshpress publish`, where the viewer's npm packages are, and a GLB JSON reader.

import { spawn } from 'node:child_process';
import { createRequire } from 'node:module';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const here = path.dirname(fileURLToPath(import.meta.url));

// tools/viewer: the viewer's files and its node_modules (npm ci there).
export const VIEWER_DIR = path.resolve(here, '../../tools/viewer');

// Loads an npm package from tools/viewer/node_modules (this folder has none of its own).
export function requireFromViewer(name) {
  const require = createRequire(path.join(VIEWER_DIR, 'package.json'));
  try {
    return require(name);
  } catch (error) {
    throw new Error(`cannot load npm package '${name}' from ${VIEWER_DIR}/node_modules ` +
      `(run tools/install-deps.sh, or npm ci there): ${error.message}`);
  }
}

// Varied corpus meshes: several submeshes, one material shared by two submeshes (ninja),
// skinned (robot, ninja: bone assignments and a skeleton), shared geometry (knot,
// RZR-002), a large one with 18 submeshes (sibenik) and an old v1.40 file (a PCZ room).
export const CORPUS_MESHES = [
  'models_tudorhouse.mesh',
  'models_ninja.mesh',
  'models_robot.mesh',
  'models_sibenik.mesh',
  'models_knot.mesh',
  'models_RZR-002.mesh',
  'PCZAppMedia_ROOM_NX.mesh',
];

// The mesh whose output also goes through `publish --no-draco` in the browser test.
export const NO_DRACO_MESH = 'PCZAppMedia_ROOM_NX.mesh';

// The meshes publish must warn about, and what the warning must mention: robot is skinned
// and the glTF output carries no skeleton. Ninja is skinned too; its messages are printed,
// not asserted.
export const EXPECTED_WARNINGS = new Map([['models_robot.mesh', /warning.*(skin|skeleton|bone)/i]]);

export const DRACO_EXTENSION = 'KHR_draco_mesh_compression';

// --name VALUE options (and bare --flags) into an object; anything else is an error.
export function parseOptions(argv, known) {
  const options = {};
  const positional = [];
  for (let i = 0; i < argv.length; i++) {
    const arg = argv[i];
    if (!arg.startsWith('--')) {
      positional.push(arg);
      continue;
    }
    const name = arg.slice(2);
    if (!(name in known)) throw new Error(`unknown option ${arg}`);
    if (known[name] === 'flag') {
      options[name] = true;
    } else {
      if (i + 1 >= argv.length) throw new Error(`${arg} needs a value`);
      options[name] = argv[++i];
    }
  }
  return { options, positional };
}

// The stem an output file is named by: models_knot.mesh -> models_knot.
export function stem(meshName) {
  return meshName.replace(/\.mesh$/i, '');
}

// Runs a program to its end; resolves {code, signal, stdout, stderr}, never rejects on exit.
export function run(program, args, { timeoutMs = 900_000 } = {}) {
  return new Promise((resolve, reject) => {
    const child = spawn(program, args, { stdio: ['ignore', 'pipe', 'pipe'] });
    let stdout = '';
    let stderr = '';
    child.stdout.on('data', (chunk) => { stdout += chunk; });
    child.stderr.on('data', (chunk) => { stderr += chunk; });
    const timer = setTimeout(() => child.kill('SIGKILL'), timeoutMs);
    child.on('error', (error) => { clearTimeout(timer); reject(error); });
    child.on('close', (code, signal) => {
      clearTimeout(timer);
      resolve({ code, signal, stdout, stderr });
    });
  });
}

// `meshpress publish IN OUT --report R [extra]`. Resolves {glb, reportPath, report, result}
// or throws an Error that says what went wrong (exit status, stderr, unreadable report).
export async function publish(binary, input, glb, extraArgs = []) {
  const reportPath = glb.replace(/\.glb$/, '.report.json');
  fs.rmSync(glb, { force: true });
  fs.rmSync(reportPath, { force: true });
  const args = ['publish', input, glb, '--report', reportPath, ...extraArgs];
  const result = await run(binary, args);
  const command = `${binary} ${args.join(' ')}`;
  if (result.code !== 0) {
    const stderr = result.stderr.trim();
    throw new Error(`${command}: exit ${result.code ?? result.signal}` +
      `${stderr ? `\n${stderr}` : ' (nothing on stderr)'}`);
  }
  if (!fs.existsSync(glb)) throw new Error(`${command}: exit 0 but wrote no ${glb}`);
  let report;
  try {
    report = JSON.parse(fs.readFileSync(reportPath, 'utf8'));
  } catch (error) {
    throw new Error(`${command}: no readable report ${reportPath}: ${error.message}`);
  }
  return { glb, reportPath, report, result, command };
}

// The JSON chunk of a .glb (glTF 2.0 binary container: 12-byte header, then chunks).
export function readGlbJson(bytes) {
  if (bytes.length < 20 || bytes.readUInt32LE(0) !== 0x46546c67) throw new Error('not a GLB file');
  const version = bytes.readUInt32LE(4);
  if (version !== 2) throw new Error(`GLB version ${version}, not 2`);
  const chunkLength = bytes.readUInt32LE(12);
  if (bytes.readUInt32LE(16) !== 0x4e4f534a) throw new Error('first GLB chunk is not JSON');
  return JSON.parse(bytes.subarray(20, 20 + chunkLength).toString('utf8'));
}

// Checks the report against itself and the .glb's JSON against the publish contract: one
// node per submesh named like its mesh, one triangle primitive per mesh, Draco on every
// primitive exactly when asked for. Returns a list of problems (empty when all is well).
export function checkPublishedFile(glbPath, report, { draco }) {
  const problems = [];
  const bytes = fs.readFileSync(glbPath);
  let json;
  try {
    json = readGlbJson(bytes);
  } catch (error) {
    return [`${glbPath}: ${error.message}`];
  }

  // The report itself.
  if (!Array.isArray(report.meshes)) problems.push('report: no "meshes" array');
  if (!Array.isArray(report.materials)) problems.push('report: no "materials" array');
  if (typeof report.triangles !== 'number') problems.push('report: no "triangles" number');
  for (const key of ['max_error_achieved', 'bytes']) {
    if (typeof report[key] !== 'number') problems.push(`report: no "${key}" number`);
  }
  if (problems.length) return problems;
  const sum = report.meshes.reduce((total, m) => total + m.triangles, 0);
  if (sum !== report.triangles) {
    problems.push(`report: meshes add up to ${sum} triangles, "triangles" says ` +
      `${report.triangles}`);
  }
  const meshMaterials = [...new Set(report.meshes.map((m) => m.material))].sort();
  const listed = [...new Set(report.materials)].sort();
  if (JSON.stringify(meshMaterials) !== JSON.stringify(listed)) {
    problems.push(`report: "materials" ${JSON.stringify(report.materials)} is not the set of ` +
      `the meshes' materials ${JSON.stringify(meshMaterials)}`);
  }
  if (report.bytes !== bytes.length) {
    problems.push(`report: "bytes" is ${report.bytes}, the .glb has ${bytes.length} bytes`);
  }

  // The glTF JSON.
  const nodes = json.nodes ?? [];
  const meshes = json.meshes ?? [];
  const meshNodes = nodes.filter((n) => n.mesh !== undefined);
  if (meshNodes.length !== report.meshes.length) {
    problems.push(`glb: ${meshNodes.length} nodes with a mesh, the report lists ` +
      `${report.meshes.length} meshes`);
  }
  for (const node of meshNodes) {
    const mesh = meshes[node.mesh];
    if (!mesh) {
      problems.push(`glb: node '${node.name}' points at mesh ${node.mesh}, which does not exist`);
      continue;
    }
    if (node.name !== mesh.name) {
      problems.push(`glb: node name ${JSON.stringify(node.name)} != mesh name ` +
        `${JSON.stringify(mesh.name)}`);
    }
    const primitives = mesh.primitives ?? [];
    if (primitives.length !== 1) {
      problems.push(`glb: mesh '${mesh.name}' has ${primitives.length} primitives, not 1`);
    }
    for (const primitive of primitives) {
      if ((primitive.mode ?? 4) !== 4) {
        problems.push(`glb: mesh '${mesh.name}' has a primitive of mode ${primitive.mode}, ` +
          'not triangles (4)');
      }
      const compressed = Boolean(primitive.extensions?.[DRACO_EXTENSION]);
      if (compressed !== draco) {
        problems.push(`glb: mesh '${mesh.name}' primitive is ${compressed ? '' : 'not '}` +
          `Draco-compressed${draco ? '' : ' under --no-draco'}`);
      }
    }
  }
  const used = json.extensionsUsed ?? [];
  const required = json.extensionsRequired ?? [];
  if (draco && !(used.includes(DRACO_EXTENSION) && required.includes(DRACO_EXTENSION))) {
    problems.push(`glb: ${DRACO_EXTENSION} missing from extensionsUsed/extensionsRequired ` +
      `(used ${JSON.stringify(used)}, required ${JSON.stringify(required)})`);
  }
  if (!draco && (used.includes(DRACO_EXTENSION) || required.includes(DRACO_EXTENSION))) {
    problems.push(`glb: ${DRACO_EXTENSION} listed in a --no-draco file`);
  }
  return problems.map((p) => `${path.basename(glbPath)}: ${p}`);
}
