#!/usr/bin/env python3
"""legforce against the OpenSim 4.6 pipeline on the same problems, interleaved (issue 13).

The problems: N random one-foot braking requests (fixed seed; the study's mean
subject, postures and pedal loads across the study's ranges, as examples/latency
draws them), without the seat, so that the OpenSim side's problem is a plain LP.

The OpenSim pipeline, per problem (OpenSim from PyPI, `opensim==4.6`; scipy's HiGHS):
  set the right leg's six coordinates to the model posture legforce reports
  (`model_posture_deg`), realize Position, read the 37 leg elements' lengths
  (Muscle.getLength) and their 37 x 6 moment arms (Muscle.computeMomentArm), then
  solve the min/max LP  min beta  s.t.  R' f = d,  0 <= f <= beta F  over the four
  coordinates without a support (hip_flexion, knee_angle, ankle_angle,
  subtalar_angle), with legforce's muscle demand d (`joint_moments_Nm`) and OpenSim's
  max isometric forces F.
That leaves out of the OpenSim side what legforce also does (the demand from the
pedal load and gravity, the subject scaling, the min-norm tie-break, JSON in and
out), so the ratio favours OpenSim. Its model is the unscaled gait2392: scaling
changes no cost. The betas differ (other strengths: legforce uses Table A1 x the
group factors over 35 muscles) and are printed only as a sanity check.

legforce, on the same requests:
  in process: `examples/time_requests` (JSON text in, JSON text out per request);
  batch route: one POST /v1/predictions:batch of all N to `legforce serve` (SQLite,
  127.0.0.1), the wall time until the whole answer is read, with
  "fields": ["max_activation", "muscles.force_N", "muscles.activation"].

Interleaved: each pass times OpenSim, legforce in process and the batch route on
all N problems, in an order that rotates from pass to pass; the ratio is taken per
pass and the median over passes is reported.

Run from the repository root, with a Python that has opensim, numpy and scipy:
    python tools/opensim_speed.py [--n 200] [--passes 5] [--model PATH.osim]
Without opensim or scipy it says so and exits 0 (nothing to compare).
"""

import argparse
import json
import os
import random
import socket
import statistics
import subprocess
import sys
import tempfile
import time
import urllib.request

try:
    import numpy as np
    import opensim as osim
    from scipy.optimize import linprog
except ImportError as e:  # the comparison needs all three
    print(f"opensim_speed: skipped: {e.name} is not installed (pip install -r tools/requirements-opensim.txt scipy)")
    sys.exit(0)

COORDS = ["hip_flexion", "hip_adduction", "hip_rotation", "knee_angle", "ankle_angle", "subtalar_angle"]
FREE = ["hip_flexion", "knee_angle", "ankle_angle", "subtalar_angle"]  # no support in one_foot_braking
FIELDS = ["max_activation", "muscles.force_N", "muscles.activation"]
SEED = 13


def requests(n):
    rng = random.Random(SEED)
    out = []
    for _ in range(n):
        out.append({
            "subject": {"mass_kg": 74.4, "stature_cm": 178.4, "hip_to_hip_cm": 16.7, "femur_cm": 42.8, "leg_cm": 41.2},
            "strength": {"groups": {"knee_flexors": 0.6225, "knee_extensors": 0.561, "hip_abductors": 0.554, "hip_adductors": 0.593}},
            "task": "one_foot_braking", "criterion": "minmax", "seat": "none",
            "posture": {"convention": "seed", "hip_flexion": rng.uniform(110, 130), "hip_abduction": rng.uniform(90, 98),
                        "knee": rng.uniform(95, 150), "ankle": rng.uniform(80, 100)},
            "pedal": {"force_x_N": rng.uniform(100, 700), "force_y_N": rng.uniform(50, 400), "torque_z_Nm": rng.uniform(0, 35)},
        })
    return out


