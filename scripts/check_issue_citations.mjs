// Fails when a comment or a document cites a tracker issue by its number
// ("issue N" with a digit for N): a reader of the code has no such issue to open, so the text
// must say the reason or the criterion itself ("WCAG 2.1.2, no keyboard trap").
//   node scripts/check_issue_citations.mjs [ROOT]
// Exit 1 with file:line for each citation; 0 when there is none.
import { readFileSync, readdirSync, statSync } from 'node:fs';
import { join, relative, resolve } from 'node:path';

const root = resolve(process.argv[2] || new URL('..', import.meta.url).pathname);
const folders = ['core', 'web', 'native', 'tests', 'scripts', 'cmake', 'docs', 'exercises', '.ci'];
const files = ['README.md', 'BENCHMARKS.md', 'CMakeLists.txt', 'CMakePresets.json'];
const kinds = /\.(cpp|hpp|h|js|mjs|md|cmake|txt|sh|py|html|css|json)$|^run$/;
const citation = /\b(issue|task)s?\s+#?\d+\b/i;

function* walk(dir) {
  for (const name of readdirSync(dir)) {
    const path = join(dir, name);
    if (statSync(path).isDirectory()) yield* walk(path);
    else if (kinds.test(name)) yield path;
  }
}

const found = [];
const paths = [...folders.flatMap((f) => { try { return [...walk(join(root, f))]; } catch { return []; } }),
               ...files.map((f) => join(root, f))];
for (const path of paths) {
  let text;
  try { text = readFileSync(path, 'utf8'); } catch { continue; }
  text.split('\n').forEach((line, i) => {
    if (citation.test(line)) found.push(`${relative(root, path)}:${i + 1}: ${line.trim()}`);
  });
}
if (found.length) {
  console.error(`${found.length} citation(s) of an issue by number; say the reason or the criterion instead:`);
  for (const f of found) console.error('  ' + f);
  process.exit(1);
}
console.log(`no issue cited by number in ${paths.length} files`);
