#!/usr/bin/env python3
"""OpenSim 4.6 reference geometry for the generic import of Rajagopal 2016 and
Lai-Uhlrich 2022 (issue 16 part 4).

For every muscle of each leg (each its own name) at 100 postures drawn
uniformly through the model's own coordinate ranges (numpy PCG64, fixed seed),
both legs, this writes what OpenSim itself computes:

* length     = Muscle.getLength(state) after realizing Stage::Position
* moment arm = Muscle.computeMomentArm(state, coordinate)   (metres) about the
  six leg coordinates. computeMomentArm projects the unit coordinate speed
  onto the constraints, so the knee's moment arms include the patella that
  the CoordinateCouplerConstraint drives.

Posture: the six leg coordinates of the side are set; the coupled coordinate
(knee_angle_<s>_beta) is set to the coupler's function of knee_angle, as the
constraint holds it; every other coordinate is 0. The models lock subtalar
(Rajagopal) and mtp; the study's leg moves subtalar, so the import's map
unlocks it and so does this script (setDefaultLocked(False) before
initSystem). mtp stays locked at 0, as the importer holds it.

Run with the OpenSim venv (tools/requirements-opensim.txt), from the
repository root:
    python tools/opensim_reference_legs.py --model ../shared/opensim/models/Rajagopal2016.osim \
        --out tests/fixtures/opensim_legs_rajagopal2016.json
"""

import argparse
import hashlib
import json
import math

import numpy as np
import opensim as osim

GENERATOR = "tools/opensim_reference_legs.py"
SEED = 2016
N_POSTURES = 100
COORDINATES = ["hip_flexion", "hip_adduction", "hip_rotation", "knee_angle", "ankle_angle", "subtalar_angle"]
SIDES = {"right": "_r", "left": "_l"}
UNLOCK = ["subtalar_angle"]


def g(x):
    """Ten significant digits (1e-11 m on a 0.5 m length): far below the 1e-4 m tolerance."""
    v = float("%.10g" % x)
    return 0 if v == 0 else v


def prepare(model):
    """Unlock UNLOCK, initialize, and find the CoordinateCouplerConstraints (independent, dependent, function)."""
    cs = model.getCoordinateSet()
    for sfx in SIDES.values():
        for c in UNLOCK:
            cs.get(c + sfx).setDefaultLocked(False)
    state = model.initSystem()
    couplers = []
    for i in range(model.getConstraintSet().getSize()):
        c = osim.CoordinateCouplerConstraint.safeDownCast(model.getConstraintSet().get(i))
        if c is not None:
            ind = c.getIndependentCoordinateNames()
            couplers.append((ind.get(0), c.getDependentCoordinateName(), c.getFunction()))
    return state, couplers


def leg_geometry(model, n_postures, rng):
    """Per side: every muscle of the leg, n_postures drawn through the coordinate ranges, lengths and moment arms."""
    state, couplers = prepare(model)
    cs = model.getCoordinateSet()
    muscles = model.getMuscles()
    sides = {}
    for side, sfx in SIDES.items():
        names = [muscles.get(i).getName() for i in range(muscles.getSize()) if muscles.get(i).getName().endswith(sfx)]
        ranges = [(cs.get(c + sfx).getRangeMin(), cs.get(c + sfx).getRangeMax()) for c in COORDINATES]
        postures, lengths, arms = [], [], []
        for _ in range(n_postures):
            q = [float(rng.uniform(lo, hi)) for lo, hi in ranges]
            for i in range(cs.getSize()):
                cs.get(i).setValue(state, 0.0, False)
            for c, v in zip(COORDINATES, q):
                cs.get(c + sfx).setValue(state, v, False)
            for ind, dep, f in couplers:
                if ind.endswith(sfx):
                    v = osim.Vector(1, cs.get(ind).getValue(state))
                    cs.get(dep).setValue(state, f.calcValue(v), False)
            model.realizePosition(state)
            postures.append(q)
            lengths.append([g(muscles.get(m).getLength(state)) for m in names])
            arms.append([[g(muscles.get(m).computeMomentArm(state, cs.get(c + sfx))) for c in COORDINATES] for m in names])
        sides[side] = {"muscles": names, "ranges_rad": ranges, "postures_rad": postures, "lengths_m": lengths, "moment_arms_m": arms}
    return sides


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--model", required=True)
    ap.add_argument("--out", required=True)
    args = ap.parse_args()
    with open(args.model, "rb") as f:
        sha = hashlib.sha256(f.read()).hexdigest()
    model = osim.Model(args.model)
    out = {
        "generator": GENERATOR,
        "opensim_version": osim.__version__,
        "model": args.model.split("/")[-1],
        "model_sha256": sha,
        "seed": SEED,
        "coordinates": COORDINATES,
        "unlocked": UNLOCK,
        "sides": leg_geometry(model, N_POSTURES, np.random.Generator(np.random.PCG64(SEED))),
    }
    with open(args.out, "w") as f:
        json.dump(out, f, separators=(",", ":"))
        f.write("\n")


if __name__ == "__main__":
    main()
