// Preloaded into node (`node --require scripts/wasm_heap_probe.cjs X.js ...`)
// by scripts/cli_memory.sh: when the process exits, writes the size of the
// wasm module's linear memory, in bytes, to the file named by WASM_HEAP_OUT.
// An Emscripten heap only grows, so its final size is its peak.
'use strict';
const fs = require('fs');

let memory = null;
const findMemory = (object) => Object.values(object ?? {}).find((v) => v instanceof WebAssembly.Memory) ?? null;
const instantiate = WebAssembly.instantiate;
WebAssembly.instantiate = async function (source, imports) {
  const made = await instantiate.call(this, source, imports);
  const instance = made.instance ?? made;
  memory = findMemory(instance.exports) ?? findMemory(imports?.env) ?? findMemory(imports?.a);
  return made;
};
process.on('exit', () => {
  if (process.env.WASM_HEAP_OUT && memory) fs.writeFileSync(process.env.WASM_HEAP_OUT, String(memory.buffer.byteLength));
});
