#!/usr/bin/env python3
"""Extract the study's subjects and reference tables from the dissertation text.

Usage: tools/extract_study_tables.py [DISSERTATION_TXT] [--out DIR]

DISSERTATION_TXT defaults to ../shared/seed/dissertation.txt relative to the
repository root (if that does not exist, the same relative path is tried from
each further parent directory). Output goes to <repo root>/subjects/ unless
--out is given.

Writes subject01.json .. subject12.json, average.json and study_tables.json.
Python 3 standard library only. Numbers are written with exactly the digits the
dissertation prints (the printed token is copied verbatim into the JSON), keys
are sorted, indentation is two spaces, so reruns are byte-identical.
"""

import argparse
import os
import re
import sys
from decimal import Decimal

DOC = "dissertation.txt"

# ---------------------------------------------------------------------------
# Raw-number JSON writer
# ---------------------------------------------------------------------------

NUM_RE = re.compile(r"^-?(0|[1-9][0-9]*)(\.[0-9]+)?$")


class Num:
    """A number kept as the token printed in the dissertation."""

    __slots__ = ("text",)

    def __init__(self, text):
        text = text.strip()
        if not NUM_RE.match(text):
            raise ValueError("not a plain decimal number: %r" % text)
        self.text = text

    def __float__(self):
        return float(self.text)

    def dec(self):
        return Decimal(self.text)

    def __repr__(self):
        return "Num(%s)" % self.text


def json_str(s):
    out = ['"']
    for ch in s:
        if ch == '"':
            out.append('\\"')
        elif ch == "\\":
            out.append("\\\\")
        elif ch == "\n":
            out.append("\\n")
        elif ord(ch) < 0x20:
            out.append("\\u%04x" % ord(ch))
        else:
            out.append(ch)
    out.append('"')
    return "".join(out)


def dump(value, indent=0):
    pad = "  " * indent
    inner = "  " * (indent + 1)
    if isinstance(value, Num):
        return value.text
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        raise TypeError("floats must be written as Num (printed token): %r" % value)
    if isinstance(value, str):
        return json_str(value)
    if value is None:
        return "null"
    if isinstance(value, dict):
        if not value:
            return "{}"
        items = []
        for k in sorted(value):
            items.append(inner + json_str(k) + ": " + dump(value[k], indent + 1))
        return "{\n" + ",\n".join(items) + "\n" + pad + "}"
    if isinstance(value, (list, tuple)):
        if not value:
            return "[]"
        items = [inner + dump(v, indent + 1) for v in value]
        return "[\n" + ",\n".join(items) + "\n" + pad + "]"
    raise TypeError("cannot serialise %r" % (value,))


# ---------------------------------------------------------------------------
# Table access
# ---------------------------------------------------------------------------


class Doc:
    def __init__(self, path):
        with open(path, encoding="utf-8") as f:
            self.lines = f.read().split("\n")

    def caption_index(self, name):
        prefix = "Table %s. " % name
        hits = [i for i, l in enumerate(self.lines) if l.startswith(prefix)]
        if len(hits) != 1:
            sys.exit("table %s: expected exactly one caption, found %d" % (name, len(hits)))
        return hits[0]

    def caption(self, name):
        """Caption text, joined with a continuation line if there is one."""
        i = self.caption_index(name)
        text = self.lines[i].strip()
        nxt = self.lines[i + 1].strip() if i + 1 < len(self.lines) else ""
        if nxt and "\t" not in self.lines[i + 1]:
            text += " " + nxt
        return re.sub(r"\s+", " ", text)

    def rows(self, name):
        """All tab-separated lines of the table body (header lines included)."""
        i = self.caption_index(name) + 1
        out = []
        while i < len(self.lines):
            line = self.lines[i]
            if "\t" in line:
                out.append(line.rstrip("\r").split("\t"))
            elif out and line.strip() == "":
                break
            elif out:
                break
            i += 1
        if not out:
            sys.exit("table %s: no rows found" % name)
        return out

    def keyed(self, name, ncols):
        """Rows whose first cell is a subject number or Mean/sd: key -> cells."""
        res = {}
        for cells in self.rows(name):
            key = cells[0].strip()
            if re.match(r"^([0-9]+|Mean|sd)$", key):
                vals = [c.strip() for c in cells[1:]]
                if len(vals) < ncols:
                    sys.exit("table %s row %s: %d cells, expected %d" % (name, key, len(vals), ncols))
                if any(v for v in vals[ncols:]):
                    sys.exit("table %s row %s: extra cells %r" % (name, key, vals[ncols:]))
                res[key] = vals[:ncols]
        return res


