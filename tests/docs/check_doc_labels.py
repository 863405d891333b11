#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""The docs give every test they name its true label: wherever a Markdown file of the repository
names a ctest (in backquotes, or a backquoted glob such as `seed_*`) and then, before the next
test name in the same sentence, says "label X" or "labels X, Y" (X in backquotes or not), every
test the name stands for must carry label X; and where a sentence says "label X:" before a list
of names, each of them must. The test list and labels come from `ctest --show-only=json-v1`:
a file, or run by the check in a build folder with --ctest.

usage: check_doc_labels.py REPO (CTEST_JSON | BUILD_DIR --ctest CTEST)
"""
import fnmatch
import glob
import json
import os
import re
import subprocess
import sys

repo, js = sys.argv[1], sys.argv[2]
if "--ctest" in sys.argv:
    ctest = sys.argv[sys.argv.index("--ctest") + 1]
    tests = json.loads(subprocess.run([ctest, "--show-only=json-v1"], cwd=js, check=True,
                                      stdout=subprocess.PIPE, text=True).stdout)["tests"]
else:
    with open(js) as f:
        tests = json.load(f)["tests"]
labels = {}
for t in tests:
    lab = []
    for p in t.get("properties", []):
        if p["name"] == "LABELS":
            lab = p["value"]
    labels[t["name"]] = set(lab)
known = set(labels)
all_labels = set().union(*labels.values())

files = [f for f in glob.glob(os.path.join(repo, "**", "*.md"), recursive=True)
         if "/build" not in f and "/out/" not in f]
name_re = re.compile(r"`([A-Za-z0-9_*]+)`")
label_re = re.compile(r"\blabels?\s+((?:`?[a-z]+`?(?:\s*(?:,|and|;)\s*)?)+)")
bad, seen = [], 0
for path in sorted(files):
    text = open(path, encoding="utf-8").read()
    # sentences: cut at a full stop followed by a space or a line end, and at blank lines
    cuts = [0] + [m.end() for m in re.finditer(r"\.\s|;|\n\s*\n|\n\|", text)] + [len(text)]
    for a0, a1 in zip(cuts[:-1], cuts[1:]):
        sent = text[a0:a1]
        line = text.count("\n", 0, a0) + 1
        names = [(m.start(), m.end(), m.group(1)) for m in name_re.finditer(sent)]
        names = [(s, e, n) for s, e, n in names
                 if (n in known) or ("*" in n and fnmatch.filter(known, n))]
        for k, (s, e, n) in enumerate(names):
            stop = names[k + 1][0] if k + 1 < len(names) else len(sent)
            m = label_re.search(sent, e, stop)
            if not m or m.start() - e > 60:
                continue
            said = [w for w in re.findall(r"[a-z]+", m.group(1)) if w in all_labels]
            targets = fnmatch.filter(known, n) if "*" in n else [n]
            for lab in said:
                seen += 1
                wrong = [x for x in targets if lab not in labels[x]]
                if wrong:
                    bad.append("%s:%d: `%s` is said to carry label `%s`; %s" % (
                        os.path.relpath(path, repo), line, n, lab,
                        ", ".join("%s has %s" % (x, sorted(labels[x])) for x in wrong[:3])))
        # "label X:" followed by the names it labels
        for m in re.finditer(r"\blabel\s+`?([a-z]+)`?\s*:\s*`", sent):
            lab = m.group(1)
            if lab not in all_labels:
                continue
            for s_, e_, n in names:
                if s_ < m.end():
                    continue
                seen += 1
                for x in (fnmatch.filter(known, n) if "*" in n else [n]):
                    if lab not in labels[x]:
                        bad.append("%s:%d: `%s` is listed under label `%s`; it has %s" % (
                            os.path.relpath(path, repo), line, x, lab, sorted(labels[x])))
for b in bad:
    print("FAIL: " + b)
print("%s: %d label statements checked in %d Markdown files, %d wrong"
      % ("FAIL" if bad else "PASS", seen, len(files), len(bad)))
sys.exit(1 if bad else 0)
