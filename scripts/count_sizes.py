#!/usr/bin/env python3
"""Lists the .cpp files over 600 lines and the functions over 100 lines.

Usage: scripts/count_sizes.py [--max-file-lines N] [--max-function-lines N] [DIR|FILE ...]
       (default: src/ beside this script)

A function's length runs from the first line of its signature to the line of
its closing brace, both counted (what an editor shows). Functions are found by
a brace-matching scan that skips comments, string and character literals (raw
strings too: flypath keeps scripts in them) and preprocessor lines. A brace
opens a function body when the declaration before it ends in a parameter list
(with qualifiers, a trailing return type or a constructor's initializers);
namespace, class, struct, union and enum bodies are scanned for the functions
they define; any other brace (an initializer) belongs to the declaration.
Lambdas and local classes count as part of the function they are in. Catch2's
TEST_CASE(...) { } counts as a function.

Prints one line per file or function over its limit, then a summary line, and
exits 1 when anything is over, 0 when nothing is (2 on bad arguments).
"""

import argparse
import os
import re
import sys

SOURCE_SUFFIXES = (".cpp", ".h")
CONTAINER = re.compile(
    r"^(?:template\s*<.*>\s*)?(?:(?:inline|export)\s+)?"
    r"(?:namespace\b|extern\s*\"C\"\s*$|(?:typedef\s+)?(?:class|struct|union|enum)\b)",
    re.S,
)
QUALIFIERS = re.compile(
    r"(?:\s*(?:const|volatile|noexcept(?:\s*\([^()]*\))?|override|final|mutable|&&?|"
    r"throw\s*\([^()]*\)))*\s*$"
)


def strip_code(text):
    """The text with comments, literals and preprocessor lines blanked out
    (newlines kept, so line numbers stay)."""
    out = []
    i, n = 0, len(text)
    line_start = True
    while i < n:
        c = text[i]
        if line_start and c == "#":
            # A preprocessor line, with its continuations.
            while i < n and text[i] != "\n":
                if text[i] == "\\" and i + 1 < n and text[i + 1] == "\n":
                    out.append("\n")
                    i += 2
                    continue
                i += 1
            continue
        if c == "\n":
            out.append(c)
            line_start = True
            i += 1
            continue
        if c in " \t":
            out.append(c)
            i += 1
            continue
        line_start = False
        if text.startswith("//", i):
            while i < n and text[i] != "\n":
                i += 1
            continue
        if text.startswith("/*", i):
            end = text.find("*/", i + 2)
            end = n if end < 0 else end + 2
            out.append(re.sub(r"[^\n]", " ", text[i:end]))
            i = end
            continue
        raw = re.match(r'(?:u8|u|U|L)?R"([^()\\ \t\n]{0,16})\(', text[i:i + 24])
        if raw and (i == 0 or not (text[i - 1].isalnum() or text[i - 1] == "_")):
            close = ")" + raw.group(1) + '"'
            end = text.find(close, i + raw.end())
            end = n if end < 0 else end + len(close)
            out.append('""' + re.sub(r"[^\n]", " ", text[i:end])[2:])
            i = end
            continue
        if c in "\"'":
            if c == "'" and i > 0 and text[i - 1].isalnum():
                # A digit separator (1'000'000), not a character literal.
                out.append(" ")
                i += 1
                continue
            j = i + 1
            while j < n and text[j] != c and text[j] != "\n":
                j += 2 if text[j] == "\\" else 1
            out.append(c + " " * (min(j, n - 1) - i - 1) + c)
            i = j + 1
            continue
        out.append(c)
        i += 1
    return "".join(out)


def depth_zero(text):
    """`text` with everything inside (), [], {} and <...> of templates removed
    (a rough cut, enough to read a declaration's shape)."""
    result = []
    depth = 0
    for ch in text:
        if ch in "([{":
            if depth == 0:
                result.append(ch)
            depth += 1
        elif ch in ")]}":
            depth = max(0, depth - 1)
            if depth == 0:
                result.append(ch)
        elif depth == 0:
            result.append(ch)
    return "".join(result)


