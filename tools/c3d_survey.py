#!/usr/bin/env python3
"""Survey the public C3D files in ../shared/c3d with independent readers.

For every file, what ezc3d (PyPI `ezc3d`) reads: analog labels, units, rate,
scale, offset, general scale, format, the number of samples, and per channel a
few sample values and summaries. Where ezc3d cannot read a file (it refuses
MIPS/SGI files), the `c3d` package (PyPI `c3d`) is the reference instead, and
where both read a file, the largest difference between them is recorded.

Output: tests/fixtures/c3d/survey.json (small: values at a few indices, not
the signals). `tests/c3d_survey.rs` opens every file with legforce's reader and
compares with it. Usage (see tools/README-emg.md):

    python3 -m venv /tmp/ezc3d-venv
    /tmp/ezc3d-venv/bin/pip install ezc3d==1.7.2 c3d==0.6.0 numpy
    /tmp/ezc3d-venv/bin/python tools/c3d_survey.py [../shared/c3d] [out.json]

Credit: the files are the pyomeca/ezc3d-testFiles samples and the c3d.org
samples kept in biomechanics-foundation/c3dio (see ../shared/README.md); only
values read from them are written here.
"""
import hashlib
import json
import os
import struct
import sys
import warnings

import numpy as np

# Sample indices recorded per channel: evenly spaced, first and last included.
N_PICKS = 7


def picks(n):
    if n == 0:
        return []
    return sorted(set(int(round(i * (n - 1) / (N_PICKS - 1))) for i in range(N_PICKS)))


def strip_list(v):
    return [str(s).strip() for s in v]


def read_ezc3d(path):
    import ezc3d
    c = ezc3d.c3d(path)
    p = c["parameters"]
    a = p.get("ANALOG", {})

    def val(name, default=None):
        return a[name]["value"] if name in a else default

    used = int(np.asarray(val("USED", [0])).ravel()[0]) if val("USED") is not None and np.size(val("USED")) else 0
    data = np.asarray(c["data"]["analogs"])[0] if used else np.zeros((0, 0))
    return {
        "used": used,
        "rate": float(np.asarray(val("RATE", [0])).ravel()[0]) if np.size(val("RATE", [])) else None,
        "labels": strip_list(val("LABELS", []))[:used],
        "units": strip_list(val("UNITS", []))[:used],
        "scale": [float(s) for s in np.asarray(val("SCALE", [])).ravel()[:used]],
        "offset": [int(s) for s in np.asarray(val("OFFSET", [])).ravel()[:used]],
        "gen_scale": float(np.asarray(val("GEN_SCALE", [1.0])).ravel()[0]),
        "format": strip_list(val("FORMAT", [])),
    }, data


def read_c3d_package(path):
    import c3d
    with open(path, "rb") as h, warnings.catch_warnings():
        warnings.simplefilter("ignore")
        r = c3d.Reader(h)
        frames = [a for (_, _, a) in r.read_frames()]
        g = r.get("ANALOG")

        def strs(name):
            p = g.get(name) if g is not None else None
            return strip_list(p.string_array) if p is not None and p.bytes else []

        used = int(r.analog_used)
        fmt = strs("FORMAT")
        meta = {
            "used": used,
            "rate": float(r.analog_rate),
            "labels": strs("LABELS")[:used],
            "units": strs("UNITS")[:used],
            "scale": [float(s) for s in np.ravel(g.get("SCALE").float_array)[:used]] if used else [],
            "offset": [int(s) for s in np.ravel(g.get("OFFSET").int16_array)[:used]] if used else [],
            "gen_scale": float(g.get("GEN_SCALE").float_value) if used else 1.0,
            "format": fmt,
        }
    data = np.concatenate(frames, axis=1) if frames and used else np.zeros((0, 0))
    return meta, data


def g10(v):
    """10 significant digits: far finer than any file's resolution, half the bytes."""
    return float("%.10g" % v)


