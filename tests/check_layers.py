#!/usr/bin/env python3
"""The house rule, checked on the sources against the floors the build defines (build/layers.json,
written by cmake/layers.cmake from the targets): a library includes only its own headers and those of
the floors below it that it uses, each as hexswarm/<floor>/..., and a third-party header only where its
library is linked, directly or publicly through a floor below (Box2D, yaml-cpp and nlohmann_json thus
stay inside the one floor that links each).

Usage: tests/check_layers.py LAYERS_JSON SOURCE_DIR              check; exit 1 with every violation
       tests/check_layers.py LAYERS_JSON --markdown              print docs/architecture.md's table
       tests/check_layers.py LAYERS_JSON --check-doc DOC.md      exit 1 when DOC's table is not that one"""
import json
import pathlib
import re
import sys

# The third-party headers the rule covers, by the CMake target that provides them.
third_party = {"box2d/": "box2d::box2d", "yaml-cpp/": "yaml-cpp", "nlohmann/": "nlohmann_json::nlohmann_json",
               "pugixml": "pugixml::pugixml", "boost/": "Boost::headers", "Eigen/": "Eigen3::Eigen",
               "absl/": "absl::", "openssl/": "OpenSSL::", "zlib.h": "ZLIB::ZLIB", "omp.h": "OpenMP::OpenMP_CXX", "png.h": "PNG::PNG"}
# How the docs' table names the libraries a floor links.
plain_names = {"Eigen3::Eigen": "Eigen", "absl::flat_hash_map": "Abseil", "absl::inlined_vector": None,
               "box2d::box2d": "Box2D", "OpenMP::OpenMP_CXX": "OpenMP", "Threads::Threads": "Threads",
               "yaml-cpp": "yaml-cpp", "nlohmann_json::nlohmann_json": "nlohmann_json", "Boost::headers": "Boost",
               "pugixml::pugixml": "pugixml", "ZLIB::ZLIB": "zlib", "OpenSSL::Crypto": "OpenSSL", "PNG::PNG": "libpng", "dl": "OSMesa (dlopen)"}
BEGIN, END = "<!-- floors: made by tests/check_layers.py --markdown -->", "<!-- end of floors -->"


def load(path):
    return {f["name"]: f for f in json.loads(pathlib.Path(path).read_text())["floors"]}


def below(floors, name):
    """Every floor `name` may reach: those it uses, and theirs."""
    seen, todo = set(), list(floors[name]["uses"])
    while todo:
        f = todo.pop()
        if f not in seen:
            seen.add(f)
            todo.extend(floors[f]["uses"])
    return seen


def linked(floors, name):
    """The third-party targets `name` may include: its own, and those public on the floors below."""
    out = set(floors[name]["public"]) | set(floors[name]["private"])
    for f in below(floors, name):
        out |= set(floors[f]["public"])
    return out


def check(floors, root):
    include = re.compile(r'#include\s+[<"]([^>"]+)[>"]')
    problems = []
    for name, floor in floors.items():
        folder = root / floor["folder"]
        own = folder / "include" / "hexswarm" / name
        headers = {p.name for p in own.glob("*.hpp")}
        for extra in (folder / "include").rglob("*.hpp"):
            if extra.parent != own:
                problems.append(f"{extra.relative_to(root)}: a public header outside include/hexswarm/{name}/")
        allowed = below(floors, name) | {name}
        libraries = linked(floors, name)
        for path in sorted(folder.rglob("*")):
            if path.suffix not in (".hpp", ".cpp"):
                continue
            for n, line in enumerate(path.read_text().splitlines(), 1):
                m = include.search(line)
                if not m:
                    continue
                target, where = m.group(1), f"{path.relative_to(root)}:{n}"
                if target.startswith("hexswarm/"):
                    parts = target.split("/")
                    if len(parts) != 3 or parts[1] not in floors:
                        problems.append(f"{where}: {target} names no floor (hexswarm/<floor>/<header>)")
                    elif parts[1] not in allowed:
                        problems.append(f"{where}: {name} includes {target} of {parts[1]}, which it does not use")
                    elif parts[1] == name and parts[2] not in headers:
                        problems.append(f"{where}: {target} is not a header of {name}")
                for prefix, library in third_party.items():
                    if target.startswith(prefix) and not any(l.startswith(library) for l in libraries):
                        problems.append(f"{where}: {name} includes {target} and does not link {library}")
    return problems


def markdown(floors):
    rows = ["| floor | folder | what | uses | links |", "|---|---|---|---|---|"]
    for name, f in reversed(list(floors.items())):
        names = [plain_names.get(l, l) for l in f["public"] + f["private"]]
        links = ", ".join(dict.fromkeys(n for n in names if n))
        rows.append(f"| `hexswarm/{name}` | `{f['folder']}/` | {f['what']} | {', '.join(f['uses'])} | {links} |")
    return "\n".join(rows) + "\n"


def main(argv):
    if len(argv) < 3:
        print(__doc__, file=sys.stderr)
        return 2
    floors = load(argv[1])
    if argv[2] == "--markdown":
        sys.stdout.write(markdown(floors))
        return 0
    if argv[2] == "--check-doc":
        text = pathlib.Path(argv[3]).read_text()
        if BEGIN not in text or END not in text:
            print(f"{argv[3]}: error: no table between '{BEGIN}' and '{END}'")
            return 1
        table = text.split(BEGIN, 1)[1].split(END, 1)[0].strip() + "\n"
        if table != markdown(floors):
            print(f"{argv[3]}: error: the table of floors is not the build's; make it with "
                  f"tests/check_layers.py build/layers.json --markdown")
            return 1
        print(f"{argv[3]}: the table of floors is the build's")
        return 0
    problems = check(floors, pathlib.Path(argv[2]))
    print("\n".join(problems) if problems else f"layers: {len(floors)} floors, no include of a floor not below")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