def num(tok, what):
    tok = tok.strip().replace("\u00b0", "")
    try:
        return Num(tok)
    except ValueError:
        sys.exit("%s: cannot parse number %r" % (what, tok))


def pct_fraction(tok, what):
    tok = tok.strip()
    if not tok.endswith("%"):
        sys.exit("%s: expected a percentage, got %r" % (what, tok))
    d = num(tok[:-1], what).dec().scaleb(-2)
    return Num(str(d))


SUBJECTS = ["%d" % i for i in range(1, 13)]
EMG_CHANNELS = ["MG", "LG", "SOL", "TA", "RF", "VL", "VM", "AL", "BFLH", "BFSH", "GMED", "GMAX"]
D_CHANNELS = ["RF", "VL", "VM", "AL", "BFLH", "BFSH", "GMED", "GMAX"]
KNEES = [120, 105, 90]
TASKS = ["one_foot_braking", "two_foot_bracing"]
LEVELS = ["max", "half"]
MVC_TESTS = ["knee_extension", "knee_flexion", "hip_extension", "hip_flexion", "hip_abduction", "hip_adduction"]


def test_name(task, level, knee):
    return "%s_%s_%d" % (task, level, knee)


# Order of the 12 conditions in every subject file (also Appendix C order by knee).
CONDITIONS = [test_name(t, l, k) for t in TASKS for l in LEVELS for k in KNEES]

# ---------------------------------------------------------------------------
# Appendix D trial labels -> test names (fail loudly on anything else)
# ---------------------------------------------------------------------------


def trial_to_test(label):
    raw = label.strip()
    low = re.sub(r"\s+", " ", raw.lower())
    mvc = {t.replace("_", " "): t for t in MVC_TESTS}
    if low in mvc:
        return mvc[low]
    m = re.match(r"^knee (120|105|90) max\.? \((one-foot|braking|two-foot|bracing)\)$", low)
    if m:
        task = "one_foot_braking" if m.group(2) in ("one-foot", "braking") else "two_foot_bracing"
        return test_name(task, "max", int(m.group(1)))
    sys.exit("Appendix D: unknown trial label %r" % raw)


# ---------------------------------------------------------------------------
# Appendix C: caption -> condition
# ---------------------------------------------------------------------------


def appendix_c_condition(doc, name):
    cap = doc.caption(name)
    m = re.search(r"(Sub-Maximum|Maximum) (One-Foot Braking|Two-Foot Bracing) Knee Angle (120|105|90) degree", cap)
    if not m:
        sys.exit("table %s: cannot read condition from caption %r" % (name, cap))
    level = "half" if m.group(1) == "Sub-Maximum" else "max"
    task = "one_foot_braking" if m.group(2) == "One-Foot Braking" else "two_foot_bracing"
    kind = "emg" if "EMG" in cap else "forces"
    return test_name(task, level, int(m.group(3))), kind


def src(*tables):
    return "legforce study dissertation (" + DOC + "), " + ", ".join("Table " + t for t in tables)


# ---------------------------------------------------------------------------
# Extraction
# ---------------------------------------------------------------------------


