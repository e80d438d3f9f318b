#!/usr/bin/env python3
"""Lists the C++ functions longer than a limit (default 120 lines).

Usage: scripts/long-functions.py [--limit N] [FOLDER ...]
Folders default to the project's non-GUI code: engine tools imaging
app/base app/document app/library app/cli content.

A function is a brace block opened outside any other function (at file,
namespace or class level) that is not a namespace, class, struct, union or
enum body, nor an initializer (`= {`). Its length runs from the line its
signature starts on to its closing brace. Comments, strings and character
literals are blanked first, so braces in them do not count. A heuristic,
not a parser: it reads the shapes this project writes. Prints one line a
function, longest first, and exits 1 when any is over the limit.
"""
import os
import re
import sys

DEFAULT_FOLDERS = ["engine", "tools", "imaging", "app/base", "app/document", "app/library", "app/cli", "content"]
CONTAINER = re.compile(r"\b(namespace|class|struct|union|enum)\b")


def blank_comments_and_strings(text):
    """The text with comments, strings and char literals turned to spaces (newlines kept)."""
    out = []
    i, n = 0, len(text)
    while i < n:
        c = text[i]
        if text.startswith("//", i):
            j = text.find("\n", i)
            j = n if j < 0 else j
            out.append(" " * (j - i))
            i = j
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            out.append("".join(ch if ch == "\n" else " " for ch in text[i:j]))
            i = j
        elif text.startswith('R"', i):
            m = re.match(r'R"([^(\s]*)\(', text[i:])
            if not m:
                out.append(c)
                i += 1
                continue
            end = ")" + m.group(1) + '"'
            j = text.find(end, i + m.end())
            j = n if j < 0 else j + len(end)
            out.append("".join(ch if ch == "\n" else " " for ch in text[i:j]))
            i = j
        elif c in "\"'":
            if c == "'" and i > 0 and (text[i - 1].isalnum()):  # digit separator 1'000
                out.append(" ")
                i += 1
                continue
            j = i + 1
            while j < n and text[j] != c and text[j] != "\n":
                j += 2 if text[j] == "\\" else 1
            j = min(j + 1, n)
            out.append(" " * (j - i))
            i = j
        else:
            out.append(c)
            i += 1
    return "".join(out)


def functions(text):
    """(start line, end line, signature) of every function body in the text."""
    code = blank_comments_and_strings(text)
    line_of = []
    line = 1
    for ch in code:
        line_of.append(line)
        line += ch == "\n"
    found = []
    stack = []  # one entry a brace: "container", "function" or "other"
    statement_start = 0  # where the text before the current brace began
    in_function = 0
    for i, ch in enumerate(code):
        if ch in ";":
            if not in_function:
                statement_start = i + 1
        elif ch == "{":
            if in_function:
                stack.append("other")
                continue
            head = code[statement_start:i]
            stripped = head.strip()
            if CONTAINER.search(head) and not stripped.endswith(")") and "(" not in head.split("{")[0][-1:]:
                kind = "container"
            elif stripped.endswith("=") or not stripped or stripped.endswith(",") and "(" not in stripped:
                kind = "other"
            elif ")" in stripped:
                kind = "function"
            else:
                kind = "other"
            stack.append(kind)
            if kind == "function":
                in_function = 1
                start = statement_start + (len(head) - len(head.lstrip()))
                found.append([line_of[min(start, len(code) - 1)], None, " ".join(stripped.split())[:100]])
            else:
                statement_start = i + 1
        elif ch == "}":
            if not stack:
                continue
            kind = stack.pop()
            if kind == "function":
                in_function = 0
                found[-1][1] = line_of[i]
            if not in_function:
                statement_start = i + 1
    return [(s, e, sig) for s, e, sig in found if e is not None]


def main(argv):
    limit = 120
    folders = []
    it = iter(argv)
    for a in it:
        if a == "--limit":
            limit = int(next(it))
        else:
            folders.append(a)
    root = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")
    folders = folders or DEFAULT_FOLDERS
    rows = []
    for folder in folders:
        for dirpath, _, names in os.walk(os.path.join(root, folder)):
            for name in sorted(names):
                if not name.endswith((".cpp", ".hpp", ".h", ".cc")):
                    continue
                path = os.path.join(dirpath, name)
                with open(path, encoding="utf-8", errors="replace") as f:
                    text = f.read()
                for start, end, sig in functions(text):
                    length = end - start + 1
                    if length > limit:
                        rows.append((length, os.path.relpath(path, root), start, sig))
    for length, path, start, sig in sorted(rows, reverse=True):
        print(f"{length:5d}  {path}:{start}  {sig}")
    return 1 if rows else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
