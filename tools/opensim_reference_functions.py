#!/usr/bin/env python3
"""OpenSim 4.6 reference for the joint functions PiecewiseLinearFunction and
NaturalCubicSpline (issue 16 part 4), written to
tests/fixtures/opensim_functions.json for tests/opensim_functions.rs.

Two parts, all plain OpenSim API output:

1. The functions themselves. PiecewiseLinearFunction and SimmSpline built
   knot by knot (addPoint), evaluated with calcValue and calcDerivative (first
   order) at the knots, 1e-9 either side of them, 200 points spread through
   and 0.3 beyond the knots' range. Two knot sets: gait2392's knee x
   translation and a seeded random set (numpy PCG64).
   NaturalCubicSpline is not a class of OpenSim 4.6: its object registry maps
   the name to SimmSpline (`OpenSimObject.newInstanceOfType("NaturalCubicSpline")`
   gives a SimmSpline), so a file that uses it loads as SimmSpline. The script
   records that class name, so the fixture says which class OpenSim used.

2. The functions in a model. Rajagopal 2016 with every <SimmSpline> tag
   renamed (opening and closing, nothing else changed) to
   PiecewiseLinearFunction, and again to NaturalCubicSpline: the knee's
   rotations and translations and the patella's coupler become those
   functions. For each variant, muscle lengths (Muscle.getLength) and moment
   arms (Muscle.computeMomentArm) of every muscle of each leg at 12 postures
   drawn through the coordinate ranges by tools/opensim_reference_legs.py's own
   sampler (subtalar unlocked, the coupled patella coordinate set from its
   coupler, every other coordinate 0).

The Rust test makes the same renaming of ../shared's file, imports it with the
generic map and compares.

Run with the OpenSim venv (tools/requirements-opensim.txt), from the
repository root:
    python tools/opensim_reference_functions.py --model ../shared/opensim/models/Rajagopal2016.osim \
        --out tests/fixtures/opensim_functions.json
"""

import argparse
import hashlib
import json
import os
import tempfile

import numpy as np
import opensim as osim

# The same sampling, coordinates and coupler handling as the legs' reference.
from opensim_reference_legs import COORDINATES, leg_geometry

GENERATOR = "tools/opensim_reference_functions.py"
SEED = 4242
N_POSTURES = 12
# gait2392's knee_angle_r -> knee x translation knots, as the .osim prints them.
KNEE_X = [-2.0944, -1.74533, -1.39626, -1.0472, -0.698132, -0.349066, -0.174533, 0.197344, 0.337395, 0.490178, 1.52146, 2.0944]
KNEE_Y = [-0.0032, 0.00179, 0.00411, 0.0041, 0.00212, -0.001, -0.0031, -0.005227, -0.005435, -0.005574, -0.005435, -0.00525]


def g(x):
    """Fourteen significant digits for the functions (the models' geometry has ten, as opensim_reference_legs.py writes it)."""
    v = float("%.14g" % x)
    return 0 if v == 0 else v


def evaluate(f, points):
    d = osim.StdVectorInt()
    d.append(0)
    return [g(f.calcValue(osim.Vector(1, t))) for t in points], [g(f.calcDerivative(d, osim.Vector(1, t))) for t in points]


def function_cases(rng):
    x_rand = np.sort(rng.uniform(-1.5, 1.5, 9))
    y_rand = rng.uniform(-0.02, 0.02, 9)
    knot_sets = [("gait2392_knee_x", KNEE_X, KNEE_Y), ("random", [float(v) for v in x_rand], [float(v) for v in y_rand])]
    cases = []
    for name, x, y in knot_sets:
        lo, hi = x[0] - 0.3, x[-1] + 0.3
        points = list(x) + [v - 1e-9 for v in x] + [v + 1e-9 for v in x] + [float(v) for v in np.linspace(lo, hi, 200)]
        for kind in ["PiecewiseLinearFunction", "NaturalCubicSpline"]:
            f = osim.OpenSimObject.newInstanceOfType(kind)
            cls = f.getConcreteClassName()
            f = osim.PiecewiseLinearFunction.safeDownCast(f) if cls == "PiecewiseLinearFunction" else osim.SimmSpline.safeDownCast(f)
            for a, b in zip(x, y):
                f.addPoint(a, b)
            values, slopes = evaluate(f, points)
            cases.append({"knots": name, "requested": kind, "opensim_class": cls, "x": x, "y": y, "points": points, "values": values, "derivatives": slopes})
    return cases


def renamed(text, kind):
    """Every SimmSpline tag of the model renamed to `kind` (tests/opensim_functions.rs does the same)."""
    return text.replace("<SimmSpline", "<" + kind).replace("</SimmSpline>", "</" + kind + ">")


def model_case(text, kind, rng):
    with tempfile.TemporaryDirectory() as d:
        path = os.path.join(d, "model.osim")
        with open(path, "w") as f:
            f.write(renamed(text, kind))
        model = osim.Model(path)
    return {"renamed_to": kind, "sides": leg_geometry(model, N_POSTURES, rng)}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--model", required=True)
    ap.add_argument("--out", required=True)
    args = ap.parse_args()
    with open(args.model, "rb") as f:
        raw = f.read()
    text = raw.decode("utf-8")
    rng = np.random.Generator(np.random.PCG64(SEED))
    out = {
        "generator": GENERATOR,
        "opensim_version": osim.__version__,
        "model": os.path.basename(args.model),
        "model_sha256": hashlib.sha256(raw).hexdigest(),
        "seed": SEED,
        "coordinates": COORDINATES,
        "functions": function_cases(rng),
        "models": [model_case(text, kind, rng) for kind in ["PiecewiseLinearFunction", "NaturalCubicSpline"]],
    }
    with open(args.out, "w") as f:
        json.dump(out, f, separators=(",", ":"))
        f.write("\n")


if __name__ == "__main__":
    main()
