#!/usr/bin/env python3
"""Writes every ```cpp block of a guide whose first line is `// file: behaviors/src/NAME.cpp` to
OUT_DIR/NAME.cpp, and prints the paths written, one a line (tests/CMakeLists.txt compiles them).
Usage: tests/extract_guide_code.py GUIDE.md OUT_DIR"""
import pathlib
import re
import sys

guide, out = pathlib.Path(sys.argv[1]), pathlib.Path(sys.argv[2])
out.mkdir(parents=True, exist_ok=True)
for m in re.finditer(r"```cpp\n(// file: behaviors/src/([a-z_]+\.cpp)\n.*?)```", guide.read_text(), re.S):
    path = out / m.group(2)
    if not path.exists() or path.read_text() != m.group(1):
        path.write_text(m.group(1))
    print(path)
