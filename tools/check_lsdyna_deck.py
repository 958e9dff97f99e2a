#!/usr/bin/env python3
"""Read an `export-fe --format lsdyna` deck with an independent LS-DYNA keyword
reader (dynakw, PyPI) and report what an FE analyst would trip over.

    pip install --target /tmp/pydeps dynakw
    PYTHONPATH=/tmp/pydeps python3 tools/check_lsdyna_deck.py DECK.k [--json EXPORT.json]
    PYTHONPATH=/tmp/pydeps python3 tools/check_lsdyna_deck.py --binary target/release/legforce --input REQUEST.json

With --binary, the deck is written by the binary with the flags of issue 14's
done-when line (--units mm-ms-kg-kN --id-offset 5000 --t0 10 --mat-muscle) and
its JSON twin is compared as well.

Checks: *KEYWORD first and *END last; every *DEFINE_CURVE parsed by dynakw (ids,
points, times increasing); every curve referenced by some card (the *MAT_MUSCLE
cards' ALM/SFR/SVS/SVR/SSP, < 0 = a curve id; dynakw 1.7 has no *MAT_MUSCLE
class, so those blocks come back raw and are read here in 10-character fields);
no reference to an undefined curve; with --json, each activation curve's held
value equals activation_table_a1 and its id the JSON's curve_id.
When dynars (PyPI) is importable too, the deck is also read with it: its
reference and duplicate-id rules must give no error, and the ALM (and negative
SVS, SVR, SSP) it reads for each *MAT_MUSCLE must name a defined curve. (dynars
1.1.0 does not count these real fields as curve references, so its "curve defined
but never referenced" warnings are printed, not counted as findings.)
Exit 0 when all hold, 1 on a finding, 2 when dynakw is not installed.
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile

try:
    from dynakw import DynaKeywordReader
except ImportError:
    print("check_lsdyna_deck: dynakw is not installed: pip install --target /tmp/pydeps dynakw; PYTHONPATH=/tmp/pydeps", file=sys.stderr)
    sys.exit(2)

# *MAT_MUSCLE card 2: ALM SFR SVS SVR SSP (LS-DYNA Keyword User's Manual Vol II, *MAT_156).
MAT156_CURVE_FIELDS = ("ALM", "SFR", "SVS", "SVR", "SSP")


def fixed_fields(line, width=10):
    return [line[i:i + width].strip() for i in range(0, len(line), width)]


def data_lines(raw, titled):
    lines = [l for l in raw.split("\n") if l.strip() and not l.startswith("$")]
    return lines[1:] if titled else lines


def check(deck_path, json_path=None):
    findings = []
    with open(deck_path) as f:
        text_lines = [l for l in f.read().splitlines() if l.strip()]
    if not text_lines or text_lines[0].strip().upper() != "*KEYWORD":
        findings.append("first line is not *KEYWORD")
    if not text_lines or text_lines[-1].strip().upper() != "*END":
        findings.append("last line is not *END")

    curves = {}  # id -> (title, [(t, v)])
    refs = {}    # curve id -> [who]
    mats = 0
    kinds = {}
    for kw in DynaKeywordReader(deck_path).keywords():
        name = kw.full_keyword.upper()
        kinds[name] = kinds.get(name, 0) + 1
        cls = type(kw).__name__
        if cls == "DefineCurve":
            c1, c2 = kw.cards["Card 1"], kw.cards.get("Card 2", {})
            lcid = int(str(c1["LCID"][0]))
            pts = list(zip([float(x) for x in c2.get("A1", [])], [float(x) for x in c2.get("O1", [])]))
            if lcid in curves:
                findings.append(f"curve {lcid} defined twice")
            if len(pts) < 2 or any(b[0] <= a[0] for a, b in zip(pts, pts[1:])):
                findings.append(f"curve {lcid}: abscissae not increasing: {pts}")
            curves[lcid] = (getattr(kw, "title", ""), pts)
        elif name.startswith("*MAT_MUSCLE") or name.startswith("*MAT_156"):
            mats += 1
            lines = data_lines(kw.raw_data or "", name.endswith("_TITLE"))
            if len(lines) < 2:
                findings.append(f"{name}: want 2 cards, got {len(lines)}")
                continue
            mid = fixed_fields(lines[0])[0]
            for field, value in zip(MAT156_CURVE_FIELDS, fixed_fields(lines[1])):
                if value and float(value) < 0:
                    refs.setdefault(int(-float(value)), []).append(f"*MAT_156 {mid} {field}")

    unreferenced = sorted(set(curves) - set(refs))
    undefined = sorted(set(refs) - set(curves))
    if mats and unreferenced:
        findings.append(f"{len(unreferenced)} curves defined but never referenced: {unreferenced[:8]}")
    for c in undefined:
        findings.append(f"curve {c} referenced by {refs[c][0]} but not defined")

    if json_path:
        with open(json_path) as f:
            export = json.load(f)
        by_title = {t: (i, p) for i, (t, p) in curves.items()}
        for m in export["muscles"]:
            title = f"{m['name']}_{m['side']}"
            if title not in by_title:
                findings.append(f"{title}: in the JSON, no curve in the deck")
                continue
            lcid, pts = by_title[title]
            if lcid != m["curve_id"]:
                findings.append(f"{title}: curve {lcid}, JSON curve_id {m['curve_id']}")
            if abs(pts[-1][1] - m["activation_table_a1"]) > 1e-8:
                findings.append(f"{title}: held {pts[-1][1]}, JSON activation {m['activation_table_a1']}")

    print(f"check_lsdyna_deck: {deck_path}: keywords {dict(sorted(kinds.items()))}")
    # A second, independent reader when installed: dynars (PyPI, Rust + numpy).
    try:
        import dynars
    except ImportError:
        dynars = None
    if dynars is not None:
        deck = dynars.parse_deck(deck_path)
        report = deck.validate([dynars.Rule.references_resolve(), dynars.Rule.unreferenced_entities(), dynars.Rule.duplicate_ids()])
        errors = [str(f) for f in report.findings if "Error" in str(f)]
        dead_curves = [str(f) for f in report.findings if "Curve" in str(f) and "never referenced" in str(f)]
        print(f"  dynars: {len(deck.curves())} curves, {len(deck.materials())} materials, {len(errors)} errors, "
              f"{len(dead_curves)} 'curve defined but never referenced' warnings")
        for e in errors[:4]:
            findings.append(f"dynars: {e}")
        # dynars reads *MAT_MUSCLE in the same fields; check its ALM against ours.
        for m in deck.materials():
            alm = m.field("alm")
            if alm is None or int(-alm) not in curves:
                findings.append(f"dynars: material {m.id} ALM {alm} names no curve")
            for f in ("svs", "svr", "ssp"):
                x = m.field(f)
                if x is not None and x < 0 and int(-x) not in curves:
                    findings.append(f"dynars: material {m.id} {f.upper()} {x} names no curve")
        masses = deck.table("ELEMENT_MASS_PART") if "*ELEMENT_MASS_PART" in kinds else None
        if masses is not None:
            pids, fin = [int(p) for p in masses["PID"]], [float(m) for m in masses["FINMASS"]]
            print(f"  dynars: *ELEMENT_MASS_PART parts {pids[:6]}, FINMASS {fin[:6]} kg")
            if any(p <= 0 for p in pids) or any(not m > 0 for m in fin):
                findings.append("dynars: *ELEMENT_MASS_PART with a part id or final mass not positive")
        if mats and dead_curves:
            print("  dynars: its reference rule does not follow *MAT_156's ALM/SVS/SVR/SSP < 0 = curve id (real fields);"
                  " the values it reads all name curves above, so these warnings are not findings here")

    ids = sorted(curves)
    times = sorted({round(p[0], 9) for _, pts in curves.values() for p in pts})
    print(f"  curves {len(curves)} (ids {ids[0] if ids else '-'}..{ids[-1] if ids else '-'}), *MAT_MUSCLE cards {mats}, "
          f"curves referenced {len(set(curves) & set(refs))}, unreferenced {len(unreferenced)}, undefined references {len(undefined)}")
    print(f"  curve abscissae {times[:6]}{' ...' if len(times) > 6 else ''}")
    for f in findings:
        print(f"  FINDING: {f}")
    print("  ok" if not findings else f"  {len(findings)} finding(s)")
    return 1 if findings else 0


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("deck", nargs="?", help="an export-fe --format lsdyna file")
    ap.add_argument("--json", help="the same export with --format json, to compare values and ids")
    ap.add_argument("--binary", help="a legforce binary: write the deck with the done-when flags")
    ap.add_argument("--input", help="with --binary: the prediction request or response")
    a = ap.parse_args()
    if a.binary:
        if not a.input:
            ap.error("--binary needs --input")
        flags = ["--units", "mm-ms-kg-kN", "--id-offset", "5000", "--t0", "10", "--mat-muscle"]
        d = tempfile.mkdtemp()
        deck, js = os.path.join(d, "muscles.k"), os.path.join(d, "muscles.json")
        for fmt, path in (("lsdyna", deck), ("json", js)):
            with open(path, "w") as out:
                subprocess.run([a.binary, "export-fe", "--input", a.input, "--format", fmt, *flags], stdout=out, check=True)
        print("check_lsdyna_deck: legforce export-fe " + " ".join(flags))
        return check(deck, js)
    if not a.deck:
        ap.error("give a deck file or --binary")
    return check(a.deck, a.json)


if __name__ == "__main__":
    sys.exit(main())
