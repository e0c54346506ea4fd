#!/usr/bin/env python3
"""Runs docs/guide-first-scenario.md as a reader would: in a scratch directory, each ```yaml block whose
first line is `# file: NAME` is written to NAME, and each ```sh block's commands are run in order, with
./build/hexswarm standing for the built binary; every command must succeed.
Usage: tests/check_guide_first.py HEXSWARM_BINARY SOURCE_DIR"""
import pathlib
import re
import subprocess
import sys
import tempfile

binary, root = sys.argv[1], pathlib.Path(sys.argv[2])
page = (root / "docs" / "guide-first-scenario.md").read_text()
failures, commands = [], 0
with tempfile.TemporaryDirectory() as tmp:
    for kind, body in re.findall(r"```(yaml|sh)\n(.*?)```", page, re.S):
        if kind == "yaml":
            name = re.match(r"# file: (\S+)\n", body)
            if name:
                (pathlib.Path(tmp) / name.group(1)).write_text(body)
            continue
        for line in body.splitlines():
            line = line.split("  #")[0].strip()
            if not line:
                continue
            commands += 1
            run = subprocess.run(line.replace("./build/hexswarm", binary), shell=True, cwd=tmp,
                                 capture_output=True, text=True)
            if run.returncode != 0:
                failures.append(f"{line}: exit {run.returncode}\n{run.stderr}")
    if not (pathlib.Path(tmp) / "out/first/frames/frame_000000.png").exists():
        failures.append("the guide's frames were not written")
print("\n".join(failures) or f"guide: {commands} commands ran")
sys.exit(1 if failures or commands == 0 else 0)
