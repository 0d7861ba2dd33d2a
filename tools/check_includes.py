#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Checks every #include of src/, formats/, tools/ and samples/ against the layer table.

Usage: tools/check_includes.py [ROOT]   (ROOT defaults to the checkout holding this script)

The CMake targets cannot catch a wrong arrow that only uses a header (the include root is
shared), so this reads the includes themselves. It prints one line per broken rule,
"file:line: from -> to: #include ...", and exits 1 if there is any. Tests are not checked:
they may use every layer.
"""

import re
import sys
from pathlib import Path

# The layer table (docs/architecture.md, "Layers and who may include whom"), by folder
# prefix; the first matching prefix wins, so the more specific ones come first. A layer may
# include itself and the layers it lists. records and merge are one target (optimize) but two rungs:
# merge uses records, never the other way.
LAYERS = [
    ("base", ["src/base/"], []),
    ("model", ["src/model/"], ["base"]),
    ("geometry", ["src/geometry/"], ["base"]),
    ("records", ["src/records/"], ["geometry", "model", "base"]),
    ("merge", ["src/merge/"], ["records", "geometry", "model", "base"]),
    ("diff", ["src/diff/"], ["geometry", "model", "base"]),
    ("formats", ["formats/"], ["model", "base"]),
    ("pipeline", ["tools/pipeline/"],
     ["formats", "records", "merge", "diff", "geometry", "model", "base"]),
    # The CLI, the benchmarks, the fuzzers.
    ("tools", ["tools/"],
     ["pipeline", "formats", "records", "merge", "diff", "geometry", "model", "base",
      "samples"]),
    ("samples", ["samples/"], ["formats", "model", "base"]),
    ("tests", ["tests/"], []),
]

# Inside formats: a plug-in folder formats/<fmt>/ uses only itself, the plug-in interface
# and the Draco adapter that the two web formats share. The files directly in formats/
# (the registry) may use every plug-in.
PLUGIN_MAY_USE = ["formats/format.h", "formats/draco/"]

# Third-party headers of the library (not of the tools): CGAL only in the triangulation.
CGAL_FILES = {"src/merge/triangulate.cc", "src/geometry/triangulate.cc"}
# System (POSIX) headers src/ may use besides the standard library.
POSIX = re.compile(r"^(sys/[a-z_]+|unistd|fcntl|errno|pthread)\.h$")
STANDARD = re.compile(r"^[a-z_0-9]+$")  # <vector>, <cstdint>: no extension, no folder

# Arrows allowed against the table for a while, each as (file, included header, why); an
# entry that no longer matches an include is reported, so that the list only shrinks. Empty:
# keep it so.
KNOWN = []

SCANNED = ["src", "formats", "tools", "samples"]
INCLUDE = re.compile(r'^\s*#\s*include\s*([<"])([^>"]+)[>"]')


def layer_of(path):
    for name, prefixes, _ in LAYERS:
        if any(path.startswith(p) for p in prefixes):
            return name
    return None


USES = {name: uses for name, _, uses in LAYERS}
MAY_USE = {name: set(uses) | {name} for name, _, uses in LAYERS}


def plugin_of(path):
    """formats/<fmt>/... -> "formats/<fmt>"; None for the files directly in formats/."""
    parts = path.split("/")
    if parts[0] == "formats" and len(parts) > 2:
        return "/".join(parts[:2])
    return None


def check_quoted(path, header):
    """The reason `path` may not include "header", or None."""
    to = layer_of(header)
    if to is None:
        return "not spelled from the repository root (src/, formats/, tools/, ...)"
    src = layer_of(path)
    if to not in MAY_USE[src]:
        uses = ", ".join(USES[src]) or "nothing but the standard library"
        return f"{src} -> {to} ({src} may use {uses})"
    plugin = plugin_of(path)
    if to == "formats" and plugin:
        target = plugin_of(header)
        if header.startswith(plugin + "/") or any(
                header == p or (p.endswith("/") and header.startswith(p))
                for p in PLUGIN_MAY_USE):
            return None
        return (f"{plugin} -> {target or header} (a plug-in uses its own folder, "
                f"{' and '.join(PLUGIN_MAY_USE)})")
    return None


def check_angled(path, header):
    if header.startswith("CGAL/"):
        if path not in CGAL_FILES:
            return f"<CGAL/...> outside {' or '.join(sorted(CGAL_FILES))}"
        return None
    if not path.startswith("src/"):
        return None
    if path.endswith(".h"):
        if not STANDARD.match(header):
            return "a public header of src/ includes a header that is not the standard library's"
        return None
    if not STANDARD.match(header) and not POSIX.match(header):
        return "src/ includes a third-party header"
    return None


def main(argv):
    root = Path(argv[1] if len(argv) > 1 else Path(__file__).resolve().parent.parent)
    known = {(f, h): why for f, h, why in KNOWN}
    used = set()
    problems = []
    files = sorted(p for d in SCANNED for p in (root / d).rglob("*")
                   if p.suffix in (".h", ".cc") and "node_modules" not in p.parts)
    for file in files:
        path = file.relative_to(root).as_posix()
        for number, line in enumerate(file.read_text(errors="replace").splitlines(), 1):
            m = INCLUDE.match(line)
            if not m:
                continue
            kind, header = m.groups()
            why = check_quoted(path, header) if kind == '"' else check_angled(path, header)
            if why is None:
                continue
            if (path, header) in known:
                used.add((path, header))
                continue
            problems.append(f"{path}:{number}: {why}: {line.strip()}")
    for (path, header), why in known.items():
        if (path, header) not in used:
            problems.append(f"{Path(__file__).name}: KNOWN entry no longer needed (remove it): "
                            f"{path} includes \"{header}\" ({why})")
    for p in problems:
        print(p)
    if problems:
        print(f"{len(problems)} include(s) against the layer table ({Path(__file__).name})")
        return 1
    print(f"includes: {len(files)} files match the layer table"
          + (f" ({len(used)} known exceptions)" if used else ""))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
