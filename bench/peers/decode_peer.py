#!/usr/bin/env python3
"""The decoding peers of ulc_decode, for scripts/bench.sh: a candump -L log decoded with cantools
on ulc/dbw/pacifica_dbw.dbc, one line per frame (as `ulc_decode` prints), written to --out.

  --reader plain       lines split by hand (the fastest a Python reader gets), cantools decodes
  --reader python-can  python-can's can.LogReader reads the log (its canutils reader), cantools
                       decodes
  --json               one JSON object per frame instead of text

Prints one JSON line on stdout: {"frames": N, "decoded": M, "cpu_s": S, "frames_per_s": R},
CPU time of the read-decode-format loop (time.process_time, so interpreter start-up and the DBC
load are not counted). Frames cantools cannot decode (unknown id, bad data) are printed with the
reason, as ulc_decode does.
"""

import argparse
import json
import os
import sys
import time

import cantools

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def plain_frames(path):
    with open(path, "r", encoding="ascii") as f:
        for line in f:
            if not line.startswith("("):
                continue
            parts = line.split()
            t = float(parts[0][1:-1])
            ident, _, data = parts[2].partition("#")
            yield t, int(ident, 16), bytes.fromhex(data)


def python_can_frames(path):
    import can  # python-can

    for msg in can.LogReader(path):
        yield msg.timestamp, msg.arbitration_id, bytes(msg.data)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("log")
    ap.add_argument("--reader", choices=["plain", "python-can"], default="plain")
    ap.add_argument("--json", action="store_true")
    ap.add_argument("--out", default=os.devnull)
    ap.add_argument("--dbc", default=os.path.join(REPO, "ulc", "dbw", "pacifica_dbw.dbc"))
    a = ap.parse_args()

    db = cantools.database.load_file(a.dbc)
    names = {m.frame_id: m.name for m in db.messages}
    frames = plain_frames(a.log) if a.reader == "plain" else python_can_frames(a.log)
    n = decoded = 0
    start = time.process_time()
    with open(a.out, "w", encoding="utf-8") as out:
        for t, ident, data in frames:
            n += 1
            name = names.get(ident)
            try:
                if name is None:
                    raise KeyError("unknown id")
                signals = db.decode_message(ident, data, decode_choices=True)
            except Exception as e:  # cantools raises several types for bad data
                if a.json:
                    out.write(json.dumps({"t": t, "id": ident, "error": str(e)}) + "\n")
                else:
                    out.write("%.6f %03X error: %s\n" % (t, ident, e))
                continue
            decoded += 1
            if a.json:
                out.write(json.dumps({"t": t, "id": ident, "name": name,
                                      "signals": {k: (v if isinstance(v, (int, float)) else str(v))
                                                  for k, v in signals.items()}}) + "\n")
            else:
                out.write("%.6f %03X %s %s\n" % (t, ident, name,
                                                  " ".join("%s=%s" % kv for kv in signals.items())))
    cpu = time.process_time() - start
    print(json.dumps({"frames": n, "decoded": decoded, "cpu_s": cpu,
                      "frames_per_s": n / cpu if cpu > 0 else 0.0}))
    return 0


if __name__ == "__main__":
    sys.exit(main())
