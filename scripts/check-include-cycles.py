#!/usr/bin/env python3
"""Fails when the quoted includes among app/'s files form a cycle.

Headers and their sources are one node (foo.hpp + foo.cpp): a cycle between
two such pairs is what makes a room hard to read, even when the compiler
accepts it. Prints each cycle found and exits 1, else exits 0.
"""
import os
import re
import sys

root = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "app")
include = re.compile(r'^\s*#\s*include\s+"([^"]+)"')

files = {}
for folder, _, names in os.walk(root):
    for name in names:
        if name.endswith((".hpp", ".cpp")):
            files[name] = os.path.join(folder, name)

def node(name):
    return os.path.splitext(name)[0]

edges = {}
for name, path in files.items():
    out = edges.setdefault(node(name), set())
    with open(path, encoding="utf-8") as f:
        for line in f:
            m = include.match(line)
            if m:
                target = os.path.basename(m.group(1))
                if target in files and node(target) != node(name):
                    out.add(node(target))

cycles, state, stack = [], {}, []

def visit(n):
    state[n] = "open"
    stack.append(n)
    for m in sorted(edges.get(n, ())):
        if state.get(m) == "open":
            cycles.append(stack[stack.index(m):] + [m])
        elif m not in state:
            visit(m)
    stack.pop()
    state[n] = "done"

for n in sorted(edges):
    if n not in state:
        visit(n)
for c in cycles:
    print("include cycle: " + " -> ".join(c))
sys.exit(1 if cycles else 0)