def extract(doc):
    t31 = doc.keyed("3-1", 6)
    t34 = doc.keyed("3-4", 3)
    t35 = doc.keyed("3-5", 6)
    t36 = doc.keyed("3-6", 6)
    t42 = doc.keyed("4-2", 4)

    # Appendix C
    forces = {}
    emg = {}
    for n in range(1, 25):
        name = "C%d" % n
        cond, kind = appendix_c_condition(doc, name)
        if kind == "forces":
            if cond in forces:
                sys.exit("condition %s appears twice (forces)" % cond)
            forces[cond] = (name, doc.keyed(name, 7))
        else:
            if cond in emg:
                sys.exit("condition %s appears twice (emg)" % cond)
            rows = doc.rows(name)
            header = [c.strip() for c in rows[1][1:]]
            if header != EMG_CHANNELS:
                sys.exit("table %s: unexpected EMG header %r" % (name, header))
            emg[cond] = (name, doc.keyed(name, 12))
    for cond in CONDITIONS:
        if cond not in forces or cond not in emg:
            sys.exit("Appendix C lacks condition %s" % cond)

    # Appendix D
    appd = {}
    for s in SUBJECTS:
        name = "D%s" % s
        cap = doc.caption(name)
        if not cap.endswith("Subject%02d" % int(s)):
            sys.exit("table %s: caption does not name Subject%02d: %r" % (name, int(s), cap))
        rows = doc.rows(name)
        hdr = [c.strip() for c in rows[0]]
        if hdr != ["", "Subject", "Model", "Model/Subject", "Trial"]:
            sys.exit("table %s: unexpected header %r" % (name, hdr))
        per = {}
        for cells in rows[1:]:
            ch = cells[0].strip()
            if ch not in D_CHANNELS or ch in per or len(cells) != 5:
                sys.exit("table %s: bad row %r" % (name, cells))
            per[ch] = {
                "subject": num(cells[1], name),
                "model": num(cells[2], name),
                "ratio": num(cells[3], name),
                "trial": re.sub(r"\s+", " ", cells[4].strip()),
            }
        if sorted(per) != sorted(D_CHANNELS):
            sys.exit("table %s: channels %r" % (name, sorted(per)))
        appd[s] = per

    c_tables = sorted({forces[c][0] for c in CONDITIONS} | {emg[c][0] for c in CONDITIONS},
                      key=lambda t: int(t[1:]))
    c_range = "%s-%s" % (c_tables[0], c_tables[-1])

    subjects = {}
    for s in SUBJECTS:
        sid = "subject%02d" % int(s)
        a = t31[s]
        seg = t34[s]
        mvc = t35[s]
        conds = []
        for cond in CONDITIONS:
            ftab, frows = forces[cond]
            etab, erows = emg[cond]
            f = frows[s]
            e = erows[s]
            task, level, knee = cond.rsplit("_", 2)
            conds.append({
                "test": cond,
                "task": task,
                "level": level,
                "knee_target_deg": int(knee),
                "pedal": {
                    "force_x_N": num(f[0], ftab),
                    "force_y_N": num(f[1], ftab),
                    "torque_z_Nm": num(f[2], ftab),
                },
                "posture": {
                    "convention": "seed",
                    "hip_flexion": num(f[3], ftab),
                    "hip_abduction": num(f[4], ftab),
                    "knee": num(f[5], ftab),
                    "ankle": num(f[6], ftab),
                },
                "emg": {ch: num(e[i], etab) for i, ch in enumerate(EMG_CHANNELS)},
                "source": src(ftab, etab),
            })
        d = appd[s]
        subjects[sid] = {
            "id": sid,
            "source": src("3-1", "3-4", "3-5", "4-2", c_range, "D" + s)
            + " (subject number %s)" % s,
            "anthropometry": {
                "age_yr": num(a[0], "3-1"),
                "stature_cm": num(a[1], "3-1"),
                "mass_kg": num(a[2], "3-1"),
                "knee_height_cm": num(a[3], "3-1"),
                "buttock_knee_length_cm": num(a[4], "3-1"),
                "hip_breadth_cm": num(a[5], "3-1"),
            },
            "segments": {
                "hip_to_hip_cm": num(seg[0], "3-4"),
                "femur_cm": num(seg[1], "3-4"),
                "leg_cm": num(seg[2], "3-4"),
            },
            # Table 3-5 columns: knee flexion, knee extension, hip flexion,
            # hip extension, hip abduction, hip adduction.
            "mvc_forces_N": {
                "knee_flexion": num(mvc[0], "3-5"),
                "knee_extension": num(mvc[1], "3-5"),
                "hip_flexion": num(mvc[2], "3-5"),
                "hip_extension": num(mvc[3], "3-5"),
                "hip_abduction": num(mvc[4], "3-5"),
                "hip_adduction": num(mvc[5], "3-5"),
            },
            "conditions": conds,
            "emg_max": {
                ch: {"trial": d[ch]["trial"], "test": trial_to_test(d[ch]["trial"]), "activation": d[ch]["subject"]}
                for ch in D_CHANNELS
            },
            "study": {
                "strength_factors": {
                    "knee_flexors": num(t42[s][0], "4-2"),
                    "knee_extensors": num(t42[s][1], "4-2"),
                    "hip_abductors": num(t42[s][2], "4-2"),
                    "hip_adductors": num(t42[s][3], "4-2"),
                },
                "appendix_d": d,
            },
        }

    # ----- Table 4-3 -----
    t43 = parse_table_4_3(doc)
    # ----- Table 4-4 -----
    t44 = parse_table_4_4(doc)
    # ----- Table A2 -----
    ta2 = parse_table_a2(doc)

    avg_conds = []
    for task in TASKS:
        for knee in KNEES:
            cond = test_name(task, "max", knee)
            col = t43["columns"][cond]
            avg_conds.append({
                "test": cond,
                "task": task,
                "level": "max",
                "knee_target_deg": knee,
                "pedal": {
                    "force_x_N": col["force_x_N"],
                    "force_y_N": col["force_y_N"],
                    "torque_z_Nm": col["torque_z_Nm"],
                },
                "posture": {
                    "convention": "seed",
                    "hip_flexion": col["hip_extension_angle_deg"],
                    "hip_abduction": col["hip_abduction_angle_deg"],
                    "knee": col["knee_angle_deg"],
                    "ankle": col["ankle_angle_deg"],
                },
                "source": src("4-3"),
            })

    m31 = t31["Mean"]
    m34 = t34["Mean"]
    m35 = t35["Mean"]
    average = {
        "id": "average",
        "source": src("3-1 (Mean row)", "3-4 (Mean row)", "3-5 (Mean row)", "4-3")
        + "; strength factors: means of Table 4-2 as used in Section 4.5",
        "anthropometry": {
            "age_yr": num(m31[0], "3-1"),
            "stature_cm": num(m31[1], "3-1"),
            "mass_kg": num(m31[2], "3-1"),
            "knee_height_cm": num(m31[3], "3-1"),
            "buttock_knee_length_cm": num(m31[4], "3-1"),
            "hip_breadth_cm": num(m31[5], "3-1"),
        },
        "segments": {
            "hip_to_hip_cm": num(m34[0], "3-4"),
            "femur_cm": num(m34[1], "3-4"),
            "leg_cm": num(m34[2], "3-4"),
        },
        "mvc_forces_N": {
            "knee_flexion": num(m35[0], "3-5"),
            "knee_extension": num(m35[1], "3-5"),
            "hip_flexion": num(m35[2], "3-5"),
            "hip_extension": num(m35[3], "3-5"),
            "hip_abduction": num(m35[4], "3-5"),
            "hip_adduction": num(m35[5], "3-5"),
        },
        "conditions": avg_conds,
        "study": {
            # The study applies the mean of Table 4-2 (Section 4.5). These values
            # are not printed in the dissertation; they are the Table 4-2 column
            # means (0.6225, 0.5608.., 0.5541.., 0.5933..) to 3-4 decimals.
            "strength_factors": {
                "knee_flexors": Num("0.6225"),
                "knee_extensors": Num("0.561"),
                "hip_abductors": Num("0.554"),
                "hip_adductors": Num("0.593"),
            },
        },
    }

    def summary(table, rows, keys, units):
        return {
            "source": src(table) + " (Mean and sd rows)",
            "units": units,
            "mean": {k: num(rows["Mean"][i], table) for i, k in enumerate(keys)},
            "sd": {k: num(rows["sd"][i], table) for i, k in enumerate(keys)},
        }

    study = {
        "source": "legforce study dissertation (" + DOC + "): reference tables for validation",
        "table_3_1": summary("3-1", t31, ["age_yr", "stature_cm", "mass_kg", "knee_height_cm",
                                          "buttock_knee_length_cm", "hip_breadth_cm"],
                             "as the field names (yr, cm, kg)"),
        "table_3_4": summary("3-4", t34, ["hip_to_hip_cm", "femur_cm", "leg_cm"], "cm"),
        "table_3_5": summary("3-5", t35, ["knee_flexion", "knee_extension", "hip_flexion",
                                          "hip_extension", "hip_abduction", "hip_adduction"], "N"),
        "table_3_6": {
            "source": src("3-6"),
            "units": "N (peak resultant force on the foot plate)",
            "subjects": {
                "subject%02d" % int(s): {
                    test_name(task, "max", knee): num(t36[s][ti * 3 + ki], "3-6")
                    for ti, task in enumerate(TASKS) for ki, knee in enumerate(KNEES)
                } for s in SUBJECTS
            },
            "mean": {
                test_name(task, "max", knee): num(t36["Mean"][ti * 3 + ki], "3-6")
                for ti, task in enumerate(TASKS) for ki, knee in enumerate(KNEES)
            },
            "sd": {
                test_name(task, "max", knee): num(t36["sd"][ti * 3 + ki], "3-6")
                for ti, task in enumerate(TASKS) for ki, knee in enumerate(KNEES)
            },
        },
        "table_3_7": parse_table_3_7(doc),
        "table_3_8": parse_table_3_8(doc),
        "table_4_1": parse_table_4_1(doc),
        "table_4_2": {
            "source": src("4-2"),
            "units": "ratio of subject muscle strength to the baseline model",
            "subjects": {
                "subject%02d" % int(s): {
                    "knee_flexors": num(t42[s][0], "4-2"),
                    "knee_extensors": num(t42[s][1], "4-2"),
                    "hip_abductors": num(t42[s][2], "4-2"),
                    "hip_adductors": num(t42[s][3], "4-2"),
                } for s in SUBJECTS
            },
        },
        "table_4_3": t43,
        "table_4_4": t44,
        "table_a2": ta2,
    }
    return subjects, average, study


