#!/usr/bin/env python3
"""Checks the shape of each crate's source: no two modules of one crate import each other (at
any depth: a module is charged with what its submodules use), no folder with more than 12
source files, no source file over 600 lines. Exit 1 naming what is wrong.

A module's imports are the `crate::a::b` and `super::…` paths in its files (comments
stripped), resolved to module paths; `use` of a child module counts for nothing (a parent
owning its children is no cycle)."""
import pathlib, re, sys

MAX_FILES, MAX_LINES = 12, 600
root = pathlib.Path(__file__).resolve().parent.parent
problems = []

def module_of(src, f):
    parts = list(f.relative_to(src).with_suffix("").parts)
    if parts[-1] in ("mod", "lib", "main"):
        parts = parts[:-1]
    return tuple(parts)

for crate in sorted((root / "crates").iterdir()):
    src = crate / "src"
    if not src.is_dir():
        continue
    files = sorted(src.rglob("*.rs"))
    mods = {module_of(src, f): f for f in files}
    for d in {f.parent for f in files}:
        n = len(list(d.glob("*.rs")))
        if n > MAX_FILES:
            problems.append(f"{d.relative_to(root)}: {n} source files (at most {MAX_FILES})")
    edges = set()
    for m, f in mods.items():
        text = f.read_text()
        lines = text.count("\n")
        if lines > MAX_LINES:
            problems.append(f"{f.relative_to(root)}: {lines} lines (at most {MAX_LINES})")
        # Test modules may reach anywhere.
        if f.name == "tests.rs" or "tests" in f.relative_to(src).parts[:-1]:
            continue
        text = re.split(r"#\[cfg\(test\)\]", text)[0]
        text = re.sub(r"//[^\n]*", "", text)
        for path in re.findall(r"\b((?:crate|super)(?:::\w+)+)", text):
            segs = path.split("::")
            if segs[0] == "crate":
                target, rest = (), segs[1:]
            else:
                target = m
                while segs and segs[0] == "super":
                    target = target[:-1]
                    segs = segs[1:]
                rest = segs
            for s in rest:
                if target + (s,) in mods:
                    target = target + (s,)
                else:
                    break
            edges.add((m, target))
    # Charge each edge to the pair of distinct siblings under the common ancestor.
    pairs = set()
    for a, b in edges:
        k = 0
        while k < min(len(a), len(b)) and a[k] == b[k]:
            k += 1
        if k < len(a) and k < len(b):
            pairs.add((a[: k + 1], b[: k + 1]))
    for a, b in sorted(pairs):
        if (b, a) in pairs and a < b:
            problems.append(f"{crate.name}: modules {'::'.join(a)} and {'::'.join(b)} import each other")

for p in problems:
    print(p)
sys.exit(1 if problems else 0)
