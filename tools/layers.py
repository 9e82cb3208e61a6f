#!/usr/bin/env python3
"""layers.py - evsim's layers as its code draws them.

    tools/layers.py SRCDIR BUILDDIR [--graph]

Two graphs, each checked for an edge that runs up a layer and for a cycle:
  - includes: a file of a layer's folder to the header of ours it includes
    (src/core < src/app < ui < src/cmd), and the headers' cycles;
  - links: a module (a .c file's object in BUILDDIR) to the module that
    defines a symbol it uses (nm -P), and the cycles among a layer's modules.
Prints what it finds, one line each, and exits 1 if anything runs up or goes
round; with --graph it prints both graphs' edges too.  The test suite runs
it (tests/layers.sh) on every build.
"""
import os
import re
import subprocess
import sys

LAYERS = [("core", "src/core"), ("app", "src/app"), ("ui", "ui"), ("cmd", "src/cmd")]
RANK = {name: i for i, (name, _) in enumerate(LAYERS)}
INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"', re.M)


def sources(srcdir):
    """Every .c and .h of ours: {relative path: layer}."""
    out = {}
    for layer, folder in LAYERS:
        d = os.path.join(srcdir, folder)
        for name in sorted(os.listdir(d)):
            if name.endswith((".c", ".h")):
                out[os.path.join(folder, name)] = layer
    return out


def include_graph(srcdir, files):
    """file -> set of our headers it includes, by the header's one path."""
    by_name = {}
    for path in files:
        if path.endswith(".h"):
            by_name.setdefault(os.path.basename(path), []).append(path)
    edges = {}
    for path in files:
        with open(os.path.join(srcdir, path), encoding="utf-8", errors="replace") as f:
            text = f.read()
        for inc in INCLUDE.findall(text):
            found = by_name.get(os.path.basename(inc), [])
            if len(found) == 1:
                edges.setdefault(path, set()).add(found[0])
    return edges


def module_of(obj, layer):
    """An automake object (src/core/libevsim_a-motor.o) as its module, core/motor."""
    base = os.path.basename(obj)[:-2]
    return layer + "/" + base.split("-", 1)[1] if "-" in base else layer + "/" + base


def link_graph(builddir, built_names):
    """module -> {module it uses: symbols}, from nm -P of each object."""
    defs, uses, mods = {}, {}, []
    for layer, folder in LAYERS:
        d = os.path.join(builddir, folder)
        if not os.path.isdir(d):
            continue
        for name in sorted(os.listdir(d)):
            if not name.endswith(".o"):
                continue
            obj = os.path.join(d, name)
            mod = module_of(obj, layer)
            if mod.split("/", 1)[1] not in built_names[layer]:
                continue   # an object of a program (a test, a harness) that is not a layer's
            r = subprocess.run(["nm", "-P", obj], capture_output=True, text=True)
            if r.returncode != 0:
                raise SystemExit(f"layers: nm cannot read {obj}: {r.stderr.strip()}")
            mods.append(mod)
            for line in r.stdout.splitlines():
                parts = line.split()
                if len(parts) < 2:
                    continue
                sym, kind = parts[0], parts[1]
                if kind == "U":
                    uses.setdefault(mod, set()).add(sym)
                elif kind.isupper():
                    defs[sym] = mod
    edges = {}
    for mod, syms in uses.items():
        for sym in syms:
            other = defs.get(sym)
            if other is not None and other != mod:
                edges.setdefault(mod, {}).setdefault(other, set()).add(sym)
    return mods, edges


def cycles(nodes, edges):
    """The strongly connected components of more than one node (Tarjan)."""
    index, low, stack, on, out, counter = {}, {}, [], set(), [], [0]

    def visit(v):
        index[v] = low[v] = counter[0]
        counter[0] += 1
        stack.append(v)
        on.add(v)
        for w in sorted(edges.get(v, ())):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on.discard(w)
                comp.append(w)
                if w == v:
                    break
            if len(comp) > 1:
                out.append(sorted(comp))

    sys.setrecursionlimit(10000)
    for v in sorted(nodes):
        if v not in index:
            visit(v)
    return out


def main(argv):
    if len(argv) < 3:
        raise SystemExit(__doc__)
    srcdir, builddir, show = argv[1], argv[2], "--graph" in argv
    files = sources(srcdir)
    layer_of_module = {}
    built_names = {layer: set() for layer, _ in LAYERS}
    for path, layer in files.items():
        if path.endswith(".c"):
            built_names[layer].add(os.path.basename(path)[:-2])
    built_names["core"].add("builtin_data")   # generated into the build tree
    bad = 0

    inc = include_graph(srcdir, files)
    for a, tos in sorted(inc.items()):
        for b in sorted(tos):
            if show:
                print(f"include {a} -> {b}")
            if RANK[files[b]] > RANK[files[a]]:
                print(f"up: {a} includes {b}, a header of the {files[b]} layer")
                bad += 1
    for comp in cycles(files.keys(), inc):
        print("include cycle: " + " -> ".join(comp))
        bad += 1

    mods, links = link_graph(builddir, built_names)
    if not mods:
        raise SystemExit(f"layers: no objects of the layers under {builddir}")
    for a, tos in sorted(links.items()):
        for b, syms in sorted(tos.items()):
            if show:
                print(f"link {a} -> {b}: {', '.join(sorted(syms)[:4])}")
            if RANK[b.split("/")[0]] > RANK[a.split("/")[0]]:
                print(f"up: {a} calls {b} ({', '.join(sorted(syms)[:4])})")
                bad += 1
    for comp in cycles(mods, {a: set(t) for a, t in links.items()}):
        print("link cycle: " + ", ".join(comp))
        for a in comp:
            for b in comp:
                if b in links.get(a, {}):
                    print(f"    {a} -> {b}: {', '.join(sorted(links[a][b])[:4])}")
        bad += 1
    print(f"layers: {len(files)} files, {len(mods)} modules, "
          f"{sum(len(t) for t in inc.values())} includes, "
          f"{sum(len(t) for t in links.values())} module links; {bad} problems")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
