#!/usr/bin/env python3
"""Independent OpenSim 4.6 reference for muscle lengths and moment arms.

Loads the OpenSim gait2392 model (the public implementation of the Delp 1990
lower-extremity model), optionally scales it, and writes what OpenSim itself
computes for 37 muscles of each leg over a fixed list of postures to
tests/fixtures/opensim_reference.json. The Rust test suite compares its own
geometry against that file, so everything here is plain OpenSim API output:

* length     = Muscle.getLength(state) after realizing Stage::Position
* moment arm = Muscle.computeMomentArm(state, coordinate)   (metres)

Scaling
-------
Subjects are scaled with OpenSim's own ModelScaler, the component ScaleTool
runs for its "scaling" step. ScaleTool::run() loads the generic model
(GenericModelMaker), calls ModelScaler::processModel(model, dir, mass), then
runs MarkerPlacer. With scaling_order = "manualScale", processModel builds a
ScaleSet with one unit Scale per PhysicalFrame, copies the manual Scale
factors into it by segment name, and calls Model::scale(state, scaleSet,
preserveMassDist, mass). We call that same ModelScaler::processModel in
memory (no files written). The MarkerPlacer step is left out: the model has
no markers, and that step only moves markers and sets a default pose. It
does not change geometry. So the scaled geometry is exactly what ScaleTool
gives with manual, uniform per-body scale factors. Mass plays no part in
geometry (we keep the generic mass, finalMass = -1).

Postures
--------
A few hand-picked postures, then seeded-uniform random ones (numpy PCG64,
seed 2392). Angles use OpenSim's signs and are stored in degrees. They are
set on the _r coordinates for the "right" side and on the _l coordinates for
the "left" side. All other coordinates (pelvis incl. pelvis_ty, lumbar, mtp,
the other leg) are 0.

Run with the OpenSim venv, from the repository root:
    python tools/opensim_reference.py --model PATH/gait2392_thelen2003muscle.osim
"""

import argparse
import hashlib
import json
import math
import os
import sys

import numpy as np
import opensim as osim

GENERATOR = "tools/opensim_reference.py"
SEED = 2392
N_RANDOM = 64
FD_STEP_RAD = 1e-6
N_FRAMES_POSTURES = 10
N_PATH_POINT_POSTURES = 5

ELEMENTS = [
    "glut_med1", "glut_med2", "glut_med3", "glut_min1", "glut_min2", "glut_min3",
    "semimem", "semiten", "bifemlh", "bifemsh", "sar", "add_long", "add_mag1",
    "add_mag2", "add_mag3", "tfl", "grac", "glut_max1", "glut_max2", "glut_max3",
    "iliacus", "psoas", "peri", "rect_fem", "vas_med", "vas_int", "vas_lat",
    "med_gas", "lat_gas", "soleus", "tib_post", "flex_dig", "flex_hal", "tib_ant",
    "per_brev", "ext_dig", "ext_hal",
]
COORDINATES = [
    "hip_flexion", "hip_adduction", "hip_rotation",
    "knee_angle", "ankle_angle", "subtalar_angle",
]
# Ranges for the random postures, degrees, OpenSim signs.
RANDOM_RANGES_DEG = {
    "hip_flexion": (20.0, 110.0),
    "hip_adduction": (-20.0, 15.0),
    "hip_rotation": (-20.0, 20.0),
    "knee_angle": (-120.0, 0.0),
    "ankle_angle": (-30.0, 30.0),
    "subtalar_angle": (-15.0, 15.0),
}
SIDES = {"right": "_r", "left": "_l"}
LEG_BODIES = ["femur", "tibia", "talus", "calcn", "toes"]

# Baseline dimensions of the generic model (metres), used as scaling denominators.
BASE_HIP_TO_HIP_M = 0.167
BASE_FEMUR_M = 0.3958
BASE_LEG_M = 0.430

# Study Table 3-4 (cm): hip_to_hip, femur, leg.
SUBJECTS_CM = {
    "subject02": (19.0, 42.7, 43.5),
    "subject06": (18.1, 41.6, 37.9),
    "subject08": (17.2, 48.0, 41.7),
}

ALL_BODIES = ["pelvis"] + [b + sfx for sfx in ("_r", "_l") for b in LEG_BODIES] + ["torso"]


def postures_deg():
    """Hand-picked postures first, then seeded-uniform random ones."""
    zero = {c: 0.0 for c in COORDINATES}
    out = [dict(zero)]
    out.append(dict(zero, hip_flexion=90.0, knee_angle=-90.0))
    for c in COORDINATES:
        lo, hi = RANDOM_RANGES_DEG[c]
        out.append(dict(zero, **{c: lo}))
        out.append(dict(zero, **{c: hi}))
    out.append({c: RANDOM_RANGES_DEG[c][0] for c in COORDINATES})
    out.append({c: RANDOM_RANGES_DEG[c][1] for c in COORDINATES})
    rng = np.random.Generator(np.random.PCG64(SEED))
    for _ in range(N_RANDOM):
        out.append({c: float(rng.uniform(*RANDOM_RANGES_DEG[c])) for c in COORDINATES})
    return out


