#!/usr/bin/env python3
"""Folder-level include graph of tribo, checked against the layer order of docs/architecture.md.

Prints every folder with the folders it includes, then every include that points from a lower
layer to a higher one or to a folder of the same layer listed later (a back arrow), and exits 1
if there is one. Run from the repository root: python3 tools/include-graph.py
"""
import os, re, sys, collections

# Low to high; a folder may include only folders listed before it (or itself).
LAYERS = ["numerics", "model", "io", "input", "dem/geometry", "dem/contact", "dem/engine", "dem/charging", "dem/run", "dem/records",
          "dem/liggghts", "verify", "reduced", "separator", "plots", "study/core", "study/calibration", "study/verification", "study/job",
          "study/campaigns", "study/inputs", "study/design", "study/report", "bench", "app"]
TWO_LEVEL = ("dem", "study")  # folders whose subfolders are layers of their own

def folder_of(path):
    parts = path.split("/")
    return "/".join(parts[:2]) if parts[0] in TWO_LEVEL else parts[0]

edges = collections.defaultdict(collections.Counter)
for top in {l.split("/")[0] for l in LAYERS}:
    for root, _, files in os.walk(top):
        for f in files:
            if not f.endswith((".h", ".cpp")): continue
            p = os.path.join(root, f)
            src = folder_of(p)
            for m in re.finditer(r'^#include "([^"]+)"', open(p, encoding="utf-8").read(), re.M):
                dst = folder_of(m.group(1))
                if dst in LAYERS and dst != src: edges[src][dst] += 1
back = []
for src in LAYERS:
    deps = edges.get(src, {})
    print(f"{src:14s} -> " + (", ".join(f"{d} ({n})" for d, n in sorted(deps.items(), key=lambda x: LAYERS.index(x[0]))) or "-"))
    for d, n in deps.items():
        if LAYERS.index(d) > LAYERS.index(src): back.append((src, d, n))
print(f"back arrows: {len(back)}")
for s, d, n in back: print(f"  {s} -> {d} ({n} includes)")
sys.exit(1 if back else 0)
