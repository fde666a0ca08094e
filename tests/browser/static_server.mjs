// scripts/static_server.mjs, the server of the README's serve command and of
// every browser test: MIME types, gzip, ETags, a file's new version served
// once it changes on disk, and nothing outside the root.
//   node tests/browser/static_server.mjs
import assert from 'node:assert/strict';
import fs from 'node:fs';
import http from 'node:http';
import os from 'node:os';
import path from 'node:path';
import zlib from 'node:zlib';
import { createStaticServer, listen } from '../../scripts/static_server.mjs';

const root = fs.mkdtempSync(path.join(os.tmpdir(), 'splinelab-server-'));
fs.writeFileSync(path.join(root, 'index.html'), '<!doctype html><title>x</title>');
fs.mkdirSync(path.join(root, 'sub'));
const module1 = Buffer.from(Array.from({ length: 200000 }, (_, i) => (i * 7919) % 251));
fs.writeFileSync(path.join(root, 'm.wasm'), module1);
fs.writeFileSync(path.join(os.tmpdir(), 'splinelab-outside.txt'), 'secret');

const server = createStaticServer(root);
const where = await listen(server, '127.0.0.1', 0);
const get = async (p, headers = {}) => {
  const r = await fetch(where.url + p, { headers });
  return { status: r.status, headers: r.headers, body: Buffer.from(await r.arrayBuffer()) };
};
let failures = 0;
const check = async (name, fn) => {
  try { await fn(); console.log(`ok   ${name}`); } catch (e) { ++failures; console.log(`FAIL ${name}: ${e.message}`); }
};

await check('a module is served as application/wasm, whole', async () => {
  const r = await get('m.wasm');
  assert.equal(r.status, 200);
  assert.equal(r.headers.get('content-type'), 'application/wasm');
  assert.ok(r.body.equals(module1));
});
// node's fetch unpacks gzip and normalises "..", so these go over plain http.
const raw = (p, headers = {}) => new Promise((resolve, reject) => http.get({ host: where.host, port: where.port, path: '/' + p, headers }, (res) => {
  const parts = [];
  res.on('data', (c) => parts.push(c));
  res.on('end', () => resolve({ status: res.statusCode, encoding: res.headers['content-encoding'], body: Buffer.concat(parts) }));
}).on('error', reject));

await check('simultaneous gzip requests get the same bytes, which unpack to the file', async () => {
  const [a, b] = await Promise.all([raw('m.wasm', { 'accept-encoding': 'gzip' }), raw('m.wasm', { 'accept-encoding': 'gzip' })]);
  assert.equal(a.encoding, 'gzip');
  assert.ok(a.body.equals(b.body));
  assert.ok(zlib.gunzipSync(a.body).equals(module1));
  assert.ok(a.body.length < module1.length);
});
await check('a matching ETag gets a 304 with no body', async () => {
  const first = await get('m.wasm');
  const again = await get('m.wasm', { 'if-none-match': first.headers.get('etag') });
  assert.equal(again.status, 304);
  assert.equal(again.body.length, 0);
});
await check('a file changed on disk is served in its new version, with a new ETag', async () => {
  const before = await get('m.wasm');
  const module2 = Buffer.concat([module1, Buffer.from('more')]);
  fs.writeFileSync(path.join(root, 'm.wasm'), module2);
  const after = await get('m.wasm', { 'if-none-match': before.headers.get('etag') });
  assert.equal(after.status, 200);
  assert.ok(after.body.equals(module2));
  assert.notEqual(after.headers.get('etag'), before.headers.get('etag'));
});
await check('a folder ending in / gets its index.html', async () => {
  const r = await get('');
  assert.equal(r.status, 200);
  assert.match(r.headers.get('content-type'), /^text\/html/);
});
await check('missing files, folders and paths outside the root are refused', async () => {
  assert.equal((await get('nope.js')).status, 404);
  assert.equal((await get('sub')).status, 404);
  // ".." segments are resolved inside the root by URL parsing; an encoded
  // slash is only decoded after it, and must not climb out.
  assert.equal((await raw('../splinelab-outside.txt')).status, 404);
  assert.equal((await raw('..%2fsplinelab-outside.txt')).status, 403);
  assert.equal((await raw('sub%2f..%2f..%2fsplinelab-outside.txt')).status, 403);
  assert.equal((await get('%E0%A4%A')).status, 400);
});

await new Promise((r) => server.close(r));
fs.rmSync(root, { recursive: true, force: true });
fs.rmSync(path.join(os.tmpdir(), 'splinelab-outside.txt'), { force: true });
if (failures) {
  console.log(`${failures} check(s) failed`);
  process.exit(1);
}
console.log('static server: all checks passed');
