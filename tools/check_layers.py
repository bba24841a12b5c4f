#!/usr/bin/env python3
"""Fails on any #include "..." that runs up a layer or sideways between peers.

Reads every quoted include under the source folders, resolves it to the folder that holds
the included file, and checks it against the layer map (tools/layers.txt). Includes are bare
names over several -I paths today, so a name is resolved the way the compiler would find it:
beside the including file first, else by searching the source folders; a name that two
folders hold is reported as ambiguous. The violations that exist today are listed in the
baseline (tools/layers-baseline.txt), which may only shrink: an entry that no longer occurs
fails too.

    tools/check_layers.py [--root DIR] [--map FILE] [--baseline FILE]

Exit status 0 when the tree keeps to the map and the baseline, 1 otherwise.
"""
import argparse
import os
import re
import sys
from pathlib import Path

SOURCE_FOLDERS = ["renderer", "shaders", "proto", "farm", "video", "server", "worker", "client", "scenes", "bench", "tests"]
SOURCE_SUFFIXES = {".h", ".hpp", ".c", ".cc", ".cpp", ".def", ".inc"}
INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"')
TOOLS = Path(__file__).resolve().parent


class LayerMap:
    """The layers, what each may include (closed over the layers it names), generated headers."""

    def __init__(self, path):
        self.reach = {}  # layer -> the layers it may include, itself left out
        self.wildcards = {}  # "tests" -> reach of every folder under tests/
        self.generated = {}  # header name -> owning layer
        for number, line in enumerate(path.read_text().splitlines(), 1):
            line = line.split("#", 1)[0].strip()
            if not line:
                continue
            name, _, below = line.partition(":")
            name, below = name.strip(), below.split()
            where = f"{path}:{number}"
            if name.startswith("generated "):
                self.generated[name.split(None, 1)[1]] = below[0]
                continue
            reach = set()
            for lower in below:
                if lower not in self.reach:
                    raise SystemExit(f"{where}: {name} names {lower}, which is not a layer listed above it")
                reach |= {lower} | self.reach[lower]
            if name.endswith("/*"):
                self.wildcards[name[:-2]] = reach
            self.reach[name] = reach

    def layer_of(self, folder):
        """The layer a folder belongs to: the longest layer name that is it or holds it."""
        parts = folder.split("/")
        for n in range(len(parts), 0, -1):
            prefix = "/".join(parts[:n])
            if prefix in self.wildcards and n < len(parts):
                return "/".join(parts[: n + 1])
            if prefix in self.reach:
                return prefix
        return None

    def may_include(self, upper, lower):
        return upper == lower or lower in self.reach_of(upper)

    def reach_of(self, layer):
        if layer in self.reach:
            return self.reach[layer]
        return self.wildcards[layer.rsplit("/", 1)[0]]


def source_files(root):
    for top in SOURCE_FOLDERS:
        for folder, subfolders, names in os.walk(root / top):
            subfolders.sort()  # a stable order of the report
            for name in sorted(names):
                yield (Path(folder) / name).relative_to(root)


def resolve(include, includer, files_by_name):
    """The folders that could hold `include` as written in `includer` (one unless ambiguous)."""
    beside = os.path.normpath(includer.parent / include)
    if beside in files_by_name["paths"]:
        return [os.path.dirname(beside)]
    found = {
        os.path.dirname(path)
        for path in files_by_name["names"].get(os.path.basename(include), [])
        if path == include or path.endswith("/" + include)
    }
    return sorted(found)


def read_baseline(path):
    entries = {}
    for number, line in enumerate(path.read_text().splitlines(), 1):
        entry = line.split("#", 1)[0].split()
        if entry and len(entry) != 2:
            raise SystemExit(f"{path}:{number}: expected FILE INCLUDE  # reason")
        if entry:
            entries[(entry[0], entry[1])] = number
    return entries


def findings(root, layers, baseline):
    all_files = list(source_files(root))
    index = {"paths": {str(p) for p in all_files}, "names": {}}
    for path in all_files:
        index["names"].setdefault(path.name, []).append(str(path))
    problems, seen = [], set()
    for path in all_files:
        if path.suffix not in SOURCE_SUFFIXES:
            continue
        upper = layers.layer_of(str(path.parent))
        if upper is None:
            problems.append(f"{path}: its folder is in no layer of the map")
            continue
        for number, line in enumerate((root / path).read_text(errors="replace").splitlines(), 1):
            match = INCLUDE.match(line)
            if not match:
                continue
            include = match.group(1)
            where = f'{path}:{number}: #include "{include}"'
            key = (str(path), include)
            folders = resolve(include, path, index)
            if not folders and include in layers.generated:
                folders = [layers.generated[include]]
            if not folders:
                problems.append(f"{where} names no file of the source folders")
                continue
            if len(folders) > 1:
                problem = f"{where} is ambiguous: {', '.join(folders)} hold it"
            else:
                lower = layers.layer_of(folders[0])
                if lower is None or layers.may_include(upper, lower):
                    continue
                direction = "up" if layers.may_include(lower, upper) else "sideways"
                problem = f"{where} runs {direction}: {upper} may not include {lower}"
            if key in baseline:
                seen.add(key)
            else:
                problems.append(problem)
    return problems, seen


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n", 1)[0])
    parser.add_argument("--root", type=Path, default=TOOLS.parent, help="the checkout (default: this script's)")
    parser.add_argument("--map", type=Path, default=TOOLS / "layers.txt")
    parser.add_argument("--baseline", type=Path, default=TOOLS / "layers-baseline.txt")
    args = parser.parse_args()
    baseline = read_baseline(args.baseline)
    problems, seen = findings(args.root.resolve(), LayerMap(args.map), baseline)
    for key, number in sorted(baseline.items(), key=lambda item: item[1]):
        if key not in seen:
            problems.append(f"{args.baseline}:{number}: {key[0]} {key[1]} no longer occurs: remove it from the baseline")
    for problem in problems:
        print(problem)
    print(f"layers: {len(problems)} problem(s), {len(seen)} known violation(s) in the baseline")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