class OpenSimPipeline:
    def __init__(self, path):
        osim.Logger.setLevelString("error")  # the geometry files (.vtp) are not needed
        self.model = osim.Model(path)
        self.state = self.model.initSystem()
        cs = self.model.getCoordinateSet()
        self.coords = [cs.get(c + "_r") for c in COORDS]
        ms = self.model.getMuscles()
        # the right leg's muscles (gait2392: 43 per leg; the study maps 37 elements of them)
        self.muscles = [ms.get(i) for i in range(ms.getSize()) if ms.get(i).getName().endswith("_r")]
        self.strengths = np.array([m.getMaxIsometricForce() for m in self.muscles])

    def solve(self, posture_deg, demand):
        for c, name in zip(self.coords, COORDS):
            c.setValue(self.state, np.radians(posture_deg[name]), False)
        self.model.realizePosition(self.state)
        lengths = [m.getLength(self.state) for m in self.muscles]
        arms = np.array([[m.computeMomentArm(self.state, c) for c in self.coords] for m in self.muscles])
        n = len(self.muscles)
        rows = [COORDS.index(c) for c in FREE]
        a_eq = np.hstack([arms[:, rows].T, np.zeros((len(rows), 1))])
        b_eq = np.array([demand[c] for c in FREE])
        a_ub = np.hstack([np.eye(n), -self.strengths[:, None]])
        cost = np.zeros(n + 1)
        cost[n] = 1.0
        lp = linprog(cost, A_ub=a_ub, b_ub=np.zeros(n), A_eq=a_eq, b_eq=b_eq, bounds=[(0, None)] * (n + 1), method="highs")
        return lp.x[n] if lp.status == 0 else float("nan"), lengths


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--n", type=int, default=200)
    ap.add_argument("--passes", type=int, default=5)
    ap.add_argument("--model", default="../shared/opensim/gait2392_thelen2003muscle.osim")
    args = ap.parse_args()
    if not os.path.exists(args.model):
        print(f"opensim_speed: skipped: {args.model} not found (pass --model PATH to gait2392_thelen2003muscle.osim)")
        return
    subprocess.run(["cargo", "build", "--release", "--quiet", "--bin", "legforce", "--example", "time_requests"], check=True)
    target = os.environ.get("CARGO_TARGET_DIR", "target")
    legforce, timer = f"{target}/release/legforce", f"{target}/release/examples/time_requests"
    work = tempfile.mkdtemp(prefix="legforce-osim-speed.")
    reqs = requests(args.n)
    with open(f"{work}/requests.json", "w") as f:
        json.dump(reqs, f)
    subprocess.run([timer, f"{work}/requests.json", "1", f"{work}/answers.json"], check=True, stdout=subprocess.DEVNULL)
    answers = json.load(open(f"{work}/answers.json"))
    problems = [(a["model_posture_deg"]["right"], a["joint_moments_Nm"]["right"]) for a in answers]

    pipeline = OpenSimPipeline(args.model)
    token = subprocess.run([legforce, "token", "create", "--scope", "read", "--db", f"{work}/speed.db"], check=True, capture_output=True, text=True).stdout.strip()
    port = free_port()
    server = subprocess.Popen([legforce, "serve", "--addr", f"127.0.0.1:{port}", "--db", f"{work}/speed.db"], stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True)
    try:
        for line in server.stdout:
            if "listening" in line:
                break
        body = json.dumps({"requests": reqs, "fields": FIELDS}).encode()

        def run_osim():
            t = time.perf_counter()
            betas = [pipeline.solve(p, d)[0] for p, d in problems]
            return time.perf_counter() - t, betas

        def run_process():
            out = subprocess.run([timer, f"{work}/requests.json", "1"], check=True, capture_output=True, text=True).stdout
            return json.loads(out)["round_s"][0], None

        def run_batch():
            req = urllib.request.Request(f"http://127.0.0.1:{port}/v1/predictions:batch", data=body, method="POST",
                                         headers={"Authorization": f"Bearer {token}", "Content-Type": "application/json"})
            t = time.perf_counter()
            with urllib.request.urlopen(req) as r:
                answer = r.read()
            elapsed = time.perf_counter() - t
            results = json.loads(answer)["results"]
            if any(x["status"] != 200 for x in results):
                raise SystemExit("opensim_speed: a batch item failed")
            return elapsed, None

        runs = [("opensim", run_osim), ("legforce in process", run_process), ("legforce batch route", run_batch)]
        run_batch()  # one warm-up request: connection, first allocations
        times = {name: [] for name, _ in runs}
        betas = None
        for p in range(args.passes):
            for k in range(len(runs)):
                name, fn = runs[(p + k) % len(runs)]
                seconds, b = fn()
                times[name].append(seconds)
                betas = b if b is not None else betas
    finally:
        server.terminate()
        server.wait()

    n = args.n
    print(f"{n} one-foot braking problems (seed {SEED}, no seat), {args.passes} interleaved passes; opensim {osim.__version__}, model {args.model}")
    for name, v in times.items():
        per = [1e6 * s / n for s in v]
        print(f"  {name}: median {statistics.median(per):.1f} us per problem (passes: {', '.join(f'{x:.1f}' for x in per)})")
    for name in ("legforce in process", "legforce batch route"):
        ratios = [o / l for o, l in zip(times["opensim"], times[name])]
        print(f"  opensim / {name}: median {statistics.median(ratios):.0f}x (passes: {', '.join(f'{r:.0f}' for r in ratios)})")
    lf = [a["max_activation"] for a in answers]
    print(f"  sanity: largest activation, legforce median {statistics.median(lf):.3f}; OpenSim LP beta median {statistics.median(betas):.3f} (other strengths, see the docstring)")


if __name__ == "__main__":
    main()
