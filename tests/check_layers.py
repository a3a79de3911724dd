#!/usr/bin/env python3
"""make check-layers: the architecture's three rules, checked from the build.

1. Includes: a reference stage never includes the fast folder. Each file of
   src/render/ (the reference pipeline a student reads) may include only
   headers of its own folder and the public ones; the fast twins live in
   src/render/fast/ and may include the reference headers, not the reverse.
2. Calls: no circle of files calling each other. From the objects' symbol
   tables (nm), file A calls file B when A uses a function B defines; the
   graph of those calls between the library's files must have no cycle.
3. Direction: the fast twins call the reference stages, never the reverse:
   no file of src/render/ calls a function of src/render/fast/ (the mesh
   draws' entry points, which choose the path, live in the fast folder).

Usage: check_layers.py BUILD_DIR. Prints each cycle (its files, and one call
along each of its edges), the include violations and the calls against the
direction, then "layers: N passed, M failed" (three checks). Exit status 1
when one fails. An object whose source file is gone (a file moved since that
build) is left out.
"""
import os
import re
import subprocess
import sys

LIBRARY_FOLDERS = ("src/common", "src/maths", "src/render", "src/model", "src/scene")


def objects(build):
    for folder in LIBRARY_FOLDERS:
        top = os.path.join(build, folder)
        for root, _, files in os.walk(top):
            for f in sorted(files):
                obj = os.path.join(root, f)
                if f.endswith(".o") and os.path.exists(source_name(build, obj)):
                    yield obj


def symbols(obj):
    """(defined functions, used symbols) of one object file."""
    out = subprocess.run(["nm", obj], capture_output=True, text=True, check=True).stdout
    defined, used = set(), set()
    for line in out.splitlines():
        parts = line.split()
        if len(parts) == 3 and parts[1] in "TW":
            defined.add(parts[2])
        elif len(parts) == 2 and parts[0] == "U":
            used.add(parts[1])
    return defined, used


def source_name(build, obj):
    return os.path.relpath(obj, build)[:-2] + ".c"


def call_graph(build):
    defined_in, uses = {}, {}
    for obj in objects(build):
        name = source_name(build, obj)
        d, u = symbols(obj)
        uses[name] = u
        for sym in d:
            defined_in[sym] = name
    graph = {name: {} for name in uses}
    for name, used in uses.items():
        for sym in sorted(used):
            callee = defined_in.get(sym)
            if callee and callee != name:
                graph[name].setdefault(callee, sym)
    return graph


def cycles(graph):
    """Strongly connected components of more than one file (Tarjan)."""
    index, low, stack, on, found = {}, {}, [], set(), []
    counter = [0]

    def visit(v):
        index[v] = low[v] = counter[0]
        counter[0] += 1
        stack.append(v)
        on.add(v)
        for w in graph[v]:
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
                found.append(sorted(comp))

    sys.setrecursionlimit(10000)
    for v in sorted(graph):
        if v not in index:
            visit(v)
    return found


INCLUDE = re.compile(r'^\s*#\s*include\s*"([^"]+)"')


def include_violations():
    bad = []
    top = "src/render"
    if not os.path.isdir(top):
        return bad
    for f in sorted(os.listdir(top)):
        if not (f.endswith(".c") or f.endswith(".h")):
            continue
        with open(os.path.join(top, f), encoding="utf-8") as src:
            for n, line in enumerate(src, 1):
                m = INCLUDE.match(line)
                if m and (m.group(1).startswith("fast/") or "/fast/" in m.group(1)):
                    bad.append(f"{top}/{f}:{n}: a reference stage includes the fast folder: {m.group(1)}")
    return bad


REFERENCE, FAST = "src/render/", "src/render/fast/"


def is_reference(name):
    return name.startswith(REFERENCE) and not name.startswith(FAST)


def direction_violations(graph):
    """Calls from a reference stage into the fast folder."""
    return [f"{a} calls {b} ({sym}): a reference stage calls the fast folder"
            for a in sorted(graph) if is_reference(a)
            for b, sym in sorted(graph[a].items()) if b.startswith(FAST)]


def main():
    build = sys.argv[1] if len(sys.argv) > 1 else "build"
    graph = call_graph(build)
    if not graph:
        print(f"check-layers: no objects under {build}/src (build first)")
        return 1
    failed = 0
    found = cycles(graph)
    for comp in found:
        print("cycle: " + " <-> ".join(comp))
        members = set(comp)
        for a in comp:
            for b, sym in sorted(graph[a].items()):
                if b in members:
                    print(f"  {a} calls {b} ({sym})")
    failed += bool(found)
    bad = include_violations()
    for line in bad:
        print(line)
    failed += bool(bad)
    against = direction_violations(graph)
    for line in against:
        print(line)
    failed += bool(against)
    print(f"call graph: {len(graph)} files, {sum(len(e) for e in graph.values())} calling pairs, {len(found)} cycles")
    print(f"layers: {3 - failed} passed, {failed} failed")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
