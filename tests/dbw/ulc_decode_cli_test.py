#!/usr/bin/env python3
"""Tests of the ulc_decode program as a user runs it: golden output, JSON validity, stdin,
malformed lines with their line numbers, unknown ids, exit codes, and the sample drive log
(which must be exactly what make_sample_drive writes). Needs only the standard library."""

import argparse
import json
import math
import os
import subprocess
import sys
import tempfile

FAILURES = []


def check(cond, what):
    if not cond:
        FAILURES.append(what)
        print("FAIL:", what)


def run(args, stdin=None):
    return subprocess.run(args, input=stdin, capture_output=True, text=True)


def read(path):
    with open(path) as f:
        return f.read()


def check_json_lines(text, where):
    """Every line is one JSON object with exactly the documented keys and types."""
    objects = []
    for n, line in enumerate(text.splitlines(), 1):
        try:
            o = json.loads(line)
        except ValueError as e:
            check(False, "%s line %d is not JSON (%s): %s" % (where, n, e, line))
            continue
        objects.append(o)
        keys = list(o.keys())
        ok_keys = ["t", "iface", "id", "name", "signals"]
        err_keys = ["t", "iface", "id", "name", "error"]
        check(keys in (ok_keys, err_keys), "%s line %d keys %s" % (where, n, keys))
        check(isinstance(o["t"], (int, float)) and not isinstance(o["t"], bool), "%s line %d t" % (where, n))
        check(isinstance(o["iface"], str), "%s line %d iface" % (where, n))
        check(isinstance(o["id"], int) and not isinstance(o["id"], bool), "%s line %d id" % (where, n))
        if "signals" in o:
            check(isinstance(o["name"], str), "%s line %d name" % (where, n))
            check(isinstance(o["signals"], dict) and o["signals"], "%s line %d signals" % (where, n))
            for k, v in o.get("signals", {}).items():
                check(isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v),
                      "%s line %d signal %s=%r" % (where, n, k, v))
        else:
            check(o["name"] is None or isinstance(o["name"], str), "%s line %d name" % (where, n))
            check(isinstance(o["error"], str) and o["error"], "%s line %d error" % (where, n))
    return objects


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--ulc-decode", required=True)
    ap.add_argument("--make-sample", required=True)
    ap.add_argument("--source-dir", required=True)
    a = ap.parse_args()
    exe = a.ulc_decode
    golden = os.path.join(a.source_dir, "tests", "dbw", "golden")
    small = os.path.join(golden, "small.log")
    sample = os.path.join(a.source_dir, "tests", "data", "sample_drive.log")

    # Golden text output, summary and exit code (the log has one malformed line).
    r = run([exe, small])
    check(r.stdout == read(os.path.join(golden, "small.txt")), "text output differs from golden/small.txt:\n" + r.stdout)
    check(r.stderr == read(os.path.join(golden, "small.stderr")), "stderr differs from golden/small.stderr:\n" + r.stderr)
    check(r.returncode == 1, "exit status %d with a malformed line (want 1)" % r.returncode)
    check("line 18, column 34" in r.stderr, "malformed line reported with its line number")

    # Golden JSON, and every line valid JSON of the documented shape.
    r = run([exe, "--json", small])
    check(r.stdout == read(os.path.join(golden, "small.jsonl")), "JSON output differs from golden/small.jsonl")
    objs = check_json_lines(r.stdout, "small --json")
    check(len(objs) == 18, "18 frames in small.log, got %d JSON lines" % len(objs))
    by_t = {o["t"]: o for o in objs}
    check(by_t[1699999999.123456]["signals"]["CMD"] == -64.0, "15-bit CMD 0x7D80 in angle mode is -64 deg")
    check(by_t[1699999999.1235]["signals"]["SVEL"] == 500, "SVEL raw 0 prints 500")
    check(by_t[1699999999.1241]["signals"]["LIN_VEL"] == -7 and by_t[1699999999.1241]["signals"]["CURV"] == 1,
          "LIN_VEL 0xF510 = -7 m/s")
    check(by_t[1699999999.1245]["signals"]["AXLTRQ"] == -25600, "AXLTRQ 0x4000 = -25600 N-m")
    check(by_t[1699999999.1251]["error"] == "unknown id" and by_t[1699999999.1251]["name"] is None,
          "unknown id printed with its reason")
    check(by_t[1699999999.1251]["iface"] == "can1", "interface name kept")

    # Golden text, JSON and summary over the real log (the sample drive: every message, the
    # license pages, unknown ids): the output is byte for byte what it was when checked in.
    r = run([exe, sample])
    check(r.stdout == read(os.path.join(golden, "sample_drive.txt")), "text output differs from golden/sample_drive.txt")
    check(r.stderr == read(os.path.join(golden, "sample_drive.stderr")),
          "summary differs from golden/sample_drive.stderr:\n" + r.stderr)
    r = run([exe, "--json", "--no-summary", sample])
    check(r.stdout == read(os.path.join(golden, "sample_drive.jsonl")), "JSON output differs from golden/sample_drive.jsonl")
    r = run([exe, "--summary-only", sample])
    check(r.stdout == "" and r.stderr == read(os.path.join(golden, "sample_drive.stderr")),
          "--summary-only differs from golden/sample_drive.stderr")

    # stdin gives the same output as a file.
    r2 = run([exe, "-"], stdin=read(small))
    check(r2.stdout == read(os.path.join(golden, "small.txt")), "reading stdin differs from reading the file")
    r3 = run([exe], stdin=read(small))
    check(r3.stdout == r2.stdout, "no argument reads stdin")

    # Malformed lines are reported with their line numbers; the frames around them still print.
    log = "(1.000000) can0 064#00\n(1.0) can0 064#00\n(2.000000) can0 06A#0000000000000000\n" \
          "(3.000000) can0 065##00\n(4.000000) can0 999#00\n(5.000000) can0 07F#0300000000000000\n"
    r = run([exe], stdin=log)
    check(r.returncode == 1, "malformed lines give exit status 1")
    for n in (2, 4, 5):
        check("line %d," % n in r.stderr, "malformed line %d reported: %s" % (n, r.stderr))
    check("line 1," not in r.stderr and "line 3," not in r.stderr and "line 6," not in r.stderr,
          "only malformed lines are reported")
    check(len(r.stdout.splitlines()) == 3, "the three good lines print:\n" + r.stdout)
    check("short length (1 of 8 bytes)" in r.stdout, "a short 0x064 prints its reason")
    check("3 malformed" in r.stderr, "summary counts malformed lines")

    # Unknown ids never vanish and are counted per id.
    log = "".join("(%d.000000) can0 %03X#0102\n" % (i, fid) for i, fid in enumerate([0x100, 0x7FF, 0x100, 0x000]))
    r = run([exe, "--json"], stdin=log)
    objs = check_json_lines(r.stdout, "unknown ids")
    check(len(objs) == 4 and all(o["error"] == "unknown id" for o in objs), "every unknown id printed")
    check([o["id"] for o in objs] == [0x100, 0x7FF, 0x100, 0], "ids printed as integers")
    check("100      (unknown)                   2" in r.stderr, "unknown id counted:\n" + r.stderr)
    check(r.returncode == 0, "unknown ids are data, not failures")

    # Options.
    r = run([exe, "--help"])
    check(r.returncode == 0 and all(o in r.stdout for o in ("--json", "--summary-only", "--no-summary", "log")),
          "--help lists the options:\n" + r.stdout)
    r = run([exe, "--summary-only", small])
    check(r.stdout == "" and "18 frames from 20 lines" in r.stderr, "--summary-only prints only the summary")
    r = run([exe, "--no-summary", small])
    check("frames from" not in r.stderr, "--no-summary omits the summary")
    r = run([exe, "/nonexistent/drive.log"])
    check(r.returncode == 2 and "/nonexistent/drive.log" in r.stderr, "missing file: exit 2 naming it: " + r.stderr)

    # The shipped DBC is exactly what the message descriptions generate.
    r = run([exe, "--dbc"])
    dbc_path = os.path.join(a.source_dir, "ulc", "dbw", "pacifica_dbw.dbc")
    check(r.returncode == 0 and r.stdout == read(dbc_path),
          "ulc/dbw/pacifica_dbw.dbc differs from `ulc_decode --dbc` (regenerate it: "
          "ulc_decode --dbc > ulc/dbw/pacifica_dbw.dbc)")

    # docs/protocol.md's field tables are exactly what the descriptions generate.
    r = run([exe, "--markdown-fields"])
    doc_path = os.path.join(a.source_dir, "docs", "protocol.md")
    doc = read(doc_path)
    begin, end = "<!-- message-fields:begin -->\n", "<!-- message-fields:end -->"
    check(begin in doc and end in doc, "docs/protocol.md lacks the message-fields markers")
    shipped = doc[doc.index(begin) + len(begin):doc.index(end)]
    check(r.returncode == 0 and r.stdout == shipped,
          "docs/protocol.md's field tables differ from `ulc_decode --markdown-fields` (regenerate "
          "them: build/dev/apps/ulc_decode --write-field-tables docs/protocol.md)")
    check("| MAX_ANG | 48-54 | uint7 | 5 | deg | 0 .. 635 |" in r.stdout and
          "| SVEL | 24-31 | uint8 | 2 | deg/s | 2 .. 500 |" in r.stdout,
          "--markdown-fields lists the spec's MAX_ANG and SVEL:\n" + r.stdout[:400])
    with tempfile.TemporaryDirectory() as tmp:
        copy = os.path.join(tmp, "protocol.md")
        with open(copy, "w") as f:
            f.write(doc.replace(shipped, "stale\n"))
        r = run([exe, "--write-field-tables", copy])
        check(r.returncode == 0 and read(copy) == doc, "--write-field-tables rewrites the section: " + r.stderr)
        bare = os.path.join(tmp, "bare.md")
        with open(bare, "w") as f:
            f.write("no markers\n")
        r = run([exe, "--write-field-tables", bare])
        check(r.returncode == 3 and bare in r.stderr and "message-fields:begin" in r.stderr,
              "a file without the markers: exit 3 naming it: " + r.stderr)

    # Output that cannot be written is an error naming stdout and the reason, exit 3.
    with open("/dev/full", "w") as full:
        r = subprocess.run([exe, sample], stdout=full, stderr=subprocess.PIPE, text=True)
    check(r.returncode == 3 and "cannot write to stdout: No space left on device" in r.stderr,
          "stdout on /dev/full: exit %d, stderr %r" % (r.returncode, r.stderr[-300:]))
    with open("/dev/full", "w") as full:
        r = subprocess.run([exe, "--json", "--no-summary", sample], stdout=full, stderr=subprocess.PIPE, text=True)
    check(r.returncode == 3 and "cannot write to stdout" in r.stderr, "JSON to /dev/full: exit %d" % r.returncode)
    # A summary that cannot be written (stderr full) is a failed output too, exit 3.
    with open("/dev/full", "w") as full:
        r = subprocess.run([exe, "--summary-only", sample], stdout=subprocess.PIPE, stderr=full, text=True)
    check(r.returncode == 3, "summary to /dev/full: exit %d (want 3)" % r.returncode)
    # A directory is refused at open, naming it and the reason.
    r = run([exe, golden])
    check(r.returncode == 2 and ("'%s'" % golden) in r.stderr and "Is a directory" in r.stderr,
          "directory: exit 2 naming it and the reason: " + r.stderr)

    # Plain `candump can0` and `candump -ta can0` output decodes like the -L form.
    plain = "  can0  065   [8]  7C 15 80 7D 10 27 04 80\n(1699999999.124100)  can0  076   [8]  10 F5 FF 7F 01 00 00 00\n"
    r = run([exe, "--json", "--no-summary"], stdin=plain)
    objs = check_json_lines(r.stdout, "plain candump")
    check(r.returncode == 0 and len(objs) == 2 and objs[0]["name"] == "SteeringReport" and objs[0]["t"] == 0
          and objs[1]["name"] == "UlcCmd" and objs[1]["t"] == 1699999999.1241,
          "plain candump lines decode: %r %r" % (r.stdout, r.stderr))
    # A log of lines in neither form says which forms are expected.
    r = run([exe], stdin="can0 065 7C 15\nhello\n")
    check(r.returncode == 0 and "no frame among 2 lines; expected candump -L lines" in r.stderr,
          "unrecognised log says which forms are expected: " + r.stderr)

    # Bytes from the bus never reach the terminal raw: control characters in an interface name
    # are refused, and the assembled VIN and build date print non-printables as \xNN.
    r = run([exe], stdin="(1.000000) can\x1b[2J0 065#7C15807D10270480\n")
    check(r.returncode == 1 and "\x1b" not in r.stdout + r.stderr and "printable ASCII" in r.stderr,
          "ESC in an interface name is refused: %r %r" % (r.stdout, r.stderr))
    pages = ["83011B5B324A4243", "8401444546474849", "85014A4B4C4D4E00",
             "810132303233311B", "8201303130320000", "8001010203040506"]
    log = "".join("(1.000000) can0 07E#%s\n" % p for p in pages)
    r = run([exe, "--summary-only"], stdin=log)
    check("\x1b" not in r.stderr and "VIN \\x1B[2JBCDEFGHIJKLMN, " in r.stderr
          and "build date 20231\\x1B0102" in r.stderr,
          "license summary escapes VIN and date bytes: %r" % r.stderr)

    # The sample drive: generated, complete, clean.
    gen = subprocess.run([a.make_sample], capture_output=True, text=True)
    check(gen.returncode == 0 and gen.stdout == read(sample),
          "tests/data/sample_drive.log is not what make_sample_drive writes (regenerate it)")
    r = run([exe, sample])
    check(r.returncode == 0, "sample drive decodes with exit status 0")
    check(" 0 malformed" in r.stderr, "sample drive has no malformed line")
    rows = [l.split() for l in r.stderr.splitlines() if l.startswith("  0")]
    seen = {row[0]: row for row in rows}
    for fid in ("060", "061", "062", "063", "064", "065", "066", "067", "068", "069", "06A", "070", "074", "075",
                "076", "077", "078", "07E", "07F"):
        check(fid in seen and seen[fid][-1] == "0", "sample drive has decodable %s frames" % fid)
    check("license: VIN 2C4RC1BG5HR123456" in r.stderr, "sample drive's VIN assembles")
    rj = run([exe, "--json", sample])
    check(len(check_json_lines(rj.stdout, "sample --json")) == len(read(sample).splitlines()),
          "one JSON line per sample frame")

    if FAILURES:
        print("%d failures" % len(FAILURES))
        return 1
    print("OK")
    return 0


if __name__ == "__main__":
    sys.exit(main())
