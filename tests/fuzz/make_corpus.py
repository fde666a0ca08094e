#!/usr/bin/env python3
"""Seeds and dictionary for the fuzz targets, made from docs/state-format.md.

  make_corpus.py DOC SEED_DIR DICT_FILE

Every ```json block of the document becomes one seed file; every object key
and every short string value in them (demo ids, scheme names) becomes a
dictionary entry, beside the JSON tokens. Nothing is copied into the tree:
the build makes both from the document, so they follow it.
"""
import json
import os
import re
import sys


def walk(value, keys, strings):
    if isinstance(value, dict):
        for k, v in value.items():
            keys.add(k)
            walk(v, keys, strings)
    elif isinstance(value, list):
        for v in value:
            walk(v, keys, strings)
    elif isinstance(value, str) and len(value) <= 40:
        strings.add(value)


def main():
    doc, seed_dir, dict_file = sys.argv[1:4]
    text = open(doc, encoding="utf-8").read()
    blocks = re.findall(r"```json\n(.*?)```", text, re.S)
    if not blocks:
        sys.exit("make_corpus: no ```json examples in " + doc)
    os.makedirs(seed_dir, exist_ok=True)
    for old in os.listdir(seed_dir):
        os.remove(os.path.join(seed_dir, old))
    keys, strings = set(), set()
    for i, block in enumerate(blocks):
        with open(os.path.join(seed_dir, "doc-%02d.json" % i), "w", encoding="utf-8") as f:
            f.write(block)
        walk(json.loads(block), keys, strings)
    tokens = ["{", "}", "[", "]", ",", ":", "true", "false", "null", "-", "e308", "1e-320", "0.5", "1e15"]
    entries = ['"\\"%s\\":"' % k for k in sorted(keys)]
    entries += ['"\\"%s\\""' % s for s in sorted(strings)]
    entries += ['"%s"' % t for t in tokens]
    with open(dict_file, "w", encoding="utf-8") as f:
        f.write("# Generated from %s by make_corpus.py\n" % os.path.basename(doc))
        f.write("\n".join(entries) + "\n")
    print("make_corpus: %d seeds, %d dictionary entries" % (len(blocks), len(entries)))


if __name__ == "__main__":
    main()
