#!/usr/bin/env python3
"""Cross-check of the C++ codec (ulc::dbw) against cantools on ulc/dbw/pacifica_dbw.dbc.

For every message of the DBC it generates --frames "legal" random frames (multiplexer and enum
signals drawn from their defined values, bits no signal covers left 0) and as many fully random
ones, decodes all of them with the C++ codec (through the dbw_dump helper) and with cantools,
and requires:
  * a frame the C++ codec accepts decodes in cantools too, to the same set of signals (DBC
    names FIELD_MODE map to the spec's FIELD), with the same values (relative 1e-12: cantools
    computes raw * factor, the C++ codec raw * num / den, which may differ in the last bit);
    the one spec special value SVEL raw 0 = 500 deg/s is the only exception;
  * the reserved bits the C++ codec reports are exactly the bits no DBC signal of the frame's
    multiplexer page covers;
  * a frame the C++ codec rejects is rejected for a reason the DBC confirms: an undefined
    multiplexer value (cantools fails too) or enum value (not in the DBC's value table), or
    reserved bits set in 0x076;
  * at least --frames frames per message were compared value by value;
  * the DBC's DLCs, names and cycle times match the C++ descriptors;
  * with --ulc-decode and --log: `ulc_decode --json LOG` prints the same values cantools decodes.

Fails (exit 1), never skips, when cantools is missing. python3 is taken from PATH; if that
interpreter lacks cantools, the repository's .venv (or $ULC_VENV) is tried before failing.
"""

import argparse
import math
import os
import random
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(os.path.dirname(HERE))

try:
    import cantools
except ImportError:
    venv = os.environ.get("ULC_VENV", os.path.join(REPO, ".venv"))
    venv_python = os.path.join(venv, "bin", "python")
    # The venv's python is often a symlink to the same binary, so tell the two apart by the
    # guard variable, not by path.
    if os.path.exists(venv_python) and not os.environ.get("ULC_CROSS_CHECK_REEXEC"):
        os.environ["ULC_CROSS_CHECK_REEXEC"] = "1"
        os.execv(venv_python, [venv_python] + sys.argv)
    print("FAIL: cantools is not importable by %s (nor by %s); run scripts/setup.sh" % (sys.executable, venv_python))
    sys.exit(1)

# DBC signal names of mode-dependent fields -> the spec name the C++ codec lists.
SPEC_NAME = {
    "PCMD_PEDAL": "PCMD", "PCMD_PERCENT": "PCMD", "PCMD_TORQUE": "PCMD", "PCMD_TORQUE_RQ": "PCMD",
    "PCMD_DECEL": "PCMD",
    "PI_PEDAL": "PI", "PC_PEDAL": "PC", "PO_PEDAL": "PO", "PI_TORQUE": "PI", "PC_DECEL": "PC", "PO_DECEL": "PO",
    "SCMD_ANGLE": "SCMD", "SCMD_TORQUE": "SCMD",
    "CMD_ANGLE": "CMD", "CMD_TORQUE": "CMD",
    "YAW_CMD_RATE": "YAW_CMD", "YAW_CMD_CURV": "YAW_CMD",
}
# Signals whose value table names special raw values rather than an enumeration.
SPECIAL_VALUES = {"SVEL", "BRKTRQR", "BRKTRQA"}


def signal_mask(sig):
    return ((1 << sig.length) - 1) << sig.start


def active_signals(msg, payload):
    """The signals of msg that apply to payload (non-multiplexed ones plus its pages')."""
    out = []
    mux_values = {}
    for sig in msg.signals:
        if sig.is_multiplexer:
            mux_values[sig.name] = (payload >> sig.start) & ((1 << sig.length) - 1)
    for sig in msg.signals:
        if sig.multiplexer_ids is None:
            out.append(sig)
        elif mux_values.get(sig.multiplexer_signal) in sig.multiplexer_ids:
            out.append(sig)
    return out


def raw_of(sig, payload):
    raw = (payload >> sig.start) & ((1 << sig.length) - 1)
    if sig.is_signed and raw >> (sig.length - 1):
        raw -= 1 << sig.length
    return raw


def enum_values(sig):
    if sig.choices is None or sig.name in SPECIAL_VALUES:
        return None
    return sorted(int(k) for k in sig.choices.keys())