def parse_table_3_7(doc):
    rows = doc.rows("3-7")
    cols = ["knee_flexion", "knee_extension", "hip_flexion", "hip_extension", "hip_abduction", "hip_adduction"]
    sub = [c.strip() for c in rows[1][1:]]
    if sub != ["Flexion", "Extension", "Flexion", "Extension", "Abduction", "Adduction"]:
        sys.exit("table 3-7: unexpected header %r" % sub)
    out = {}
    for cells in rows[2:]:
        ch = cells[0].strip()
        if ch not in EMG_CHANNELS:
            sys.exit("table 3-7: unknown muscle %r" % ch)
        out[ch] = {c: pct_fraction(cells[i + 1], "3-7") for i, c in enumerate(cols)}
    if sorted(out) != sorted(EMG_CHANNELS):
        sys.exit("table 3-7: channels %r" % sorted(out))
    return {
        "source": src("3-7"),
        "units": "fraction of maximum activation (printed as percent, divided by 100)",
        "activation": out,
    }


def parse_table_3_8(doc):
    rows = doc.rows("3-8")
    hdr = [c.strip() for c in rows[0]]
    if hdr != ["", "RF", "", "VL", "", "VM", ""]:
        sys.exit("table 3-8: unexpected header %r" % hdr)
    out = {}
    for cells in rows[2:]:
        m = re.match(r"^Knee (120|105|90)\u00b0?$", cells[0].strip())
        if not m:
            sys.exit("table 3-8: bad row %r" % cells)
        knee = int(m.group(1))
        for ci, ch in enumerate(["RF", "VL", "VM"]):
            for ti, task in enumerate(TASKS):
                out.setdefault(test_name(task, "max", knee), {})[ch] = num(cells[1 + ci * 2 + ti], "3-8")
    return {
        "source": src("3-8"),
        "units": "fraction of maximum activation (mean over subjects)",
        "activation": out,
    }


