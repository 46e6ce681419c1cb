#!/usr/bin/env python3
"""Checks that the project's includes run downward only.

The layers, lowest first: core/base < core/image < core/gl < core/lens < core/scene <
core/graph < passes < apps. A file may include its own layer and those below it, each by the
part's name ("graph/executor.h", "shared/splat_list.h"); core never includes passes or apps,
and only the viewer (apps/viewer) includes GLFW. Prints every offending line and exits 1.
"""
import pathlib
import re
import sys

CORE_PARTS = ["base", "image", "gl", "lens", "scene", "graph"]
RANK = {part: i for i, part in enumerate(CORE_PARTS)}
PASSES_RANK = len(CORE_PARTS)
APPS_RANK = PASSES_RANK + 1
INCLUDE = re.compile(r'^\s*#\s*include\s+([<"])([^>"]+)[>"]')


def layer_of(root, path):
    """(rank, name) of the layer a source file belongs to, or None outside the layers."""
    rel = path.relative_to(root).parts
    if rel[0] == "core" and len(rel) > 2 and rel[1] in RANK:
        return RANK[rel[1]], "core/" + rel[1]
    if rel[0] == "passes":
        return PASSES_RANK, "passes"
    if rel[0] == "apps":
        return APPS_RANK, "apps"
    return None


def target_rank(root, including, name, pass_folders):
    """The rank of what `name` names, or None where it is no part of the project's layers."""
    first = name.split("/")[0]
    if "/" in name and first in RANK and (root / "core" / name).is_file():
        return RANK[first]
    if "/" in name and first in pass_folders and (root / "passes" / name).is_file():
        return PASSES_RANK
    if (including.parent / name).is_file():  # beside the including file (apps' own headers)
        return layer_of(root, including)[0]
    return None


def main():
    root = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else ".").resolve()
    pass_folders = {p.name for p in (root / "passes").iterdir() if p.is_dir()}
    problems = []
    sources = [p for top in ("core", "passes", "apps") for p in (root / top).rglob("*")
               if p.suffix in (".h", ".cpp")]
    if not sources:
        problems.append(f"{root}: no sources found under core/, passes/, apps/")
    for path in sorted(sources):
        layer = layer_of(root, path)
        if layer is None:
            problems.append(f"{path.relative_to(root)}: not inside a named part of core/")
            continue
        rank, layer_name = layer
        for number, line in enumerate(path.read_text().splitlines(), 1):
            m = INCLUDE.match(line)
            if not m:
                continue
            bracket, name = m.groups()
            where = f"{path.relative_to(root)}:{number}"
            if bracket == "<":
                if name.startswith("GLFW/") and not layer_name == "apps":
                    problems.append(f"{where}: {layer_name} includes GLFW (only the viewer may)")
                continue
            target = target_rank(root, path, name, pass_folders)
            if target is None:
                problems.append(f'{where}: "{name}" does not name a part (write "graph/pass.h")')
            elif target > rank:
                problems.append(f'{where}: {layer_name} includes "{name}" from a layer above it')
    for problem in problems:
        print(problem)
    print(f"{len(sources)} files checked, {len(problems)} include(s) out of place")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