def file_facts(b):
    """Processor and storage format, read from the bytes themselves (header
    word 1 byte 1: parameter block; its byte 4: 84 Intel, 85 DEC, 86 MIPS;
    header words 7-8: the scale, negative for floating-point data)."""
    pblock = b[0]
    proc = {84: "Intel", 85: "DEC", 86: "MIPS"}.get(b[512 * (pblock - 1) + 3], "?")
    raw = b[12:16]
    if proc == "MIPS":
        scale = struct.unpack(">f", raw)[0]
    elif proc == "DEC":
        scale = struct.unpack("<f", raw[2:4] + raw[0:2])[0] / 4.0
    else:
        scale = struct.unpack("<f", raw)[0]
    return {"processor": proc, "float_data": bool(scale < 0)}


def channel_summary(x):
    n = len(x)
    idx = picks(n)
    x = np.asarray(x, dtype=np.float64)
    imin, imax = (int(np.argmin(x)), int(np.argmax(x))) if n else (0, 0)
    return {
        "samples": n,
        "at": idx,
        "values": [g10(x[i]) for i in idx],
        "min": g10(x[imin]) if n else None,
        "argmin": imin,
        "max": g10(x[imax]) if n else None,
        "argmax": imax,
        "mean": g10(np.mean(x)) if n else None,
        "rms": g10(np.sqrt(np.mean(x * x))) if n else None,
        "distinct": int(len(np.unique(x))),
    }


def survey(folder):
    out = {}
    for name in sorted(os.listdir(folder)):
        if not name.lower().endswith(".c3d"):
            continue
        path = os.path.join(folder, name)
        with open(path, "rb") as h:
            b = h.read()
        entry = {"sha256": hashlib.sha256(b).hexdigest()}
        entry.update(file_facts(b))
        refs = {}
        for tag, fn in (("ezc3d", read_ezc3d), ("c3d", read_c3d_package)):
            try:
                refs[tag] = fn(path)
            except Exception as e:  # a refusal is a finding, not a failure
                entry[tag + "_error"] = "%s: %s" % (type(e).__name__, str(e)[:200])
        if not refs:
            entry["reference"] = None
            out[name] = entry
            continue
        ref = "ezc3d" if "ezc3d" in refs else "c3d"
        meta, data = refs[ref]
        entry["reference"] = ref
        entry.update(meta)
        entry["channels"] = [channel_summary(data[k]) for k in range(data.shape[0])]
        if len(refs) == 2:
            a, b = refs["ezc3d"][1], refs["c3d"][1]
            if a.shape == b.shape and a.size:
                sg = np.abs(np.array(refs["ezc3d"][0]["scale"]) * refs["ezc3d"][0]["gen_scale"])
                counts = np.max(np.abs(a - b), axis=1) / np.where(sg > 0, sg, 1.0)
                entry["ezc3d_vs_c3d_max_counts"] = float(np.max(counts))
            else:
                entry["ezc3d_vs_c3d_shapes"] = [list(a.shape), list(b.shape)]
        out[name] = entry
    return out


def dump(result):
    """Indented JSON with each channel summary on one line (small, readable diffs)."""
    lines = {}
    for f in result["files"].values():
        for i, ch in enumerate(f.get("channels", [])):
            key = "@@%d@@" % len(lines)
            lines[key] = json.dumps(ch, sort_keys=True)
            f["channels"][i] = key
    text = json.dumps(result, indent=1, sort_keys=True)
    for key, line in lines.items():
        text = text.replace('"%s"' % key, line)
    return text + "\n"


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    folder = sys.argv[1] if len(sys.argv) > 1 else os.path.join(here, "..", "..", "shared", "c3d")
    dest = sys.argv[2] if len(sys.argv) > 2 else os.path.join(here, "..", "tests", "fixtures", "c3d", "survey.json")
    import ezc3d
    import c3d
    result = {
        "tools": {"ezc3d": getattr(ezc3d, "__version__", "?"), "c3d": c3d.__version__, "numpy": np.__version__},
        "picks_per_channel": N_PICKS,
        "files": survey(folder),
    }
    with open(dest, "w") as h:
        h.write(dump(result))
    print("wrote", dest, len(result["files"]), "files")


if __name__ == "__main__":
    main()