def parse_table_4_1(doc):
    rows = doc.rows("4-1")
    groups = {"Knee Flexors": "knee_flexors", "Knee Extensors": "knee_extensors",
              "Hip Abductors": "hip_abductors", "Hip Adductors": "hip_adductors"}
    printed = {}
    emg_names = {}
    for cells in rows[1:]:
        g = groups.get(cells[0].strip())
        if g is None:
            sys.exit("table 4-1: unknown group %r" % cells[0])
        printed[g] = cells[1].strip()
        emg_names[g] = sorted(x.strip() for x in cells[2].split(","))
    # Expansion of the printed entries to the model's muscle names. "all X"
    # means all three parts of X.
    expand = {
        "semitendinosus": ["Semitendinosus"], "semimembranosus": ["Semimembranosus"],
        "biceps femoris long head": ["BicepsFemorisCaputLongum"],
        "biceps femoris short head": ["BicepsFemorisCaputBreve"],
        "sartorius": ["Sartorius"], "gracilis": ["Gracilis"], "soleus": ["Soleus"],
        "gastrocnemius": ["Gastrocnemius"], "flexor digitorum longus": ["FlexorDigitorumLongus"],
        "flexor hallucis longus": ["FlexorHallucisLongus"], "tibialis posterior": ["TibialisPosterior"],
        "peroneus brevis": ["PeroneusBrevis"], "vastus lateralis": ["VastusLateralis"],
        "vastus medialis": ["VastusMedialis"], "vastus intermedius": ["VastusIntermedius"],
        "rectus femoris": ["RectusFemoris"], "iliopsoas": ["Iliopsoas"],
        "tibialis anterior": ["TibialisAnterior"], "extensor digitorum longus": ["ExtensorDigitorumLongus"],
        "extensor hallucis longus": ["ExtensorHallucisLongus"],
        "all gluteus minimus": ["GluteusMinimus1", "GluteusMinimus2", "GluteusMinimus3"],
        "all gluteus medius": ["GluteusMedius1", "GluteusMedius2", "GluteusMedius3"],
        "all gluteus maximus": ["GluteusMaximus1", "GluteusMaximus2", "GluteusMaximus3"],
        "tensor fasciae latae": ["TensorFasciaeLatae"], "adductor longus": ["AdductorLongus"],
        "all adductor magnus": ["AdductorMagnus1", "AdductorMagnus2", "AdductorMagnus3"],
    }
    muscle_group = {}
    for g, text in printed.items():
        for entry in text.split(","):
            e = entry.strip()
            if e not in expand:
                sys.exit("table 4-1: unknown muscle entry %r" % e)
            for m in expand[e]:
                if m in muscle_group:
                    sys.exit("table 4-1: %s in two groups" % m)
                muscle_group[m] = g
    return {
        "source": src("4-1"),
        "printed": printed,
        "emg_channels": emg_names,
        "muscle_group": muscle_group,
        "note": "Piriformis is not listed in any group of Table 4-1 (34 of the 35 muscles of Table 4-4 are grouped)",
    }