def opens_function(decl):
    """Whether a brace after declaration text `decl` opens a function body."""
    flat = " ".join(depth_zero(decl).split())
    if not flat or "(" not in flat:
        return False
    if re.match(r"^(?:return|case|else|do)\b", flat):
        return False
    before_paren = flat.split("(", 1)[0]
    if "=" in before_paren.replace("operator=", "").replace("==", "").replace("!=", ""):
        return False  # an initializer: int x = f(...) {..} does not occur
    body = QUALIFIERS.sub("", flat)
    if body.endswith(")"):
        return True
    if re.search(r"\)\s*(?:const\s*)?(?:noexcept\s*)?->", flat):
        return True  # a trailing return type
    # A constructor's initializer list: f(...) : a_(x), b_{y}
    return bool(re.search(r"\)\s*:(?!:)", flat)) and re.search(r"[)}]$", flat) is not None


def function_name(decl):
    flat = " ".join(re.sub(r"template\s*<[^{};]*?>\s*(?=[A-Za-z_])", "", decl).split())
    # The name is what stands before the first parameter list at depth zero.
    depth = 0
    for k, ch in enumerate(flat):
        if ch in "<[":
            depth += 1
        elif ch in ">]":
            depth = max(0, depth - 1)
        elif ch == "(" and depth == 0:
            head = flat[:k].rstrip()
            if head.endswith("operator"):
                continue
            match = re.search(r"((?:[A-Za-z_~][\w]*\s*(?:<[^()]*>)?\s*::\s*)*"
                              r"(?:operator\s*\S+|~?[A-Za-z_]\w*))$", head)
            return match.group(1).replace(" ", "") if match else head
    return flat[:40]


def functions(path):
    """(first line, last line, name) of each function defined in `path`."""
    with open(path, encoding="utf-8", errors="replace") as f:
        code = strip_code(f.read())
    found = []
    # Each open brace: ("container" | "function" | "other", start line, name).
    stack = []
    decl_start = None  # offset where the current declaration began
    line = 1
    inside_function = 0
    for i, ch in enumerate(code):
        if ch == "\n":
            line += 1
            continue
        if inside_function:
            if ch == "{":
                stack.append(("other", line, None))
            elif ch == "}":
                kind, start, name = stack.pop()
                if kind == "function":
                    inside_function -= 1
                    found.append((start, line, name))
                    decl_start = None
            continue
        if ch == "{":
            decl = code[decl_start:i] if decl_start is not None else ""
            flat = " ".join(decl.split())
            if decl_start is not None and opens_function(decl) and not CONTAINER.match(flat):
                # The signature's first line (decl starts at its first character).
                start = line - code[decl_start:i].lstrip().count("\n")
                stack.append(("function", start, function_name(flat)))
                inside_function += 1
            elif decl_start is None or CONTAINER.match(flat):
                stack.append(("container", line, None))
                decl_start = None
            else:
                stack.append(("other", line, None))
        elif ch == "}":
            if stack:
                kind, _, _ = stack.pop()
                if kind == "container":
                    decl_start = None
        elif ch == ";":
            if not stack or stack[-1][0] == "container":
                decl_start = None
        elif not ch.isspace() and decl_start is None:
            if not stack or stack[-1][0] == "container":
                decl_start = i
        # Access specifiers end a declaration's start too.
        if ch == ":" and decl_start is not None and (not stack or stack[-1][0] == "container"):
            if re.fullmatch(r"\s*(?:public|private|protected)\s*:", code[decl_start:i + 1]):
                decl_start = None
    return found


def source_files(paths):
    for p in paths:
        if os.path.isfile(p):
            yield p
            continue
        for root, dirs, files in os.walk(p):
            dirs.sort()
            for name in sorted(files):
                if name.endswith(SOURCE_SUFFIXES):
                    yield os.path.join(root, name)


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--max-file-lines", type=int, default=600)
    parser.add_argument("--max-function-lines", type=int, default=100)
    parser.add_argument("paths", nargs="*")
    args = parser.parse_args()
    paths = args.paths or [os.path.join(here, "..", "src")]

    long_files = 0
    long_functions = 0
    for path in source_files(paths):
        shown = os.path.relpath(path)
        with open(path, "rb") as f:
            lines = f.read().count(b"\n")
        if path.endswith(".cpp") and lines > args.max_file_lines:
            print(f"{shown}: {lines} lines (file over {args.max_file_lines})")
            long_files += 1
        for start, end, name in functions(path):
            length = end - start + 1
            if length > args.max_function_lines:
                print(f"{shown}:{start}: {name}: {length} lines "
                      f"(function over {args.max_function_lines})")
                long_functions += 1
    print(f"{long_files} .cpp file(s) over {args.max_file_lines} lines, "
          f"{long_functions} function(s) over {args.max_function_lines} lines")
    return 1 if long_files or long_functions else 0


if __name__ == "__main__":
    sys.exit(main())