def n_hand_picked():
    return 2 + 2 * len(COORDINATES) + 2


def load_model(path):
    model = osim.Model(path)
    model.initSystem()
    return model


def scale_factors_for(hip_to_hip_m, femur_m, leg_m):
    pelvis = hip_to_hip_m / BASE_HIP_TO_HIP_M
    femur = femur_m / BASE_FEMUR_M
    tibia = leg_m / BASE_LEG_M
    f = {b: 1.0 for b in ALL_BODIES}
    f["pelvis"] = pelvis
    f["femur_r"] = f["femur_l"] = femur
    f["tibia_r"] = f["tibia_l"] = tibia
    return f


def scale_with_model_scaler(model, per_body):
    """Scale `model` in place the way ScaleTool does (ModelScaler, manualScale)."""
    scaler = osim.ModelScaler()
    scaler.setApply(True)
    order = osim.ArrayStr()
    order.append("manualScale")
    scaler.setScalingOrder(order)
    scaler.setPreserveMassDist(True)
    scaler.setPrintResultFiles(False)
    for body, k in per_body.items():
        sc = osim.Scale()
        sc.setSegmentName(body)
        sc.setScaleFactors(osim.Vec3(k, k, k))
        sc.setApply(True)
        scaler.addScale(sc)
    if not scaler.processModel(model, "", -1.0):
        raise RuntimeError("ModelScaler.processModel failed")


def vec3(v):
    return [float(v.get(i)) for i in range(3)]


def rot3(r):
    return [[float(r.get(i, j)) for j in range(3)] for i in range(3)]


class Rig:
    """A model with its state, every coordinate at 0."""

    def __init__(self, model):
        self.model = model
        self.state = model.initSystem()
        self.cs = model.getCoordinateSet()
        self.muscles = model.getMuscles()
        self.bodies = model.getBodySet()
        self.zero()

    def zero(self):
        for i in range(self.cs.getSize()):
            self.cs.get(i).setValue(self.state, 0.0, False)
        self.model.realizePosition(self.state)

    def set_posture(self, side, posture_deg):
        self.zero()
        sfx = SIDES[side]
        for c in COORDINATES:
            self.cs.get(c + sfx).setValue(self.state, math.radians(posture_deg[c]), False)
        self.model.realizePosition(self.state)

    def set_coord(self, name, value_rad):
        self.cs.get(name).setValue(self.state, value_rad, False)
        self.model.realizePosition(self.state)

    def length(self, muscle):
        return float(self.muscles.get(muscle).getLength(self.state))

    def moment_arm(self, muscle, coord):
        return float(self.muscles.get(muscle).computeMomentArm(self.state, self.cs.get(coord)))

    def origin(self, body):
        return np.array(vec3(self.bodies.get(body).getPositionInGround(self.state)))

    def frame(self, body):
        t = self.bodies.get(body).getTransformInGround(self.state)
        return {"origin_m": vec3(t.p()), "rotation": rot3(t.R())}

    def active_path(self, muscle):
        path = self.muscles.get(muscle).getGeometryPath().getCurrentPath(self.state)
        pts = []
        for i in range(path.getSize()):
            p = path.get(i)
            pts.append({
                "name": p.getName(),
                "kind": p.getConcreteClassName(),
                "body": p.getParentFrame().getName(),
                "ground_m": vec3(p.getLocationInGround(self.state)),
            })
        return pts


def measure(rig):
    rig.zero()
    o = {b: rig.origin(b) for b in ("femur_r", "femur_l", "tibia_r", "tibia_l", "talus_r", "talus_l")}
    d = lambda a, b: float(np.linalg.norm(o[a] - o[b]))
    return {
        "hip_to_hip_m": d("femur_r", "femur_l"),
        "femur_m": d("femur_r", "tibia_r"),
        "leg_m": d("tibia_r", "talus_r"),
        "femur_r_m": d("femur_r", "tibia_r"),
        "femur_l_m": d("femur_l", "tibia_l"),
        "leg_r_m": d("tibia_r", "talus_r"),
        "leg_l_m": d("tibia_l", "talus_l"),
    }


def side_table(rig, side, postures):
    sfx = SIDES[side]
    lengths, arms = [], []
    for p in postures:
        rig.set_posture(side, p)
        lengths.append([rig.length(e + sfx) for e in ELEMENTS])
        arms.append([[rig.moment_arm(e + sfx, c + sfx) for c in COORDINATES] for e in ELEMENTS])
    return {"length_m": lengths, "moment_arm_m": arms}


