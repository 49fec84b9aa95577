// Shared by browser-test.mjs and screenshot.mjs: a static file server for the repository root
// (so the page is served as by `python3 -m http.server` from there) and a headless Chromium
// with software WebGL.
import { createReadStream } from 'node:fs';
import { stat } from 'node:fs/promises';
import http from 'node:http';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';

export const repoRoot = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');

const TYPES = {
  '.html': 'text/html; charset=utf-8',
  '.js': 'text/javascript; charset=utf-8',
  '.mjs': 'text/javascript; charset=utf-8',
  '.css': 'text/css; charset=utf-8',
  '.json': 'application/json',
  '.png': 'image/png',
  '.svg': 'image/svg+xml',
  '.wasm': 'application/wasm',
};

// Serves `root` on 127.0.0.1 at an ephemeral port. `memory` maps URL paths to file contents
// served before the disk (the test's malformed files: nothing written under the tree).
export async function startServer(root = repoRoot, memory = new Map()) {
  const server = http.createServer(async (req, res) => {
    const send = (status, body, type = 'text/plain; charset=utf-8') => {
      res.writeHead(status, { 'content-type': type, 'cache-control': 'no-store' });
      res.end(req.method === 'HEAD' ? undefined : body);
    };
    try {
      if (req.method !== 'GET' && req.method !== 'HEAD') return send(405, 'method not allowed');
      const urlPath = decodeURIComponent(new URL(req.url, 'http://x').pathname);
      if (memory.has(urlPath)) return send(200, memory.get(urlPath), TYPES[path.extname(urlPath)] ?? 'application/octet-stream');
      let file = path.join(root, urlPath);
      if (file !== root && !file.startsWith(root + path.sep)) return send(403, 'forbidden');
      let info = await stat(file).catch(() => null);
      if (info?.isDirectory()) {
        if (!urlPath.endsWith('/')) {
          res.writeHead(301, { location: `${urlPath}/` });
          return res.end();
        }
        file = path.join(file, 'index.html');
        info = await stat(file).catch(() => null);
      }
      if (!info?.isFile()) return send(404, `not found: ${urlPath}`);
      res.writeHead(200, {
        'content-type': TYPES[path.extname(file)] ?? 'application/octet-stream',
        'content-length': info.size,
        'cache-control': 'no-store',
      });
      if (req.method === 'HEAD') return res.end();
      createReadStream(file).pipe(res);
    } catch (e) {
      send(500, String(e));
    }
  });
  await new Promise((resolve) => server.listen(0, '127.0.0.1', resolve));
  const { port } = server.address();
  return {
    origin: `http://127.0.0.1:${port}`,
    memory,
    close: () => new Promise((resolve) => server.close(resolve)),
  };
}

// --no-sandbox: we run as root. SwiftShader through ANGLE gives WebGL 2 without a GPU; the
// "unsafe" flag keeps Chromium from refusing it (it is only unsafe for untrusted pages).
export const CHROMIUM_ARGS = ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader'];

export function launchBrowser() {
  return chromium.launch({
    executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
    headless: true,
    args: CHROMIUM_ARGS,
  });
}

// The URL path of a file under the repository root, or null if it is outside.
export function servedPath(file) {
  const rel = path.relative(repoRoot, path.resolve(file));
  if (rel.startsWith('..') || path.isAbsolute(rel)) return null;
  return '/' + rel.split(path.sep).map(encodeURIComponent).join('/');
}

// Command-line options: --name value pairs, repeatable; returns {name: [values]}.
export function parseArgs(argv, known) {
  const out = Object.fromEntries(known.map((k) => [k, []]));
  for (let i = 0; i < argv.length; i++) {
    const name = argv[i].replace(/^--/, '');
    if (!argv[i].startsWith('--') || !known.includes(name)) throw new Error(`unknown argument ${argv[i]} (known: ${known.map((k) => '--' + k).join(' ')})`);
    if (i + 1 >= argv.length) throw new Error(`${argv[i]} needs a value`);
    out[name].push(argv[++i]);
  }
  return out;
}

// Opens the viewer on `viewUrl` (a URL path on the server) and waits for the load to finish.
// Collects page errors and console errors in page.problems.
export async function openViewer(context, origin, viewUrl) {
  const page = await context.newPage();
  page.problems = [];
  page.on('pageerror', (e) => page.problems.push(`page error: ${e.message}`));
  page.on('console', (m) => {
    if (m.type() === 'error') page.problems.push(`console error: ${m.text()}`);
  });
  const query = viewUrl === null ? '' : `?path=${encodeURIComponent(viewUrl)}`;
  await page.goto(`${origin}/viewer/${query}`);
  await page.waitForFunction(() => window.pcaprmViewer || document.body.dataset.state === 'error');
  await page.evaluate(() => window.pcaprmViewer?.ready);
  return page;
}
