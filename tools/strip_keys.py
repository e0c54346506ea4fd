#!/usr/bin/env python3
"""Rewrites JSON files in place without the keys named in the first argument (comma-separated),
wherever they stand: tools/same_outputs.sh compares outputs apart from such fields."""
import json
import sys


def strip(value, ignored):
    if isinstance(value, dict):
        return {k: strip(v, ignored) for k, v in value.items() if k not in ignored}
    if isinstance(value, list):
        return [strip(v, ignored) for v in value]
    return value


ignored = set(sys.argv[1].split(","))
for path in sys.argv[2:]:
    with open(path) as f:
        j = json.load(f)
    with open(path, "w") as f:
        json.dump(strip(j, ignored), f, indent=2)