def legal_payload(msg, rng):
    """Random payload with defined multiplexer/enum values and uncovered bits zero."""
    nbits = 8 * msg.length
    p = rng.getrandbits(nbits)
    for sig in msg.signals:  # multiplexers first: they decide which signals apply
        if sig.is_multiplexer:
            choices = sorted(set(i for s in msg.signals if s.multiplexer_ids for i in s.multiplexer_ids)
                             | set(enum_values(sig) or []))
            p = (p & ~signal_mask(sig)) | (rng.choice(choices) << sig.start)
    covered = 0
    for sig in active_signals(msg, p):
        covered |= signal_mask(sig)
        values = enum_values(sig)
        if values is not None and not sig.is_multiplexer:
            p = (p & ~signal_mask(sig)) | (rng.choice(values) << sig.start)
    return p & covered


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--dump", required=True, help="path of the dbw_dump helper")
    ap.add_argument("--dbc", required=True)
    ap.add_argument("--frames", type=int, default=10000, help="legal frames per message (and as many random)")
    ap.add_argument("--seed", type=int, default=20181105)
    ap.add_argument("--ulc-decode", help="also compare `ulc_decode --json LOG` with cantools")
    ap.add_argument("--log", help="candump log for --ulc-decode")
    args = ap.parse_args()

    db = cantools.database.load_file(args.dbc)
    failures = []

    def fail(text):
        failures.append(text)
        if len(failures) <= 30:
            print("FAIL:", text)

    # Descriptors vs DBC
    desc = {}
    for line in subprocess.run([args.dump, "--descriptors"], check=True, capture_output=True, text=True).stdout.split("\n"):
        if line:
            i, name, length, period, _timeout, _direction = line.split("|")
            desc[int(i)] = (name, int(length), int(period))
    dbc_ids = {m.frame_id for m in db.messages}
    if dbc_ids != set(desc):
        fail("DBC ids %s != C++ descriptor ids %s" % (sorted(dbc_ids), sorted(desc)))
    for m in db.messages:
        if m.frame_id in desc:
            name, length, period = desc[m.frame_id]
            if (m.name, m.length, m.cycle_time or 0) != (name, length, period):
                fail("0x%03X: DBC (%s, %d, %s) != C++ (%s, %d, %d)" % (m.frame_id, m.name, m.length, m.cycle_time,
                                                                     name, length, period))

    # Frames
    rng = random.Random(args.seed)
    frames = []  # (msg, payload)
    for m in sorted(db.messages, key=lambda x: x.frame_id):
        for _ in range(args.frames):
            frames.append((m, legal_payload(m, rng)))
        for _ in range(args.frames):
            frames.append((m, rng.getrandbits(8 * m.length)))
    stdin = "".join("%X#%s\n" % (m.frame_id, p.to_bytes(m.length, "little").hex().upper()) for m, p in frames)
    out = subprocess.run([args.dump], input=stdin, check=True, capture_output=True, text=True).stdout.split("\n")
    if len(out) - 1 != len(frames):
        fail("dbw_dump printed %d lines for %d frames" % (len(out) - 1, len(frames)))
        return report(failures, {})

    compared = {m.frame_id: 0 for m in db.messages}
    rejected = {m.frame_id: {} for m in db.messages}
    for (m, p), line in zip(frames, out):
        data = p.to_bytes(m.length, "little")
        where = "0x%03X#%s" % (m.frame_id, data.hex().upper())
        try:
            ref = m.decode(data, decode_choices=False, scaling=True)
            ref_error = None
        except cantools.database.errors.DecodeError as e:
            ref, ref_error = None, str(e)
        active = active_signals(m, p)
        covered = 0
        for sig in active:
            covered |= signal_mask(sig)
        uncovered = p & ~covered
        parts = line.split("|")
        if parts[0] == "ok":
            reserved = int(parts[1], 16)
            if ref_error is not None:
                fail("%s: C++ accepts, cantools fails: %s" % (where, ref_error))
                continue
            if reserved != uncovered:
                fail("%s: C++ reserved bits %x != bits no DBC signal covers %x" % (where, reserved, uncovered))
            cpp = {}
            for item in parts[2].split(","):
                if item:
                    k, v = item.split("=")
                    cpp[k] = float(v)
            mapped = {}
            for sig in active:
                value = float(ref[sig.name])
                if sig.name == "SVEL" and raw_of(sig, p) == 0:
                    value = 500.0  # spec: 0x00 = no limit = 500 deg/s
                mapped[SPEC_NAME.get(sig.name, sig.name)] = value
            if set(cpp) != set(mapped):
                fail("%s: C++ signals %s != DBC signals %s" % (where, sorted(cpp), sorted(mapped)))
                continue
            for k in cpp:
                if not math.isclose(cpp[k], mapped[k], rel_tol=1e-12, abs_tol=1e-12):
                    fail("%s: %s C++ %r != cantools %r" % (where, k, cpp[k], mapped[k]))
            compared[m.frame_id] += 1
        elif parts[0] == "err":
            reason, field = parts[1], parts[2]
            rejected[m.frame_id][reason] = rejected[m.frame_id].get(reason, 0) + 1
            if reason in ("unknown MUX", "undefined value"):
                sig = next((s for s in m.signals if SPEC_NAME.get(s.name, s.name) == field), None)
                if sig is None:
                    fail("%s: C++ names field %r the DBC lacks" % (where, field))
                elif sig.is_multiplexer:
                    if ref_error is None:
                        fail("%s: C++ rejects %s (%s), cantools decodes it" % (where, field, reason))
                else:
                    values = enum_values(sig)
                    if values is None or raw_of(sig, p) in values:
                        fail("%s: C++ says %s undefined, DBC defines %s" % (where, field, raw_of(sig, p)))
            elif reason == "reserved bits set":
                if m.frame_id != 0x076 or uncovered == 0:
                    fail("%s: C++ rejects reserved bits, DBC-uncovered bits %x" % (where, uncovered))
            else:
                fail("%s: unexpected C++ rejection %r" % (where, reason))
        else:
            fail("%s: unparsable dbw_dump line %r" % (where, line))

    if args.ulc_decode:
        check_ulc_decode(db, args.ulc_decode, args.log, fail)

    for m in db.messages:
        if compared[m.frame_id] < args.frames:
            fail("0x%03X %s: only %d frames compared (need %d)" % (m.frame_id, m.name, compared[m.frame_id], args.frames))
    return report(failures, compared, rejected)