def parse_table_4_3(doc):
    rows = doc.rows("4-3")
    labels = {
        "Hip extension angle": "hip_extension_angle_deg",
        "Hip abduction angle": "hip_abduction_angle_deg",
        "Knee angle": "knee_angle_deg",
        "Ankle angle": "ankle_angle_deg",
        "X-axis force (N)": "force_x_N",
        "Y-axis force (N)": "force_y_N",
        "Z-axis torque (Nm)": "torque_z_Nm",
    }
    order = [test_name(t, "max", k) for t in TASKS for k in KNEES]
    cols = {c: {} for c in order}
    printed_labels = {}
    for cells in rows[2:]:
        lab = cells[0].strip()
        key = labels.get(lab)
        if key is None:
            sys.exit("table 4-3: unknown row %r" % lab)
        printed_labels[key] = lab
        vals = [c.strip() for c in cells[1:] if c.strip()]
        if len(vals) != 6:
            sys.exit("table 4-3: row %r has %d values" % (lab, len(vals)))
        for c, v in zip(order, vals):
            cols[c][key] = num(v, "4-3")
    return {
        "source": src("4-3"),
        "units": "angles in degrees (seed convention, as Appendix C), forces N, torque Nm",
        "row_labels": printed_labels,
        "columns": cols,
    }


