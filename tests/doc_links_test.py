#!/usr/bin/env python3
"""Every relative link in the repository's Markdown files resolves (ctest docs.links).

Usage: doc_links_test.py ROOT [FILE.md ...]

Without FILE arguments every *.md under ROOT is checked (build/, out/ and hidden
folders left out). A link is `[text](target)`, `![alt](target)` or a reference
definition `[label]: target`, outside code fences and code spans. Links with a
scheme (https:, mailto:) are not followed. A relative target must name an
existing file or folder; a `#anchor` (alone, or after a .md target) must be a
heading of that file as GitHub names it: lower case, punctuation other than '-'
and '_' dropped, spaces turned into '-', and a repeated heading suffixed -1, -2.
Each broken link is one line `FILE:LINE: message`; exit 1 if there is any.
"""

import os
import re
import sys
from collections import Counter

FENCE = re.compile(r"^\s*(```|~~~)")
HEADING = re.compile(r"^ {0,3}(#{1,6})\s+(.*?)\s*#*\s*$")
INLINE_LINK = re.compile(r"!?\[(?:[^\[\]]|\[[^\]]*\])*\]\(\s*<?([^)\s>]*)>?(?:\s+\"[^\"]*\")?\s*\)")
REFERENCE_DEF = re.compile(r"^ {0,3}\[[^\]]+\]:\s*<?(\S+?)>?(?:\s+\".*\")?\s*$")
CODE_SPAN = re.compile(r"(`+)(?:(?!\1)[\s\S])+?\1")
SCHEME = re.compile(r"^[A-Za-z][A-Za-z0-9+.-]*:")


def prose_lines(text):
    """(line number, line) of the lines outside code fences."""
    in_fence = False
    for number, line in enumerate(text.split("\n"), start=1):
        if FENCE.match(line):
            in_fence = not in_fence
            continue
        if not in_fence:
            yield number, line


def github_anchor(heading):
    """The id GitHub gives a heading's text (before de-duplication)."""
    text = re.sub(r"!?\[([^\]]*)\]\([^)]*\)", r"\1", heading)  # a link counts by its text
    text = re.sub(r"<[^>]+>", "", text).lower()
    text = "".join(c for c in text if c.isalnum() or c in " -_")
    return text.replace(" ", "-")


def anchors_of(path, cache={}):
    if path not in cache:
        with open(path, encoding="utf-8") as f:
            text = f.read()
        seen = Counter()
        anchors = set()
        for _, line in prose_lines(text):
            match = HEADING.match(line)
            if not match:
                continue
            base = github_anchor(match.group(2))
            anchors.add(base if seen[base] == 0 else f"{base}-{seen[base]}")
            seen[base] += 1
        cache[path] = anchors
    return cache[path]


def paragraphs(text):
    """(first line number, text) of each run of non-blank lines outside code fences."""
    start, lines = None, []
    for number, line in prose_lines(text):
        if line.strip():
            if start is None:
                start = number
            lines.append(line)
            continue
        if lines:
            yield start, "\n".join(lines)
        start, lines = None, []
    if lines:
        yield start, "\n".join(lines)


def links_of(text):
    """(line number, target) of every link; a link's text may wrap over lines."""
    for start, paragraph in paragraphs(text):
        for offset, line in enumerate(paragraph.split("\n")):
            definition = REFERENCE_DEF.match(line)
            if definition:
                yield start + offset, definition.group(1)
        # A code span is blanked out, keeping its newlines so line numbers stay right.
        prose = CODE_SPAN.sub(lambda m: re.sub(r"[^\n]", " ", m.group(0)), paragraph)
        for match in INLINE_LINK.finditer(prose):
            yield start + prose.count("\n", 0, match.start(1)), match.group(1)


def broken_links(md_file, root):
    with open(md_file, encoding="utf-8") as f:
        text = f.read()
    shown = os.path.relpath(md_file, root)
    for number, target in links_of(text):
        if not target or SCHEME.match(target):
            continue
        path_part, _, anchor = target.partition("#")
        resolved = (
            os.path.normpath(os.path.join(os.path.dirname(md_file), path_part))
            if path_part
            else md_file
        )
        if not os.path.exists(resolved):
            yield f"{shown}:{number}: link to '{target}': no file {os.path.relpath(resolved, root)}"
            continue
        if anchor and (resolved.endswith(".md") or resolved == md_file) and anchor not in anchors_of(resolved):
            yield f"{shown}:{number}: link to '{target}': {os.path.relpath(resolved, root)} has no heading '#{anchor}'"


def markdown_files(root):
    for folder, subfolders, files in os.walk(root):
        subfolders[:] = sorted(
            d for d in subfolders
            if not d.startswith(".") and not (folder == root and d in ("build", "out"))
        )
        for name in sorted(files):
            if name.endswith(".md"):
                yield os.path.join(folder, name)


def main(argv):
    if len(argv) < 2:
        print(__doc__.strip(), file=sys.stderr)
        return 2
    root = os.path.abspath(argv[1])
    files = [os.path.abspath(f) for f in argv[2:]] or list(markdown_files(root))
    problems = [p for f in files for p in broken_links(f, root)]
    for problem in problems:
        print(problem)
    count = sum(1 for f in files for _ in links_of(open(f, encoding="utf-8").read()))
    print(f"{len(files)} Markdown files, {count} links, {len(problems)} broken links")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