def conditional_bounds(rig, side):
    """{coordinate name: [bound +/- 1e-5, ...]} where ConditionalPathPoints switch.

    OpenSim 4.6 ConditionalPathPoint::isActive is
    range_min - 1e-5 <= q <= range_max + 1e-5 (inclusive, 1e-5 tolerance).
    """
    out = {}
    for e in ELEMENTS:
        pps = rig.muscles.get(e + SIDES[side]).getGeometryPath().getPathPointSet()
        for i in range(pps.getSize()):
            c = osim.ConditionalPathPoint.safeDownCast(pps.get(i))
            if c is not None:
                out.setdefault(c.getCoordinate().getName(), []).extend(
                    [c.get_range(0) - 1e-5, c.get_range(1) + 1e-5])
    return out


def self_check(rig, side, postures, table, h=FD_STEP_RAD):
    """max |moment arm - (-dL/dq)|, dL/dq by central differences of getLength.

    A stencil [q-h, q+h] is flagged when it is not smooth in OpenSim's own
    terms: it touches a ConditionalPathPoint switch, or some point of it lies
    outside the coordinate's range (MovingPathPoint::getLocation clamps the
    coordinate to its range, MovingPathPoint::getdPointdQ does not).
    """
    sfx = SIDES[side]
    cond = conditional_bounds(rig, side)
    worst = {"abs_diff_m": -1.0}
    worst_ok = {"abs_diff_m": -1.0}
    per_coord = {c: 0.0 for c in COORDINATES}
    flagged = []
    for pi, p in enumerate(postures):
        for ci, c in enumerate(COORDINATES):
            coord = rig.cs.get(c + sfx)
            lo, hi = coord.getRangeMin(), coord.getRangeMax()
            q0 = math.radians(p[c])
            reasons = []
            if any(not (lo <= q <= hi) for q in (q0 - h, q0, q0 + h)):
                reasons.append("outside coordinate range [%r, %r] rad (MovingPathPoint clamp)" % (lo, hi))
            if any(q0 - h <= b <= q0 + h for b in cond.get(c + sfx, [])):
                reasons.append("ConditionalPathPoint switch inside stencil")
            rig.set_posture(side, p)
            rig.set_coord(c + sfx, q0 + h)
            lp = [rig.length(e + sfx) for e in ELEMENTS]
            rig.set_coord(c + sfx, q0 - h)
            lm = [rig.length(e + sfx) for e in ELEMENTS]
            stencil_max = 0.0
            for ei, e in enumerate(ELEMENTS):
                fd = -(lp[ei] - lm[ei]) / (2.0 * h)
                ma = table["moment_arm_m"][pi][ei][ci]
                diff = abs(ma - fd)
                stencil_max = max(stencil_max, diff)
                rec = {"abs_diff_m": diff, "posture_index": pi, "element": e,
                       "coordinate": c, "moment_arm_m": ma, "minus_dL_dq_m": fd}
                if diff > worst["abs_diff_m"]:
                    worst = rec
                if not reasons:
                    per_coord[c] = max(per_coord[c], diff)
                    if diff > worst_ok["abs_diff_m"]:
                        worst_ok = rec
            if reasons:
                flagged.append({"posture_index": pi, "coordinate": c, "reasons": reasons,
                                "max_abs_diff_m": stencil_max})
    return {
        "side": side, "h_rad": h,
        "posture_indices": list(range(len(postures))),
        "max_abs_diff_m": worst["abs_diff_m"],
        "worst": worst,
        "max_abs_diff_m_unflagged": worst_ok["abs_diff_m"],
        "worst_unflagged": worst_ok,
        "max_abs_diff_m_unflagged_per_coordinate": per_coord,
        "flagged_stencils": flagged,
    }