TABLE_4_4_MODEL = {
    "Soleus": "Soleus", "Gastrocnemius": "Gastrocnemius",
    "Flexor Digitorum Longus": "FlexorDigitorumLongus", "Flexor Hallucis Longus": "FlexorHallucisLongus",
    "Tibialis Posterior": "TibialisPosterior", "Peroneus Brevis": "PeroneusBrevis",
    "Tibialis Anterior": "TibialisAnterior", "Extensor Digitorum Longus": "ExtensorDigitorumLongus",
    "Extensor Hallucis Longus": "ExtensorHallucisLongus", "Sartorius": "Sartorius", "Gracilis": "Gracilis",
    "Vastus Lateralis": "VastusLateralis", "Vastus Medialis": "VastusMedialis",
    "Vastus Intermedius": "VastusIntermedius", "Rectus Femoris": "RectusFemoris",
    "Semitendinosus": "Semitendinosus", "Semimembranosus": "Semimembranosus",
    "Biceps Femoris Caput Longum": "BicepsFemorisCaputLongum",
    "Biceps Femoris Caput Breve": "BicepsFemorisCaputBreve", "Iliopsoas": "Iliopsoas",
    "Adductor Longus": "AdductorLongus",
    "Adductor Magnus 1": "AdductorMagnus1", "Adductor Magnus 2": "AdductorMagnus2",
    "Adductor Magnus 3": "AdductorMagnus3",
    "Gluteus Minimus 1": "GluteusMinimus1", "Gluteus Minimus 2": "GluteusMinimus2",
    "Gluteus Minimus 3": "GluteusMinimus3",
    "Gluteus Medius 1": "GluteusMedius1", "Gluteus Medius 2": "GluteusMedius2",
    "Gluteus Medius 3": "GluteusMedius3",
    "Gluteus Maximus 1": "GluteusMaximus1", "Gluteus Maximus 2": "GluteusMaximus2",
    "Gluteus Maximus 3": "GluteusMaximus3",
    "Tensor Fasciae Latae": "TensorFasciaeLatae", "Piriformis": "Piriformis",
}


def parse_table_4_4(doc):
    rows = doc.rows("4-4")
    order = [test_name(t, "max", k) for t in TASKS for k in KNEES]
    muscles = {}
    printed_order = []
    for cells in rows[2:]:
        name = cells[0].strip()
        model = TABLE_4_4_MODEL.get(name)
        if model is None:
            sys.exit("table 4-4: unknown muscle %r" % name)
        vals = [c.strip() for c in cells[1:] if c.strip()]
        if len(vals) != 6:
            sys.exit("table 4-4: row %r has %d values" % (name, len(vals)))
        printed_order.append(name)
        muscles[model] = {
            "table_name": name,
            "forces_N": {c: num(v, "4-4") for c, v in zip(order, vals)},
        }
    if len(muscles) != len(TABLE_4_4_MODEL):
        sys.exit("table 4-4: %d muscles, expected %d" % (len(muscles), len(TABLE_4_4_MODEL)))
    return {
        "source": src("4-4"),
        "units": "N (predicted muscle force, right leg, average-subject model)",
        "split": "35 rows, one per model muscle: adductor magnus and gluteus minimus/medius/maximus "
                 "are split into parts 1-3; gastrocnemius (medial and lateral heads together) and "
                 "iliopsoas (iliacus and psoas together) are single rows",
        "table_order": printed_order,
        "muscles": muscles,
    }

