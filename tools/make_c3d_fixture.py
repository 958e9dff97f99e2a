#!/usr/bin/env python3
"""Write the EMG C3D fixture and its CSV twin with an independent C3D tool.

Uses the PyPI package `c3d` (0.6) and numpy; see tools/README-emg.md.

Output (in tests/fixtures/emg/ unless a folder is given):
  mvc_fixture.c3d  3 s at 1000 Hz, 13 analog channels EMG1..EMG12 (V) and Fx (N),
                   no markers, integer format with per-channel ANALOG:SCALE,
                   non-zero ANALOG:OFFSET and ANALOG:GEN_SCALE = 0.5; labels
                   space-padded to a common width as the standard stores them.
  mvc_fixture.csv  the same samples as the `c3d` package reads them back (scale
                   and offset applied), 9 significant digits: time_s, then one
                   column per label.
  mvc_fixture.json the design (levels, force timing) the Rust test checks against.

Deterministic: a fixed seed, no clock.
"""
import json
import os
import sys

import numpy as np
import c3d

FS = 1000.0          # analog rate, Hz
POINT_RATE = 100.0   # frame rate (no markers, but the header needs one)
DURATION = 3.0       # s
# Force trapezoid: rest, rise, hold, fall, rest (s).
T_RISE0, T_RISE1, T_FALL0, T_FALL1 = 0.25, 0.75, 2.25, 2.75
PEAK_N, BASE_N = 800.0, 5.0
LABELS = ["EMG%d" % k for k in range(1, 13)] + ["Fx"]
# Designed RMS of each EMG channel during the hold (V) and at rest (fraction).
LEVELS = [0.05e-3 * (k + 1) for k in range(12)]
REST_FRACTION = 0.1
GEN_SCALE = 0.5


def force_shape(t):
    return np.interp(t, [0, T_RISE0, T_RISE1, T_FALL0, T_FALL1, DURATION],
                     [0, 0, 1, 1, 0, 0])


def main(out_dir):
    rng = np.random.default_rng(20260131)
    n = int(round(DURATION * FS))
    t = np.arange(n) / FS
    shape = force_shape(t)
    data = []
    for level in LEVELS:
        # 16 tones on a 15 Hz grid from 50 Hz with +-2 Hz jitter (no two
        # closer than 11 Hz, so beats average out over a second).
        freqs = 50.0 + 15.0 * np.arange(16) + rng.uniform(-2.0, 2.0, 16)
        phases = rng.uniform(0, 2 * np.pi, 16)
        carrier = np.sin(2 * np.pi * freqs[:, None] * t[None, :] + phases[:, None]).sum(0)
        carrier /= np.sqrt(16 / 2.0)          # unit RMS
        env = level * (REST_FRACTION + (1 - REST_FRACTION) * shape)
        data.append(env * carrier)
    data.append(BASE_N + (PEAK_N - BASE_N) * shape + rng.normal(0, 2.0, n))
    data = np.array(data)                       # (13, n)

    # Integer storage: counts = value / (scale * gen_scale) + offset.
    scales = np.array([2.5e-7 * (1 + k / 12.0) for k in range(12)] + [0.05], np.float32) / GEN_SCALE
    offsets = np.array([100 * k - 600 for k in range(12)] + [1234], np.int16)

    w = c3d.Writer(point_rate=POINT_RATE, analog_rate=FS, point_scale=0.1, gen_scale=GEN_SCALE)
    w.set_analog_labels(LABELS)
    w.set_analog_scales(scales)
    w.set_analog_offsets(offsets)
    units = ["V"] * 12 + ["N"]
    w.analog_group.add_str("UNITS", "Analog units", "".join(u.ljust(1) for u in units), 1, len(units))
    per = int(FS / POINT_RATE)
    no_points = np.zeros((0, 5), np.float32)
    # The writer truncates toward zero when it converts to int16: store the
    # value of count + 0.5 (away from zero) so that truncation lands on the
    # nearest count.
    sg = (scales.astype(np.float64) * np.float64(np.float32(GEN_SCALE)))[:, None]
    counts = data / sg + offsets[:, None]
    counts = np.rint(counts)
    nudged = counts + np.where(counts >= 0, 0.5, -0.5)
    stored = (nudged - offsets[:, None]) * sg
    for f in range(n // per):
        w.add_frames((no_points, stored[:, f * per:(f + 1) * per]))
    c3d_path = os.path.join(out_dir, "mvc_fixture.c3d")
    with open(c3d_path, "wb") as h:
        w.write(h)

    # Read it back with the same independent package.
    with open(c3d_path, "rb") as h:
        r = c3d.Reader(h)
        labels = [l.strip() for l in r.analog_labels]
        assert labels == LABELS, labels
        assert r.analog_rate == FS
        frames = [a for (_, _, a) in r.read_frames()]
    back = np.concatenate(frames, axis=1)       # (13, n)
    assert back.shape == data.shape, back.shape
    # Every sample landed on its intended count.
    assert np.allclose(back, (counts - offsets[:, None]) * sg, rtol=1e-9, atol=1e-15)

    csv_path = os.path.join(out_dir, "mvc_fixture.csv")
    with open(csv_path, "w", newline="\n") as h:
        h.write(",".join(["time_s"] + LABELS) + "\n")
        for i in range(n):
            h.write("%.3f," % t[i] + ",".join("%.9g" % v for v in back[:, i]) + "\n")

    design = {
        "sample_rate": FS,
        "labels": LABELS,
        "emg_hold_rms_V": LEVELS,
        "force_hold_N": PEAK_N,
        "force_times_s": [T_RISE0, T_RISE1, T_FALL0, T_FALL1],
        "analog_scale": [float(s) for s in scales],
        "analog_offset": [int(o) for o in offsets],
        "gen_scale": GEN_SCALE,
    }
    with open(os.path.join(out_dir, "mvc_fixture.json"), "w") as h:
        json.dump(design, h, indent=1)
        h.write("\n")
    print("wrote", c3d_path, csv_path)


if __name__ == "__main__":
    here = os.path.dirname(os.path.abspath(__file__))
    main(sys.argv[1] if len(sys.argv) > 1 else os.path.join(here, "..", "tests", "fixtures", "emg"))