def sha256(path):
    with open(path, "rb") as f:
        return hashlib.sha256(f.read()).hexdigest()


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    repo = os.path.dirname(here)
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--model", default=os.environ.get(
        "GAIT2392_OSIM", "/work/shared/opensim/gait2392_thelen2003muscle.osim"),
        help="path to gait2392_thelen2003muscle.osim (env GAIT2392_OSIM)")
    ap.add_argument("--out", default=os.path.join(repo, "tests", "fixtures", "opensim_reference.json"))
    args = ap.parse_args()

    osim.Logger.setLevelString("error")  # silence missing .vtp mesh warnings
    postures = postures_deg()

    configs_in = [("unscaled", (BASE_HIP_TO_HIP_M, BASE_FEMUR_M, BASE_LEG_M))]
    for name, (h2h, fem, leg) in SUBJECTS_CM.items():
        configs_in.append((name, (h2h / 100.0, fem / 100.0, leg / 100.0)))

    configs = []
    frames = path_points = None
    checks = []
    for name, (h2h, fem, leg) in configs_in:
        model = load_model(args.model)
        per_body = scale_factors_for(h2h, fem, leg)
        if name != "unscaled":
            scale_with_model_scaler(model, per_body)
        rig = Rig(model)
        cfg = {
            "name": name,
            "segment_lengths_m": {"hip_to_hip_m": h2h, "femur_m": fem, "leg_m": leg},
            "scale_factors": {"pelvis": per_body["pelvis"], "femur": per_body["femur_r"],
                              "tibia": per_body["tibia_r"]},
            "scale_factors_per_body": per_body if name != "unscaled" else {b: 1.0 for b in ALL_BODIES},
            "scaled_with": None if name == "unscaled" else
                "opensim.ModelScaler.processModel (scaling_order manualScale, uniform factors)",
            "measured_m": measure(rig),
            "sides": {},
        }
        for side in SIDES:
            cfg["sides"][side] = side_table(rig, side, postures)
        if name == "unscaled":
            frames = {"config": name, "side": "right",
                      "bodies": ["pelvis"] + [b + "_r" for b in LEG_BODIES],
                      "posture_indices": list(range(N_FRAMES_POSTURES)), "postures": []}
            for p in postures[:N_FRAMES_POSTURES]:
                rig.set_posture("right", p)
                frames["postures"].append({"body": {b: rig.frame(b) for b in frames["bodies"]}})
            path_points = {"config": name, "side": "right",
                           "posture_indices": list(range(N_PATH_POINT_POSTURES)), "postures": []}
            for p in postures[:N_PATH_POINT_POSTURES]:
                rig.set_posture("right", p)
                path_points["postures"].append({e: rig.active_path(e + "_r") for e in ELEMENTS})
        for side in SIDES:
            chk = self_check(rig, side, postures, cfg["sides"][side])
            chk["config"] = name
            checks.append(chk)
        configs.append(cfg)
        m = cfg["measured_m"]
        print(f"{name:10s} factors pelvis={per_body['pelvis']:.6f} femur={per_body['femur_r']:.6f} "
              f"tibia={per_body['tibia_r']:.6f} | measured hip_to_hip={m['hip_to_hip_m']:.6f} "
              f"femur={m['femur_m']:.6f} leg={m['leg_m']:.6f} m", file=sys.stderr)

    doc = {
        "generator": GENERATOR,
        "opensim_version": osim.__version__,
        "model": os.path.basename(args.model),
        "model_sha256": sha256(args.model),
        "units": {"length": "m", "moment_arm": "m", "postures": "deg", "scale_factors": "1"},
        "conventions": {
            "length": "Muscle.getLength(state) after realizePosition",
            "moment_arm": "Muscle.computeMomentArm(state, coordinate), metres",
            "posture": "OpenSim coordinate values in degrees, applied to <coord>_r for side right and "
                       "<coord>_l for side left; every other coordinate (pelvis incl. pelvis_ty, lumbar, "
                       "mtp, other leg) is 0",
            "elements": "OpenSim muscle names without the _r/_l suffix",
            "rotation": "3x3 row-major, body-to-ground (v_ground = R v_body)",
            "measured_m": "at all coordinates 0: hip_to_hip = |femur_r origin - femur_l origin|, femur = "
                          "|femur origin - tibia origin|, leg = |tibia origin - talus origin|",
        },
        "seed": SEED,
        "n_hand_picked_postures": n_hand_picked(),
        "random_ranges_deg": {c: list(v) for c, v in RANDOM_RANGES_DEG.items()},
        "elements": ELEMENTS,
        "coordinates": COORDINATES,
        "postures_deg": postures,
        "configs": configs,
        "frames": frames,
        "path_points": path_points,
        "self_check": checks,
    }
    os.makedirs(os.path.dirname(args.out), exist_ok=True)
    with open(args.out, "w") as f:
        json.dump(doc, f, separators=(",", ":"), allow_nan=False)
        f.write("\n")
    for chk in checks:
        w, wo = chk["worst"], chk["worst_unflagged"]
        print(f"self-check {chk['config']:10s} {chk['side']:5s} ({len(postures)} postures, h={FD_STEP_RAD:g} rad): "
              f"max |MA - (-dL/dq)| = {chk['max_abs_diff_m']:.3e} m "
              f"(worst {w['element']}/{w['coordinate']} @ posture {w['posture_index']}); "
              f"unflagged stencils: {chk['max_abs_diff_m_unflagged']:.3e} m "
              f"({wo['element']}/{wo['coordinate']} @ {wo['posture_index']}); "
              f"flagged: {[(f['posture_index'], f['coordinate']) for f in chk['flagged_stencils']]}",
              file=sys.stderr)
    print(f"wrote {args.out} ({os.path.getsize(args.out) / 1e6:.2f} MB)", file=sys.stderr)


if __name__ == "__main__":
    main()
