#!/usr/bin/env python3
"""Checks the relative links of the project's Markdown: README.md, docs/*.md and results/**/*.md.

For every link or image `[text](target)` (and reference definition `[id]: target`) whose target
is relative (no scheme such as http:, https: or mailto:), the target must exist, relative to the
Markdown file's folder; a `#anchor` must be the GitHub slug of one of the target's headings (a
bare `#anchor` is looked up in the file itself). Links inside fenced code blocks and inline code
are not links and are skipped.

Slugs as GitHub makes them: the heading's text, lower-cased; every character that is not a letter,
a digit (any script), a space, a hyphen or an underscore removed; spaces turned into hyphens; the
second heading with the same slug gets -1, the third -2, and so on.

Source paths named in inline code (`crates/solver/src/curve/shape.rs`, `scripts/scale.sh`,
`tests/damage.rs`: a path under crates/, scripts/ or tests/ ending in a source extension) must
exist too, so that a moved file does not leave the manual pointing at nothing.

Prints `FILE:LINE: dead link TARGET (reason)` for each dead link and exits 1 if there is any,
else prints `links: N checked, 0 dead` and exits 0.

Usage (from anywhere): python3 scripts/check-links.py
Python 3 standard library only.
"""
import glob
import os
import re
import sys
import unicodedata
from urllib.parse import unquote

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

FENCE = re.compile(r"^ {0,3}(`{3,}|~{3,})")
ATX = re.compile(r"^ {0,3}(#{1,6})(?:[ \t]+(.*?))?(?:[ \t]+#+)?[ \t]*$")
SETEXT = re.compile(r"^ {0,3}(=+|-+)[ \t]*$")
# [text](target "title") and ![alt](target); the text may hold one level of brackets.
INLINE = re.compile(r"!?\[(?:[^\[\]]|\[[^\[\]]*\])*\]\(\s*(<[^>]*>|[^\s()]*(?:\([^\s()]*\)[^\s()]*)*)(?:\s+(?:\"[^\"]*\"|'[^']*'|\([^)]*\)))?\s*\)")
REFDEF = re.compile(r"^ {0,3}\[[^\]]+\]:\s*(<[^>]*>|\S+)")
SCHEME = re.compile(r"^[A-Za-z][A-Za-z0-9+.-]*:")
CODE_SPAN = re.compile(r"(`+)(.+?)(?<!`)\1(?!`)")
# A source path in inline code: crates/…, scripts/… or tests/… with a source extension.
CODE_PATH = re.compile(r"^(?:crates|scripts|tests)/[A-Za-z0-9_./-]+\.(?:rs|py|sh|toml|sbatch|js|css)$")


def lines_outside_fences(text):
    """(line number, line) for every line that is not inside a fenced code block."""
    fence = None
    for number, line in enumerate(text.split("\n"), 1):
        m = FENCE.match(line)
        if fence is None:
            if m:
                fence = m.group(1)
                continue
            yield number, line
        elif m and m.group(1)[0] == fence[0] and len(m.group(1)) >= len(fence) \
                and line.strip() == m.group(1):
            fence = None


def blank_code_spans(line):
    """The line with each inline code span replaced by x's of the same length."""
    return CODE_SPAN.sub(lambda m: "x" * len(m.group(0)), line)


def slug(heading):
    """GitHub's anchor for a heading's text."""
    # The rendered text: links and images become their text, emphasis and code marks go below.
    text = re.sub(r"!?\[([^\]]*)\]\([^)]*\)", r"\1", heading)
    text = re.sub(r"<[^>]+>", "", text)
    text = text.strip().lower()
    kept = []
    for ch in text:
        cat = unicodedata.category(ch)
        if ch in " -_" or cat[0] in "LN" or cat == "Mn":
            kept.append(ch)
    return "".join(kept).replace(" ", "-")


_anchors = {}


def anchors(path):
    """The set of heading slugs of a Markdown file."""
    if path not in _anchors:
        seen = {}
        found = set()
        previous = None
        with open(path, encoding="utf-8") as f:
            text = f.read()
        for _, line in lines_outside_fences(text):
            title = None
            m = ATX.match(line)
            if m:
                title = m.group(2) or ""
            elif previous is not None and previous.strip() and SETEXT.match(line) \
                    and not ATX.match(previous) and not previous.lstrip().startswith(("-", "*", ">", "|")):
                title = previous
            previous = line
            if title is None:
                continue
            s = slug(title)
            if s in seen:
                seen[s] += 1
                s = f"{s}-{seen[s]}"
            else:
                seen[s] = 0
            found.add(s)
        _anchors[path] = found
    return _anchors[path]


def targets(text):
    """(line number, target) of every link outside code."""
    for number, line in lines_outside_fences(text):
        plain = blank_code_spans(line)
        m = REFDEF.match(plain)
        if m:
            yield number, m.group(1)
            continue
        for m in INLINE.finditer(plain):
            yield number, m.group(1)


def check(md, rel, dead):
    with open(md, encoding="utf-8") as f:
        text = f.read()
    count = 0
    for number, target in targets(text):
        target = target.strip()
        if target.startswith("<") and target.endswith(">"):
            target = target[1:-1]
        if not target or SCHEME.match(target):
            continue
        count += 1
        path, _, anchor = target.partition("#")
        path, anchor = unquote(path), unquote(anchor)
        file = os.path.normpath(os.path.join(os.path.dirname(md), path)) if path else md
        reason = None
        if not os.path.exists(file):
            reason = "no such file"
        elif anchor:
            if os.path.isdir(file):
                reason = "anchor on a folder"
            elif not file.lower().endswith((".md", ".markdown")):
                reason = "anchor into a file that is not Markdown"
            elif anchor not in anchors(file):
                reason = f"no heading #{anchor} in {os.path.relpath(file, ROOT)}"
        if reason:
            dead.append(f"{rel}:{number}: dead link {target} ({reason})")
    for number, line in lines_outside_fences(text):
        for m in CODE_SPAN.finditer(line):
            path = m.group(2).strip()
            if CODE_PATH.match(path):
                count += 1
                if not os.path.exists(os.path.join(ROOT, path)):
                    dead.append(f"{rel}:{number}: dead path {path} (no such file)")
    return count


def main():
    files = [os.path.join(ROOT, "README.md")]
    files += sorted(glob.glob(os.path.join(ROOT, "docs", "*.md")))
    files += sorted(glob.glob(os.path.join(ROOT, "results", "**", "*.md"), recursive=True))
    dead = []
    checked = 0
    for md in files:
        if os.path.isfile(md):
            checked += check(md, os.path.relpath(md, ROOT), dead)
    for d in dead:
        print(d)
    if dead:
        print(f"links: {checked} checked, {len(dead)} dead")
        return 1
    print(f"links: {checked} checked, 0 dead")
    return 0


if __name__ == "__main__":
    sys.exit(main())
