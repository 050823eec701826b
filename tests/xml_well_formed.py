#!/usr/bin/env python3
"""Every description and component file colibri ships is well-formed,
namespace-aware XML (tinyxml2, which colibri and urdfdom use, is lenient: it
accepts "--" inside comments and undeclared prefixes; other tools do not)."""
import argparse
import glob
import sys
import xml.dom.minidom

ap = argparse.ArgumentParser(description=__doc__)
ap.add_argument("root", help="the source tree")
root = ap.parse_args().root
files = sorted(
    glob.glob(f"{root}/examples/**/*.urdf", recursive=True)
    + glob.glob(f"{root}/examples/**/*.xml", recursive=True)
    + glob.glob(f"{root}/tests/description/data/**/*.urdf", recursive=True)
    + glob.glob(f"{root}/tests/description/data/**/*.xml", recursive=True)
)
bad = 0
for f in files:
    try:
        xml.dom.minidom.parse(f)
    except Exception as e:  # noqa: BLE001 - report every parser error
        print(f"{f}: {e}")
        bad += 1
print(f"{len(files) - bad} passed, {bad} failed")
sys.exit(1 if bad or not files else 0)
