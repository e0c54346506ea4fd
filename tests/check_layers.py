#!/usr/bin/env python3
"""The house rule, checked on the sources: a library includes only its own headers and those of the
libraries below it, and Box2D, yaml-cpp and nlohmann_json stay inside the one library that uses each.
Exits 1 with every violation listed. Usage: tests/check_layers.py SOURCE_DIR"""
import pathlib
import re
import sys

root = pathlib.Path(sys.argv[1])
# Each library's folder and the libraries it may use directly (below it).
libraries = {
    "robots": ("robots", []),
    "hex": ("sim/hex", ["robots"]),
    "model": ("sim/model", ["hex"]),
    "mission": ("sim/mission", ["model"]),
    "motion": ("sim/motion", ["mission"]),
    "scenario_io": ("sim/scenario_io", ["model"]),
    "report": ("sim/report", ["mission"]),
    "runner": ("sim/runner", ["motion"]),
    "sweep": ("sim/sweep", ["scenario_io", "report"]),
    "rcrs": ("sim/rcrs", ["hex"]),
    "behaviors": ("behaviors", ["model"]),
    "render": ("render", ["model"]),
}
# Third-party headers allowed only in these libraries (the command line, tests and benchmarks aside).
private = {"box2d/": {"motion"}, "yaml-cpp/": {"scenario_io"}, "nlohmann/": {"report", "sweep"},
           "pugixml": {"rcrs"}, "boost/geometry": {"rcrs"}}


def below(lib, seen=None):
    seen = set() if seen is None else seen
    for dep in libraries[lib][1]:
        if dep not in seen:
            seen.add(dep)
            below(dep, seen)
    return seen


owner = {}
for lib, (folder, _) in libraries.items():
    for header in (root / folder / "include").rglob("*.hpp"):
        owner[str(header.relative_to(root / folder / "include"))] = lib

include = re.compile(r'#include\s+[<"]([^>"]+)[>"]')
problems = []
for lib, (folder, _) in libraries.items():
    allowed = below(lib) | {lib}
    for path in sorted((root / folder).rglob("*")):
        if path.suffix not in (".hpp", ".cpp"):
            continue
        for n, line in enumerate(path.read_text().splitlines(), 1):
            m = include.search(line)
            if not m:
                continue
            target = m.group(1)
            if target in owner and owner[target] not in allowed:
                problems.append(f"{path.relative_to(root)}:{n}: {lib} includes {target} of {owner[target]}, above it")
            for prefix, users in private.items():
                if target.startswith(prefix) and lib not in users:
                    problems.append(f"{path.relative_to(root)}:{n}: {lib} includes {target}, private to {sorted(users)}")
print("\n".join(problems) if problems else f"layers: {len(libraries)} libraries, no include above its own")
sys.exit(1 if problems else 0)
