#!/usr/bin/env python3
"""Holds the source tree to its declared layers (docs/ARCHITECTURE.md).

The build declares each layer (a folder or a file of the tree) and the layers whose headers it may
include; CMake writes the declarations into BUILD/layers.txt, one per line: NAME PATH LAYER...
This check fails (exit 1) when
  - a file includes a project header of a layer that its own layer does not list (a layer above it,
    or a sibling), reported as FILE:LINE:COL;
  - a declaration names an undeclared layer, or the declarations have a cycle;
  - a C++ file under a layered folder (sim/, render/, app/) belongs to no declared layer.
Usage: check_layering.py --layers BUILD/layers.txt --root SOURCE_DIR
"""
import argparse
import os
import re
import sys

INCLUDE = re.compile(r'^\s*#\s*include\s*"([^"]+)"')
SOURCE_SUFFIXES = ('.cpp', '.hpp', '.inc', '.h')


def read_layers(path):
    layers = {}
    with open(path, encoding='utf-8') as f:
        for number, line in enumerate(f, 1):
            words = line.split()
            if not words:
                continue
            if len(words) < 2:
                raise SystemExit(f'{path}:{number}:1: a declaration needs a name and a path')
            layers[words[0]] = (words[1].rstrip('/'), words[2:])
    return layers


def layer_of(relative, layers):
    """The layer whose path is the longest prefix of the repository-relative path, or None."""
    best, best_length = None, -1
    for name, (path, _) in layers.items():
        if (relative == path or relative.startswith(path + '/')) and len(path) > best_length:
            best, best_length = name, len(path)
    return best


def find_cycle(layers):
    state = {}

    def visit(name, trail):
        state[name] = 'open'
        for dep in layers[name][1]:
            if dep not in layers:
                continue
            if state.get(dep) == 'open':
                return trail + [name, dep]
            if dep not in state:
                cycle = visit(dep, trail + [name])
                if cycle:
                    return cycle
        state[name] = 'done'
        return None

    for name in sorted(layers):
        if name not in state:
            cycle = visit(name, [])
            if cycle:
                return cycle[cycle.index(cycle[-1]):]
    return None


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument('--layers', required=True)
    parser.add_argument('--root', required=True)
    args = parser.parse_args()
    layers = read_layers(args.layers)
    root = os.path.abspath(args.root)
    problems = []
    for name, (path, deps) in sorted(layers.items()):
        for dep in deps:
            if dep not in layers:
                problems.append(f'{args.layers}:1:1: layer {name} lists {dep}, which is not a declared layer')
    cycle = find_cycle(layers)
    if cycle:
        problems.append(f'{args.layers}:1:1: the layers have a cycle: {" -> ".join(cycle)}')
    tops = sorted({path.split('/')[0] for path, _ in layers.values()})
    files = 0
    for top in tops:
        for folder, dirs, names in os.walk(os.path.join(root, top)):
            dirs.sort()
            for file_name in sorted(names):
                if not file_name.endswith(SOURCE_SUFFIXES):
                    continue
                full = os.path.join(folder, file_name)
                relative = os.path.relpath(full, root)
                own = layer_of(relative, layers)
                if own is None:
                    problems.append(f'{relative}:1:1: belongs to no declared layer (declare its folder as a library)')
                    continue
                files += 1
                allowed = set(layers[own][1]) | {own}
                with open(full, encoding='utf-8', errors='replace') as f:
                    for number, line in enumerate(f, 1):
                        m = INCLUDE.match(line)
                        if not m:
                            continue
                        header = m.group(1)
                        target = layer_of(header, layers)
                        if target is None or target in allowed:
                            continue
                        column = line.index('"') + 1
                        listed = ' '.join(layers[own][1]) or 'none'
                        problems.append(f'{relative}:{number}:{column}: layer {own} includes "{header}" of layer '
                                        f'{target}, which it does not list (its layers: {listed})')
    for problem in problems:
        print(problem, file=sys.stderr)
    if problems:
        print(f'check_layering: {len(problems)} layering violations', file=sys.stderr)
        return 1
    print(f'check_layering: {files} files in {len(layers)} layers, no violation')
    return 0


if __name__ == '__main__':
    sys.exit(main())
