#!/usr/bin/env python3
"""An independent check of OEM files in KVN, written for the tests from the text of CCSDS
502.0-B-2 ("Orbit Data Messages", section 5: OEM header table 5-2, metadata table 5-3, data
lines 5.2.4) and 502.0-B-1 for version 1.0. It shares no code with formflight's reader.

Checks: the header starts with CCSDS_OEM_VERS, has CREATION_DATE and ORIGINATOR (comments only
between the version and CREATION_DATE); every segment is META_START, the metadata keywords in the
table's order with the mandatory ones present, META_STOP, then data lines of an epoch and six
(or nine, in 2.0) numbers with increasing epochs inside START_TIME..STOP_TIME.
Usage: oem_checker.py FILE... ; exit 0 when all pass, 1 with one line per problem."""
import datetime
import re
import sys

META_ORDER = ["OBJECT_NAME", "OBJECT_ID", "CENTER_NAME", "REF_FRAME", "REF_FRAME_EPOCH", "TIME_SYSTEM",
              "START_TIME", "USEABLE_START_TIME", "USEABLE_STOP_TIME", "STOP_TIME", "INTERPOLATION",
              "INTERPOLATION_DEGREE"]
META_MANDATORY = {"OBJECT_NAME", "OBJECT_ID", "CENTER_NAME", "REF_FRAME", "TIME_SYSTEM", "START_TIME", "STOP_TIME"}
EPOCH = re.compile(r"^(\d{4})-(\d{2})-(\d{2})T(\d{2}):(\d{2}):(\d{2})(\.\d+)?Z?$")
NUMBER = re.compile(r"^[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?$")


def epoch(text):
    m = EPOCH.match(text)
    if not m:
        raise ValueError("bad epoch " + text)
    y, mo, d, h, mi, s = (int(g) for g in m.groups()[:6])
    frac = float(m.group(7) or 0.0)
    return datetime.datetime(y, mo, d, h, mi, s) + datetime.timedelta(seconds=frac)


def check(path):
    problems = []
    lines = [l.strip() for l in open(path, encoding="ascii").read().split("\n")]
    items = [(n + 1, l) for n, l in enumerate(lines) if l]
    pos = 0

    def key(line):
        k, _, v = line.partition("=")
        return k.strip(), v.strip()

    if not items or key(items[0][1])[0] != "CCSDS_OEM_VERS":
        return [f"{path}:1: the first keyword is not CCSDS_OEM_VERS"]
    version = key(items[0][1])[1]
    if version not in ("1.0", "2.0"):
        problems.append(f"{path}:{items[0][0]}: version {version}")
    pos = 1
    while pos < len(items) and items[pos][1].startswith("COMMENT"):
        pos += 1
    for name in ("CREATION_DATE", "ORIGINATOR"):
        if pos >= len(items) or key(items[pos][1])[0] != name:
            problems.append(f"{path}:{items[min(pos, len(items) - 1)][0]}: {name} expected")
            return problems
        pos += 1
    segments = 0
    while pos < len(items):
        n, line = items[pos]
        if line != "META_START":
            problems.append(f"{path}:{n}: META_START expected")
            return problems
        pos += 1
        while pos < len(items) and items[pos][1].startswith("COMMENT"):
            pos += 1
        meta = {}
        last = -1
        while pos < len(items) and items[pos][1] != "META_STOP":
            n, line = items[pos]
            k, v = key(line)
            if k not in META_ORDER:
                problems.append(f"{path}:{n}: unknown metadata keyword {k}")
            elif META_ORDER.index(k) <= last:
                problems.append(f"{path}:{n}: {k} out of order")
            else:
                last = META_ORDER.index(k)
            meta[k] = v
            pos += 1
        if pos >= len(items):
            problems.append(f"{path}: META_STOP missing")
            return problems
        for k in sorted(META_MANDATORY - set(meta)):
            problems.append(f"{path}:{items[pos][0]}: mandatory {k} missing")
        pos += 1
        while pos < len(items) and items[pos][1].startswith("COMMENT"):
            pos += 1
        start, stop = epoch(meta.get("START_TIME", "0001-01-01T00:00:00")), epoch(meta.get("STOP_TIME", "9999-01-01T00:00:00"))
        previous = None
        samples = 0
        while pos < len(items) and items[pos][1] not in ("META_START", "COVARIANCE_START"):
            n, line = items[pos]
            fields = line.split()
            if len(fields) not in ((7, 10) if version == "2.0" else (7,)):
                problems.append(f"{path}:{n}: {len(fields)} fields on a data line")
            elif not all(NUMBER.match(f) for f in fields[1:]):
                problems.append(f"{path}:{n}: a field is not a number")
            else:
                t = epoch(fields[0])
                if previous is not None and t <= previous:
                    problems.append(f"{path}:{n}: epochs do not increase")
                if t < start or t > stop:
                    problems.append(f"{path}:{n}: epoch outside START_TIME..STOP_TIME")
                previous = t
            samples += 1
            pos += 1
        if samples == 0:
            problems.append(f"{path}: a segment without data lines")
        segments += 1
        if pos < len(items) and items[pos][1] == "COVARIANCE_START":
            while pos < len(items) and items[pos][1] != "COVARIANCE_STOP":
                pos += 1
            pos += 1
    if segments == 0:
        problems.append(f"{path}: no segment")
    return problems


if __name__ == "__main__":
    all_problems = []
    for file in sys.argv[1:]:
        all_problems += check(file)
    for p in all_problems:
        print(p)
    sys.exit(1 if all_problems else 0)