def check_ulc_decode(db, exe, log, fail):
    """ulc_decode's JSON numbers equal cantools' decode of the same log lines."""
    import json
    lines = [l for l in open(log) if l.startswith("(")]
    out = subprocess.run([exe, "--json", "--no-summary", log], capture_output=True, text=True).stdout.splitlines()
    if len(out) != len(lines):
        fail("ulc_decode printed %d lines for %d frames of %s" % (len(out), len(lines), log))
        return
    checked = 0
    for line, js in zip(lines, out):
        o = json.loads(js)
        frame = line.split()[2]
        fid, data = frame.split("#")
        try:
            m = db.get_message_by_frame_id(int(fid, 16))
        except KeyError:
            if "error" not in o:
                fail("ulc_decode decodes %s, which the DBC lacks" % frame)
            continue
        payload = int.from_bytes(bytes.fromhex(data), "little")
        ref = m.decode(bytes.fromhex(data), decode_choices=False)
        mapped = {}
        for sig in active_signals(m, payload):
            value = float(ref[sig.name])
            if sig.name == "SVEL" and raw_of(sig, payload) == 0:
                value = 500.0
            mapped[SPEC_NAME.get(sig.name, sig.name)] = value
        got = o.get("signals", {})
        if set(got) != set(mapped) or any(not math.isclose(got[k], mapped[k], rel_tol=1e-12, abs_tol=1e-12) for k in got):
            fail("ulc_decode %s: %s != cantools %s" % (frame, got, mapped))
        checked += 1
    print("ulc_decode --json: %d frames of %s equal cantools" % (checked, os.path.basename(log)))


def report(failures, compared, rejected=None):
    for fid in sorted(compared):
        extra = ""
        if rejected and rejected[fid]:
            extra = "  rejected: " + ", ".join("%s %d" % kv for kv in sorted(rejected[fid].items()))
        print("0x%03X  compared %6d%s" % (fid, compared[fid], extra))
    if failures:
        print("%d failures" % len(failures))
        return 1
    print("OK: %d messages, %d frames compared with cantools %s" % (len(compared), sum(compared.values()),
                                                                     cantools.__version__))
    return 0


if __name__ == "__main__":
    sys.exit(main())
