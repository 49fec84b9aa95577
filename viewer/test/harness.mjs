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

// The share of the canvas showing the robot (at its current frame) and the goal ghost, as the
// page's camera sees them among the obstacles: rendered once each with that object in one flat
// colour (magenta, no lighting, outlines off), the other overlays hidden, and the pixels of that
// colour counted, but for those under the page's layer panel (drawn over the canvas, as a
// screenshot shows it). The page is left as it was.
export const silhouetteFractions = (page) => page.evaluate(() => {
  const { world, scene, renderer, camera, THREE } = window.pcaprmViewer;
  const flat = new THREE.MeshBasicMaterial({ color: 0xff00ff });
  const layers = Object.entries(world.layers);
  const shown = layers.map(([, g]) => g.visible);
  const gl = renderer.getContext();
  // The panel's rectangle in drawing-buffer pixels, rows counted from the top.
  const c = renderer.domElement.getBoundingClientRect();
  const r = document.getElementById('layers').getBoundingClientRect();
  const sx = gl.drawingBufferWidth / c.width;
  const sy = gl.drawingBufferHeight / c.height;
  const panel = [(r.left - c.left) * sx, (r.right - c.left) * sx, (r.top - c.top) * sy, (r.bottom - c.top) * sy];
  const count = (meshes, layer) => {
    layers.forEach(([k, g]) => { g.visible = k === layer || k === 'scene'; });
    const saved = meshes.map((m) => [m.material, m.children.map((c) => c.visible)]);
    for (const m of meshes) {
      m.material = flat;
      for (const c of m.children) c.visible = false;
    }
    renderer.render(scene, camera);
    const w = gl.drawingBufferWidth;
    const h = gl.drawingBufferHeight;
    const px = new Uint8Array(w * h * 4);
    gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, px);
    let n = 0;
    for (let y = 0; y < h; y++) {
      const top = h - 1 - y; // readPixels' rows start at the bottom
      for (let x = 0; x < w; x++) {
        const i = 4 * (y * w + x);
        if (!(px[i] >= 200 && px[i + 1] <= 60 && px[i + 2] >= 200)) continue;
        if (x >= panel[0] && x < panel[1] && top >= panel[2] && top < panel[3]) continue;
        n++;
      }
    }
    meshes.forEach((m, i) => {
      m.material = saved[i][0];
      m.children.forEach((c, j) => { c.visible = saved[i][1][j]; });
    });
    return n / (w * h);
  };
  const robot = count(world.robot, 'robot');
  const goal = count(world.ghost, 'ghost');
  layers.forEach(([, g], i) => { g.visible = shown[i]; });
  flat.dispose();
  renderer.render(scene, camera);
  return { robot, goal, width: gl.drawingBufferWidth, height: gl.drawingBufferHeight };
});
