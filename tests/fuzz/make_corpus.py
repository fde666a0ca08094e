#!/usr/bin/env python3
"""Seeds and dictionary for the fuzz targets, made from a format's document.

  make_corpus.py DOC SEED_DIR DICT_FILE [EXTRA.json ...]

Every ```json block of the document becomes one seed file; every object key
and every short string value in them (demo ids, scheme names) becomes a
dictionary entry, beside the JSON tokens. Each EXTRA file (the shipped
exercises) is one more seed, and its keys and strings join the dictionary.
Nothing is copied into the tree: the build makes both from the sources, so
they follow them.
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


def dictionary_entry(token):
    """A libFuzzer dictionary line for `token`: its UTF-8 bytes in quotes,
    with a quote or backslash escaped and any other byte outside printable
    ASCII as \\xNN (texts of the exercises hold P₁, − and quotes)."""
    out = []
    for byte in token.encode("utf-8"):
        c = chr(byte)
        if c in '"\\':
            out.append("\\" + c)
        elif 32 <= byte < 127:
            out.append(c)
        else:
            out.append("\\x%02X" % byte)
    return '"' + "".join(out) + '"'


def values(text):
    """The JSON values of a block: one, or several written one after another."""
    decoder, out, i = json.JSONDecoder(), [], 0
    while True:
        while i < len(text) and text[i].isspace():
            i += 1
        if i == len(text):
            return out
        value, i = decoder.raw_decode(text, i)
        out.append(value)


def main():
    doc, seed_dir, dict_file = sys.argv[1:4]
    extras = sys.argv[4:]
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
        for value in values(block):
            walk(value, keys, strings)
    for i, path in enumerate(extras):
        text = open(path, encoding="utf-8").read()
        with open(os.path.join(seed_dir, "extra-%02d-%s" % (i, os.path.basename(path))), "w", encoding="utf-8") as f:
            f.write(text)
        walk(json.loads(text), keys, strings)
    tokens = ["{", "}", "[", "]", ",", ":", "true", "false", "null", "-", "e308", "1e-320", "0.5", "1e15"]
    entries = [dictionary_entry(json.dumps(k, ensure_ascii=False) + ":") for k in sorted(keys)]
    entries += [dictionary_entry(json.dumps(s, ensure_ascii=False)) for s in sorted(strings)]
    entries += [dictionary_entry(t) for t in tokens]
    with open(dict_file, "w", encoding="utf-8") as f:
        f.write("# Generated from %s by make_corpus.py\n" % os.path.basename(doc))
        f.write("\n".join(entries) + "\n")
    print("make_corpus: %d seeds, %d dictionary entries" % (len(blocks) + len(extras), len(entries)))


if __name__ == "__main__":
    main()
