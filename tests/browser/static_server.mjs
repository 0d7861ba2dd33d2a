// SPDX-License-Identifier: GPL-3.0-or-later
//
// The browser test's own static HTTP server (node:http): 127.0.0.1, a free port, files
// under a few mounted folders, nothing else.

import fs from 'node:fs';
import http from 'node:http';
import path from 'node:path';

const MIME = {
  '.html': 'text/html; charset=utf-8',
  '.js': 'text/javascript; charset=utf-8',
  '.mjs': 'text/javascript; charset=utf-8',
  '.json': 'application/json',
  '.wasm': 'application/wasm',
  '.glb': 'model/gltf-binary',
  '.png': 'image/png',
  '.md': 'text/plain; charset=utf-8',
};

// A static server on 127.0.0.1, a free port, for the given {urlPrefix: directory} mounts.
// Only GET and HEAD of files inside a mount; everything else is 404/405.
export function startServer(mounts) {
  const server = http.createServer((request, response) => {
    const send = (status, text) => {
      response.writeHead(status, { 'content-type': 'text/plain; charset=utf-8' });
      response.end(text);
    };
    if (request.method !== 'GET' && request.method !== 'HEAD') return send(405, 'method\n');
    let pathname;
    try {
      pathname = decodeURIComponent(new URL(request.url, 'http://localhost').pathname);
    } catch {
      return send(400, 'bad url\n');
    }
    const prefix = Object.keys(mounts).find((p) => pathname.startsWith(p));
    if (!prefix) return send(404, 'not found\n');
    const root = path.resolve(mounts[prefix]);
    // Normalised as an absolute path first, so that '..' cannot climb out of the mount.
    const relative = path.posix.normalize(`/${pathname.slice(prefix.length)}`);
    const file = path.resolve(root, `.${relative}`);
    if (file !== root && !file.startsWith(root + path.sep)) return send(404, 'not found\n');
    fs.stat(file, (error, stat) => {
      if (error || !stat.isFile()) return send(404, 'not found\n');
      response.writeHead(200, {
        'content-type': MIME[path.extname(file).toLowerCase()] ?? 'application/octet-stream',
        'content-length': stat.size,
      });
      if (request.method === 'HEAD') return response.end();
      fs.createReadStream(file).pipe(response);
    });
  });
  return new Promise((resolve, reject) => {
    server.once('error', reject);
    server.listen(0, '127.0.0.1', () => resolve(server));
  });
}

// Polls the server until it serves the viewer page (bounded: 10 s).
export async function waitUntilAnswers(url) {
  let last;
  for (let attempt = 0; attempt < 100; attempt++) {
    try {
      const response = await fetch(url);
      if (response.ok) return;
      last = `HTTP ${response.status}`;
    } catch (error) {
      last = error.message;
    }
    await new Promise((resolve) => setTimeout(resolve, 100));
  }
  throw new Error(`the test's server does not answer ${url}: ${last}`);
}
