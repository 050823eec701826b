#!/usr/bin/env python3
"""Runs the shell commands of a Markdown file as a reader would type them.

Every fenced block whose language is ``sh`` or ``bash`` is run, in the order
of the file, by ``bash -euo pipefail`` in one scratch folder per file that
looks like the top of a checkout: ``examples/`` is a copy (some commands
rewrite files there), ``data``, ``scripts``, ``docs``, ``include``, ``tests``,
``plugins``, ``cmake`` and ``CMakeLists.txt`` are links to the source tree,
and ``build`` is a link to the build folder under test. ``HOME`` is a fresh
folder inside the scratch folder and ``COLIBRI_PLUGIN_PATH`` is unset, so a
command can neither read nor write the user's files.

A block that must not run here is preceded, on the line just before its
fence, by ``<!-- doc-test: skip REASON -->``; the reason is required (for
example the test that covers it instead). Where no such line may stand (the
README's first block, which must open the file), ``--skip-block N=REASON``
skips the N-th sh/bash block (from 1) of the file instead. Blocks in other languages (cpp,
xml, text, cmake) are not commands and are not run.

usage: doc_commands.py SOURCE_DIR BUILD_DIR FILE.md [--timeout SECONDS]
                        [--skip-block N=REASON ...]
exit status: 0 when every block ran with status 0 (or was skipped with a
reason), 1 otherwise, with the block, its line and its output on stderr.
"""

import argparse
import os
import re
import shutil
import subprocess
import sys
import tempfile

FENCE = re.compile(r"^(\s*)```\s*([A-Za-z0-9_+-]*)\s*$")
SKIP = re.compile(r"<!--\s*doc-test:\s*skip\b(.*?)-->")
LINKED = ["data", "scripts", "docs", "include", "tests", "plugins", "cmake",
          "CMakeLists.txt", "README.md", "LICENSE", "src", "benchmarks"]


def blocks(path):
    """Yields (first_line_number, language, text, skip_reason or None)."""
    with open(path, encoding="utf-8") as f:
        lines = f.read().split("\n")
    i = 0
    while i < len(lines):
        m = FENCE.match(lines[i])
        if not m:
            i += 1
            continue
        lang = m.group(2).lower()
        prev = lines[i - 1] if i > 0 else ""
        s = SKIP.search(prev)
        reason = s.group(1).strip() if s else None
        start = i + 1
        j = start
        while j < len(lines) and not FENCE.match(lines[j]):
            j += 1
        if j == len(lines):
            raise SystemExit(f"{path}:{i + 1}: code block is not closed")
        yield start + 1, lang, "\n".join(lines[start:j]), reason
        i = j + 1


def scratch_checkout(source, build):
    root = tempfile.mkdtemp(prefix="colibri-doc-")
    shutil.copytree(os.path.join(source, "examples"), os.path.join(root, "examples"),
                    symlinks=True)
    for name in LINKED:
        target = os.path.join(source, name)
        if os.path.exists(target):
            os.symlink(target, os.path.join(root, name))
    os.symlink(os.path.abspath(build), os.path.join(root, "build"))
    os.mkdir(os.path.join(root, "home"))
    return root


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("source")
    ap.add_argument("build")
    ap.add_argument("markdown")
    ap.add_argument("--timeout", type=float, default=900.0)
    ap.add_argument("--skip-block", action="append", default=[], metavar="N=REASON")
    a = ap.parse_args()
    skip_blocks = {}
    for item in a.skip_block:
        n, _, reason = item.partition("=")
        if not n.isdigit() or not reason.strip():
            ap.error(f"--skip-block wants N=REASON, got '{item}'")
        skip_blocks[int(n)] = reason.strip()

    md = os.path.join(a.source, a.markdown)
    todo = list(blocks(md))
    shell = [b for b in todo if b[1] in ("sh", "bash")]
    for n, reason in skip_blocks.items():
        if n > len(shell):
            print(f"{a.markdown}: --skip-block {n}: the file has {len(shell)} sh/bash blocks",
                  file=sys.stderr)
            return 1
        line, lang, text, _ = shell[n - 1]
        shell[n - 1] = (line, lang, text, reason)
    if not shell:
        print(f"{a.markdown}: no sh/bash blocks", file=sys.stderr)
        return 1

    root = scratch_checkout(a.source, a.build)
    env = dict(os.environ)
    env.pop("COLIBRI_PLUGIN_PATH", None)
    env["HOME"] = os.path.join(root, "home")
    failures = 0
    ran = skipped = 0
    try:
        for line, _, text, reason in shell:
            where = f"{a.markdown}:{line}"
            if reason is not None:
                if not reason:
                    print(f"{where}: 'doc-test: skip' needs a reason", file=sys.stderr)
                    failures += 1
                else:
                    print(f"{where}: skipped ({reason})")
                    skipped += 1
                continue
            print(f"{where}: running\n{text}", flush=True)
            try:
                p = subprocess.run(["bash", "-euo", "pipefail", "-c", text], cwd=root, env=env,
                                   stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                                   timeout=a.timeout, text=True)
            except subprocess.TimeoutExpired:
                print(f"{where}: FAILED: still running after {a.timeout:.0f} s", file=sys.stderr)
                failures += 1
                continue
            ran += 1
            if p.returncode != 0:
                print(f"{where}: FAILED with status {p.returncode}:\n{p.stdout}", file=sys.stderr)
                failures += 1
            else:
                tail = "\n".join(p.stdout.strip().split("\n")[-5:])
                print(f"{where}: ok\n{tail}")
    finally:
        shutil.rmtree(root, ignore_errors=True)
    print(f"{a.markdown}: {ran} blocks ran, {skipped} skipped, {failures} failed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