# Table A2's three columns, in printed order, with what their numbers are. The caption calls
# the abscissae strain and strain rate, but the active curve is zero below 0.4 and peaks at
# 1.0 and the passive one starts at 1.0: they are Delp's (1990) normalized lengths (stretch
# l/l0); the velocity column runs from -1 to 1: strain rate over its maximum. The ordinate is
# force over Table A1 strength, as the caption says.
TABLE_A2_COLUMNS = [
    ("active_force_length", "Active Strain vs. Normal Force", "stretch ratio l/l0"),
    ("active_force_velocity", "Active Strain Rate vs. Normal Force", "strain rate / maximum strain rate (lengthening > 0)"),
    ("passive_force_length", "Passive Strain vs. Normal Force", "stretch ratio l/l0"),
]

A2_POINT = re.compile(r"^\(\s*(-?[0-9.]+)\s*,\s*(-?[0-9.]+)\s*\)$")


def parse_table_a2(doc):
    rows = doc.rows("A2")
    header = [c.strip() for c in rows[0]]
    if header[:3] != [c[1] for c in TABLE_A2_COLUMNS]:
        sys.exit("table A2: header %r, expected %r" % (header, [c[1] for c in TABLE_A2_COLUMNS]))
    points = [[] for _ in TABLE_A2_COLUMNS]
    for cells in rows[1:]:
        for j in range(len(TABLE_A2_COLUMNS)):
            cell = cells[j].strip() if j < len(cells) else ""
            if not cell:
                continue
            m = A2_POINT.match(cell)
            if not m:
                sys.exit("table A2 column %d: not a point: %r" % (j + 1, cell))
            points[j].append([num(m.group(1), "A2"), num(m.group(2), "A2")])
    curves = {}
    for (key, printed, abscissa), pts in zip(TABLE_A2_COLUMNS, points):
        curves[key] = {"table_column": printed, "x": abscissa, "y": "force / Table A1 strength", "points": pts}
    return {"source": src("A2"), "after": "Delp (1990)", "curves": curves}


# ---------------------------------------------------------------------------


def repo_root():
    return os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def default_doc():
    rel = os.path.join("..", "shared", "seed", DOC)
    d = repo_root()
    first = os.path.normpath(os.path.join(d, rel))
    while True:
        cand = os.path.normpath(os.path.join(d, rel))
        if os.path.exists(cand):
            return cand
        parent = os.path.dirname(d)
        if parent == d:
            return first
        d = parent


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("dissertation", nargs="?", default=None)
    ap.add_argument("--out", default=os.path.join(repo_root(), "subjects"))
    args = ap.parse_args()
    path = args.dissertation or default_doc()
    if not os.path.exists(path):
        sys.exit("dissertation text not found: %s" % path)
    doc = Doc(path)
    subjects, average, study = extract(doc)
    os.makedirs(args.out, exist_ok=True)
    outputs = {sid + ".json": data for sid, data in subjects.items()}
    outputs["average.json"] = average
    outputs["study_tables.json"] = study
    for fname in sorted(outputs):
        text = dump(outputs[fname]) + "\n"
        with open(os.path.join(args.out, fname), "w", encoding="utf-8", newline="\n") as f:
            f.write(text)
    print("wrote %d files to %s" % (len(outputs), args.out))


if __name__ == "__main__":
    main()
