#!/usr/bin/env python3
"""OpenSim 4.6 reads back the storage files legforce writes.

Runs `legforce export --format sto|mot` on tests/fixtures/opensim_io/predictions.json
and `legforce moment-arms --format sto|mot` on tests/fixtures/opensim_io/moment_arms_request.json
into a temporary directory, reads every file with OpenSim's two readers,
`opensim.TimeSeriesTable` (STOFileAdapter) and `opensim.Storage`, checks that the two agree,
and writes what OpenSim read (labels, times, values, inDegrees, the header counts) to
tests/fixtures/opensim_io/read_back.json. tests/opensim_io.rs compares the exporter's output
with that file (1e-6), so `cargo test` needs neither Python nor OpenSim.

Run from the repository root, with the OpenSim venv (tools/README.md):
    /tmp/osimvenv/bin/python tools/opensim_sto_check.py --legforce target/release/legforce
"""

import argparse
import hashlib
import json
import os
import subprocess
import sys
import tempfile

import opensim as osim

FIXTURES = "tests/fixtures/opensim_io"
GENERATOR = "tools/opensim_sto_check.py"


def run(cmd):
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit(f"{' '.join(cmd)}: exit {r.returncode}: {r.stderr.strip()}")
    return json.loads(r.stdout)


def read_table(path):
    t = osim.TimeSeriesTable(path)
    labels = list(t.getColumnLabels())
    times = list(t.getIndependentColumn())
    values = [[t.getRowAtIndex(i)[j] for j in range(t.getNumColumns())] for i in range(t.getNumRows())]
    meta = {k: t.getTableMetaDataAsString(k) for k in t.getTableMetaDataKeys() if k in ("inDegrees", "nRows", "nColumns", "version", "name")}
    return labels, times, values, meta


def read_storage(path):
    s = osim.Storage(path)
    arr = s.getColumnLabels()  # "time" first
    labels = [arr.get(i) for i in range(arr.getSize())]
    times = osim.ArrayDouble()
    s.getTimeColumn(times)
    times = [times.get(i) for i in range(times.getSize())]
    values = []
    for i in range(s.getSize()):
        row = s.getStateVector(i).getData()
        values.append([row.get(j) for j in range(row.getSize())])
    return labels, times, values, bool(s.isInDegrees()), s.getName()


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--legforce", default="target/release/legforce")
    ap.add_argument("--out", default=f"{FIXTURES}/read_back.json")
    args = ap.parse_args()
    osim.Logger.removeFileSink()  # no opensim.log in the working directory
    out = {"generator": GENERATOR, "opensim_version": osim.GetVersionAndDate(), "files": {}}
    with tempfile.TemporaryDirectory() as d:
        for cmd in (
            ["export", "--format", "sto", "--input", f"{FIXTURES}/predictions.json"],
            ["export", "--format", "mot", "--input", f"{FIXTURES}/predictions.json"],
            ["moment-arms", "--format", "sto", "--input", f"{FIXTURES}/moment_arms_request.json", "--name", "arms"],
            ["moment-arms", "--format", "mot", "--input", f"{FIXTURES}/moment_arms_request.json", "--name", "arms"],
        ):
            written = run([args.legforce, *cmd, "--out", d])
            for f in written["files"]:
                path = f["file"]
                name = os.path.basename(path)
                labels, times, values, meta = read_table(path)
                s_labels, s_times, s_values, s_deg, s_name = read_storage(path)
                # The two readers must agree exactly (same file, same parse).
                assert s_labels == ["time", *labels], (name, s_labels[:3], labels[:3])
                assert s_times == times, name
                assert s_values == values, name
                assert s_deg == (meta.get("inDegrees") == "yes"), (name, s_deg, meta)
                with open(path, "rb") as fh:
                    digest = hashlib.sha256(fh.read()).hexdigest()
                out["files"][name] = {
                    "command": " ".join(["legforce", *cmd]),
                    "sha256": digest,
                    "storage_name": s_name,
                    "metadata": meta,
                    "storage_in_degrees": s_deg,
                    "labels": labels,
                    "times": times,
                    "values": values,
                }
                print(f"{name}: {len(times)} rows x {len(labels)} columns, inDegrees={meta.get('inDegrees')}", file=sys.stderr)
    with open(args.out, "w") as fh:
        json.dump(out, fh, indent=1)
        fh.write("\n")


if __name__ == "__main__":
    main()
