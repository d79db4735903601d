#!/usr/bin/env python3
"""clang-tidy on the C++ files a change touched (.clang-tidy's checks, the build's
compile_commands.json). A finding on a line the change added or modified fails (exit 1); a finding
on a line it did not touch was there before and is only reported, so the step fails only on what
the change itself brings while the rest of the tree is not yet clean for these checks.

Usage: scripts/tidy_changed.py --base REV [--build build/ci] [-j 2] [--max-files 40] [--budget-s 300]
The change is `git diff REV HEAD`. A changed header is checked through the .cc of the same name
(clang-tidy reports in headers through .clang-tidy's HeaderFilterRegex). Prints each file's time;
files not started within --budget-s seconds (or beyond --max-files) are listed as not checked.
"""
import argparse
import concurrent.futures
import json
import os
import re
import subprocess
import sys
import time

FINDING = re.compile(r"^(?P<path>[^:\s]+):(?P<line>\d+):(?P<col>\d+): (?:warning|error): .*$")


def git(*args):
    return subprocess.run(["git", *args], check=True, capture_output=True, text=True).stdout


def changed_lines(base):
    """{path: set of line numbers of HEAD the change added or modified}."""
    out, path = {}, None
    for line in git("diff", "-U0", "--no-renames", base, "HEAD", "--", "*.cc", "*.h").splitlines():
        if line.startswith("+++ "):
            path = None if line[4:] == "/dev/null" else line[6:]  # "+++ b/<path>"
            if path is not None:
                out.setdefault(path, set())
        elif line.startswith("@@") and path is not None:
            m = re.match(r"@@ -\S+ \+(\d+)(?:,(\d+))? @@", line)
            start, count = int(m.group(1)), int(m.group(2) or "1")
            out[path].update(range(start, start + count))
    return out


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--base", required=True)
    ap.add_argument("--build", default="build/ci")
    ap.add_argument("-j", type=int, default=2)
    ap.add_argument("--max-files", type=int, default=40)
    ap.add_argument("--budget-s", type=float, default=300.0)
    args = ap.parse_args()
    root = git("rev-parse", "--show-toplevel").strip()
    os.chdir(root)
    with open(os.path.join(args.build, "compile_commands.json")) as f:
        compiled = {os.path.relpath(e["file"], root) for e in json.load(f)}
    lines = changed_lines(args.base)
    sources = []
    for path in sorted(lines):
        cc = path if path.endswith(".cc") else path[:-2] + ".cc"
        if cc in compiled and cc not in sources:
            sources.append(cc)
    print(f"tidy: {len(lines)} changed C++ files since {args.base}; {len(sources)} to check")
    if len(sources) > args.max_files:
        print(f"tidy: checking the first {args.max_files} only (--max-files); not checked: "
              + " ".join(sources[args.max_files:]))
        sources = sources[: args.max_files]

    def run(src):
        if time.monotonic() - started > args.budget_s:
            return src, None, "", 0
        t0 = time.monotonic()
        p = subprocess.run(["clang-tidy", "-p", args.build, "--quiet", src],
                           capture_output=True, text=True)
        return src, time.monotonic() - t0, p.stdout, p.returncode

    new, old, skipped, started = [], [], [], time.monotonic()
    with concurrent.futures.ThreadPoolExecutor(max_workers=args.j) as pool:
        for src, seconds, output, code in pool.map(run, sources):
            if seconds is None:
                skipped.append(src)
                continue
            print(f"tidy: {src}: {seconds:.1f} s", flush=True)
            for text in output.splitlines():
                m = FINDING.match(text)
                if not m:
                    continue
                path = os.path.relpath(m.group("path"), root)
                finding = f"{path}:{m.group('line')}:{m.group('col')}{text[m.end('col'):]}"
                if int(m.group("line")) in lines.get(path, ()):
                    new.append(finding)
                else:
                    old.append(finding)
            if code != 0 and not output.strip():
                new.append(f"{src}: error: clang-tidy exited with {code}")
    new, old = sorted(set(new)), sorted(set(old))
    total = time.monotonic() - started
    checked = len(sources) - len(skipped)
    print(f"tidy: {checked} files in {total:.0f} s "
          f"({total / max(1, checked):.1f} s a file with -j {args.j})")
    if skipped:
        print(f"tidy: not checked (over --budget-s {args.budget_s:.0f}): " + " ".join(skipped))
    if old:
        print(f"tidy: {len(old)} findings on lines the change did not touch (reported, not failing):")
        print("\n".join("  " + o for o in old))
    if new:
        print(f"tidy: {len(new)} findings on lines the change added or modified:")
        print("\n".join(new))
        return 1
    print("tidy: no findings on the changed lines")
    return 0


if __name__ == "__main__":
    sys.exit(main())
