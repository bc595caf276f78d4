#!/usr/bin/env python3
"""Checks gcovr's --json-summary against the floors in scripts/coverage_floors.txt; prints one
line per floor and, with --markdown FILE, a per-directory table between the
<!-- coverage:begin --> and <!-- coverage:end --> markers. Exit 1 when a floor is not met."""

import argparse
import collections
import json
import sys


def pct(covered, total):
    return 100.0 * covered / total if total else 100.0


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("summary")
    ap.add_argument("floors")
    ap.add_argument("--markdown")
    a = ap.parse_args()
    files = {f["filename"]: f for f in json.load(open(a.summary))["files"]}

    def totals(path):
        sel = [f for name, f in files.items()
               if (name.startswith(path) if path.endswith("/") else name == path)]
        if not sel:
            return None
        s = collections.Counter()
        for f in sel:
            for k in ("line_covered", "line_total", "branch_covered", "branch_total"):
                s[k] += f[k]
        return s

    ok = True
    for raw in open(a.floors):
        line = raw.split("#", 1)[0].split()
        if not line:
            continue
        path, min_line, min_branch = line[0], float(line[1]), line[2]
        t = totals(path)
        if t is None:
            print("coverage: FAIL %s: no such file in the report" % path)
            ok = False
            continue
        lp = pct(t["line_covered"], t["line_total"])
        bp = pct(t["branch_covered"], t["branch_total"])
        good = lp + 1e-9 >= min_line and (min_branch == "-" or bp + 1e-9 >= float(min_branch))
        ok = ok and good
        print("coverage: %s %s: lines %.1f %% (floor %g), branches %.1f %% (floor %s)"
              % ("ok  " if good else "FAIL", path, lp, min_line, bp, min_branch))

    if a.markdown:
        dirs = collections.OrderedDict()
        for name in sorted(files):
            d = name.rsplit("/", 1)[0] + "/"
            dirs.setdefault(d, collections.Counter())
            for k in ("line_covered", "line_total", "branch_covered", "branch_total"):
                dirs[d][k] += files[name][k]
        rows = ["| directory | lines | branches |", "|---|---|---|"]
        for d, t in dirs.items():
            rows.append("| %s | %.1f %% (%d/%d) | %.1f %% (%d/%d) |" % (
                d, pct(t["line_covered"], t["line_total"]), t["line_covered"], t["line_total"],
                pct(t["branch_covered"], t["branch_total"]), t["branch_covered"], t["branch_total"]))
        weakest = sorted(files.values(), key=lambda f: pct(f["line_covered"], f["line_total"]))[:8]
        rows += ["", "Weakest files (lines):", ""]
        rows += ["- %s: %.1f %% lines, %.1f %% branches" % (
            f["filename"], pct(f["line_covered"], f["line_total"]),
            pct(f["branch_covered"], f["branch_total"])) for f in weakest]
        text = open(a.markdown).read()
        b, e = "<!-- coverage:begin -->", "<!-- coverage:end -->"
        i, j = text.find(b), text.find(e)
        if i < 0 or j < i:
            sys.exit(a.markdown + ": needs the markers " + b + " and " + e)
        with open(a.markdown, "w") as f:
            f.write(text[:i + len(b)] + "\n" + "\n".join(rows) + "\n" + text[j:])
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
