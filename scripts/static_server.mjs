// A small static file server for the generated site: correct MIME types (wasm
// must be application/wasm for streaming compilation), gzip when the client
// asks for it, no directory listings, nothing outside the root.
//   node scripts/static_server.mjs --root build/wasm/site [--host 127.0.0.1] [--port 8000]
import http from 'node:http';
import fs from 'node:fs';
import path from 'node:path';
import zlib from 'node:zlib';
import crypto from 'node:crypto';
import { fileURLToPath } from 'node:url';

const types = {
  '.html': 'text/html; charset=utf-8', '.js': 'text/javascript; charset=utf-8', '.mjs': 'text/javascript; charset=utf-8',
  '.css': 'text/css; charset=utf-8', '.wasm': 'application/wasm', '.json': 'application/json; charset=utf-8',
  '.png': 'image/png', '.svg': 'image/svg+xml', '.woff2': 'font/woff2', '.txt': 'text/plain; charset=utf-8',
};

// What a request for one file sends, made once per version of the file on
// disk: in a lecture a room of students asks for the same module at once,
// and gzip at level 9 of a page module takes tens of ms of this one thread.
// Entries are promises, so simultaneous first requests share one compression.
function fileCache() {
  const entries = new Map();
  return (file, stat) => {
    const version = `${stat.size}:${stat.mtimeMs}`;
    const known = entries.get(file);
    if (known && known.version === version) return known.body;
    const body = fs.promises.readFile(file).then(async (data) => ({
      data,
      etag: '"' + crypto.createHash('sha1').update(data).digest('base64url').slice(0, 20) + '"',
      gzip: await new Promise((resolve, reject) => zlib.gzip(data, { level: 9 }, (err, out) => (err ? reject(err) : resolve(out)))),
    }));
    entries.set(file, { version, body });
    body.catch(() => entries.delete(file));
    return body;
  };
}

export function createStaticServer(root) {
  const base = path.resolve(root);
  const cached = fileCache();
  return http.createServer(async (req, res) => {
    let rel;
    try {
      rel = decodeURIComponent(new URL(req.url, 'http://x').pathname);
    } catch {
      res.writeHead(400).end('bad request');
      return;
    }
    if (rel.endsWith('/')) rel += 'index.html';
    const file = path.resolve(base, '.' + rel);
    if (file !== base && !file.startsWith(base + path.sep)) {
      res.writeHead(403).end('forbidden');
      return;
    }
    let body;
    try {
      const stat = await fs.promises.stat(file);
      if (!stat.isFile()) throw new Error('not a file');
      body = await cached(file, stat);
    } catch {
      res.writeHead(404, { 'content-type': 'text/plain' }).end('not found');
      return;
    }
    // Revalidation with an ETag, as static hosts do: a second page re-uses
    // the module from the cache after a tiny 304.
    const headers = { 'content-type': types[path.extname(file)] || 'application/octet-stream', 'cache-control': 'no-cache', etag: body.etag };
    if (req.headers['if-none-match'] === body.etag) {
      res.writeHead(304, headers).end();
      return;
    }
    let data = body.data;
    if (/\bgzip\b/.test(req.headers['accept-encoding'] || '')) {
      headers['content-encoding'] = 'gzip';
      data = body.gzip;
    }
    headers['content-length'] = data.length;
    res.writeHead(200, headers).end(req.method === 'HEAD' ? undefined : data);
  });
}

// Resolves with the bound address, e.g. { host, port, url }.
export function listen(server, host, port) {
  return new Promise((resolve, reject) => {
    server.once('error', reject);
    server.listen(port, host, () => {
      const a = server.address();
      resolve({ host: a.address, port: a.port, url: `http://${a.address.includes(':') ? `[${a.address}]` : a.address}:${a.port}/` });
    });
  });
}

if (process.argv[1] === fileURLToPath(import.meta.url)) {
  const opt = (name, fallback) => {
    const i = process.argv.indexOf(name);
    return i >= 0 && i + 1 < process.argv.length ? process.argv[i + 1] : fallback;
  };
  const root = opt('--root', 'build/wasm/site');
  const host = opt('--host', '127.0.0.1');
  const port = Number(opt('--port', '8000'));
  if (!fs.existsSync(path.join(root, 'index.html'))) {
    console.error(`static_server: ${root}/index.html not found (build the wasm preset first)`);
    process.exit(2);
  }
  const where = await listen(createStaticServer(root), host, port);
  console.log(`Spline Lab is served at ${where.url}  (Ctrl+C to stop)`);
}
