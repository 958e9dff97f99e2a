#!/usr/bin/env bash
# Mutation testing of the numerical core with cargo-mutants (docs/mutants.md).
#
# NOT part of .ci/run: a full run is hours on a 2-core machine (docs/mutants.md has the
# measured figures). Run it by hand, a module at a time, within a time budget.
#
# Usage: tools/mutants.sh [MODULE...]
#   MODULE: recruit, geometry, tasks, tuning, emg (default: recruit geometry), or a
#   source file (src/geometry/statics.rs), or files of one module joined by commas
#   (src/recruit/mod.rs,src/recruit/scaling.rs): only those files' mutants, one run.
# Environment:
#   MUTANTS_BUDGET_MIN  wall-clock budget in minutes (default 60). Mutants are run in
#                       order; when the budget is spent the run is stopped and the
#                       report covers the mutants tested so far (cargo-mutants writes
#                       each outcome as it goes).
#   MUTANTS_RE          only mutants whose name matches this regex (cargo mutants --re).
#   MUTANTS_SHARD       k/n: one shard of the mutants (cargo mutants --shard).
#   MUTANTS_OUT         output directory (default mutants.out; git-ignored).
#   CARGO_TARGET_DIR    honoured (cargo-mutants builds in a copy of the tree).
#   MUTANTS_RETRY=1     test again only the mutants an earlier run of the same target
#                       missed or timed out (after new tests), into OUT/TARGET-retry,
#                       with the module's slow tests added (below); the report then
#                       counts the earlier run with the retry's outcomes.
#   MUTANTS_DIFF=REV    only mutants on lines changed since the git revision REV
#                       (cargo mutants --in-diff): the habit for a change, minutes
#                       instead of hours. E.g. MUTANTS_DIFF=origin/main tools/mutants.sh recruit
#   MUTANTS_SKIP_BASELINE=1  do not build and test the unmutated tree first (saves its
#                       build, 1.5 to 2 min; only when its tests are known to pass).
#   MUTANTS_REPORT_ONLY=1  print the report of the runs in MUTANTS_OUT, run nothing.
#
# The report: per module, caught / (caught + missed) as the kill rate, with timeouts and
# unviable mutants counted separately, and the missed mutants listed.
set -euo pipefail
cd "$(dirname "$0")/.."

# Pinned: outcomes.json's layout and the mutation operators change between releases.
MUTANTS_VERSION=27.1.0
if ! cargo mutants --version 2>/dev/null | grep -q "$MUTANTS_VERSION"; then
  echo "installing cargo-mutants $MUTANTS_VERSION (crates.io)"
  cargo install cargo-mutants --version "$MUTANTS_VERSION" --locked
fi

BUDGET_MIN=${MUTANTS_BUDGET_MIN:-60}
OUT=${MUTANTS_OUT:-mutants.out}
[ $# -gt 0 ] || set -- recruit geometry

# The test binaries that exercise each module, chosen for speed (seconds per run at the
# mutants profile; docs/mutants.md). tests/recruit_dual_path.rs (31 s) and
# tests/lexicographic_sweep.rs (69 s) are left out: each would multiply the time per
# mutant several times over; the closed cases and the simplex comparisons cover the same code.
tests_for() {
  case "$1" in
    recruit) echo "recruit_closed_cases recruit_edges recruit_contacts recruit_vs_lp recruit_emg recruit_geometry_vs_lp recruit_fast_paths predict" ;;
    geometry) echo "geometry_vs_opensim statics moment_arm_definition geometry_edges recruit_geometry_vs_lp predict" ;;
    tasks) echo "predict contract_ranges recruit_geometry_vs_lp seat export_fe" ;;
    tuning) echo "tuning emg_to_tuning validation_report --lib" ;;
    emg) echo "--lib emg_synthetic emg_fixture emg_real_signals" ;;
    *) return 1 ;;
  esac
}
# Two tiers: every mutant runs the fast set above; only the survivors (MUTANTS_RETRY=1)
# also run these, which take 10 to 60 s each and would multiply a full run's time.
slow_tests_for() {
  case "$1" in
    recruit) echo "recruit_simplex_path recruit_dual_criteria recruit_dual_path lexicographic_sweep" ;;
    geometry) echo "opensim_legs model_import" ;;
    *) echo "" ;;
  esac
}
# .cargo/mutants.toml's examine_globs name the whole core, and cargo-mutants adds any -f
# to them rather than narrowing them: a module or a file is picked by excluding (-e) every
# other file of the core.
core_files() {
  ls src/recruit/*.rs src/geometry/*.rs src/tasks/*.rs src/tuning/*.rs src/emg/signal.rs src/emg/filter.rs
}
files_for() {
  case "$1" in
    src/*.rs) echo "$1" ;;
    emg) echo "src/emg/signal.rs src/emg/filter.rs" ;;
    *) ls src/"$1"/*.rs ;;
  esac
}
module_of() {
  case "$1" in
    src/emg/*) echo emg ;;
    src/*/*) echo "$1" | cut -d/ -f2 ;;
    *) echo "$1" ;;
  esac
}

report() {
  python3 - "$@" <<'PY'
import json, os, re, sys
from collections import defaultdict
# Later directories override earlier ones mutant by mutant (a retry after new tests).
outcome = {}
for out in sys.argv[1:]:
    path = os.path.join(out, "outcomes.json")
    if not os.path.exists(path):
        continue
    for o in json.load(open(path))["outcomes"]:
        sc = o.get("scenario")
        if not isinstance(sc, dict) or "Mutant" not in sc:
            continue  # the baseline
        m = sc["Mutant"]
        key = {"CaughtMutant": "caught", "MissedMutant": "missed", "Timeout": "timeout", "Unviable": "unviable"}.get(o["summary"], o["summary"])
        outcome[m["name"]] = (m["file"], key)
rows = defaultdict(lambda: defaultdict(int))
missed = defaultdict(list)
for name, (f, key) in outcome.items():
    rows[f][key] += 1
    if key in ("missed", "timeout"):
        missed[f].append(f"{name} ({key})")
def module(f):
    return "emg" if f.startswith("src/emg/") else f.split("/")[1]
def rate(c):
    t = c["caught"] + c["missed"]
    return f"{100.0 * c['caught'] / t:5.1f}%" if t else "   - "
mods = defaultdict(lambda: defaultdict(int))
for f, c in rows.items():
    for k, v in c.items():
        mods[module(f)][k] += v
print(f"{'':34} {'caught':>6} {'missed':>6} {'timeout':>7} {'unviable':>8}  kill rate")
for mod in sorted(mods):
    for f in sorted(x for x in rows if module(x) == mod):
        c = rows[f]
        print(f"  {f:32} {c['caught']:6} {c['missed']:6} {c['timeout']:7} {c['unviable']:8}  {rate(c)}")
    c = mods[mod]
    print(f"{'module ' + mod:34} {c['caught']:6} {c['missed']:6} {c['timeout']:7} {c['unviable']:8}  {rate(c)}")
if missed:
    print("\nmissed or timed out (each needs a test or a reason in docs/mutants.md):")
    for f in sorted(missed):
        for l in missed[f]:
            print("  " + l)
PY
}

if [ "${MUTANTS_REPORT_ONLY:-}" = 1 ]; then
  report $(ls -d "$OUT"/*/mutants.out | grep -v -- "-retry/" | sort) $(ls -d "$OUT"/*-retry/mutants.out 2>/dev/null | sort)
  exit 0
fi

deadline=$(( $(date +%s) + BUDGET_MIN * 60 ))
echo "budget ${BUDGET_MIN} min, until $(date -u -d @"$deadline" +%H:%M) UTC; output in $OUT/"
mkdir -p "$OUT"
outs=()
for target in "$@"; do
  mod=$(module_of "${target%%,*}")
  tests=$(tests_for "$mod") || { echo "unknown module '$target'" >&2; exit 2; }
  if [ -f "${target%%,*}" ]; then keep=$(echo "$target" | tr ',' ' '); else keep=$(files_for "$mod"); fi
  args=()
  for f in $(core_files); do
    case " $(echo $keep) " in *" $f "*) ;; *) args+=(-e "$f") ;; esac
  done
  [ -n "${MUTANTS_RE:-}" ] && args+=(--re "$MUTANTS_RE")
  if [ -n "${MUTANTS_DIFF:-}" ]; then
    git diff "$MUTANTS_DIFF" -- src > "$OUT/in.diff"
    args+=(--in-diff "$OUT/in.diff")
  fi
  if [ "${MUTANTS_RETRY:-}" = 1 ]; then
    tests="$tests $(slow_tests_for "$mod")"
    # The sweeps at a tenth of their CI size (their own knobs): a mutant that breaks a
    # fast path breaks it on most problems, and a full sweep at the mutants profile's
    # opt-level 1 takes minutes per mutant.
    export LEGFORCE_SIMPLEX_SWEEP=${LEGFORCE_SIMPLEX_SWEEP:-1000} LEGFORCE_DUAL_SWEEP=${LEGFORCE_DUAL_SWEEP:-500} LEGFORCE_SWEEP=${LEGFORCE_SWEEP:-2000}
  fi
  for t in $tests; do
    case "$t" in --*) args+=("--cargo-arg=$t") ;; *) args+=("--cargo-arg=--test=$t") ;; esac
  done
  [ -n "${MUTANTS_SHARD:-}" ] && args+=(--shard "$MUTANTS_SHARD")
  [ "${MUTANTS_SKIP_BASELINE:-}" = 1 ] && args+=(--baseline=skip)
  name=$(echo "$target" | tr '/*,' '___')
  if [ "${MUTANTS_RETRY:-}" = 1 ]; then
    earlier="$OUT/$name/mutants.out"
    [ -f "$earlier/missed.txt" ] || { echo "no earlier run in $earlier" >&2; exit 2; }
    outs+=("$earlier")
    cat "$earlier/missed.txt" "$earlier/timeout.txt" > "$OUT/$name.retry-list"
    if [ ! -s "$OUT/$name.retry-list" ]; then echo "$target: nothing missed earlier"; continue; fi
    # One regex per earlier survivor, matched against the full name (file:line:col: what).
    while IFS= read -r m; do
      args+=(--re "^$(python3 -c 'import re, sys; print(re.escape(sys.argv[1]))' "$m")\$")
    done < "$OUT/$name.retry-list"
    name="$name-retry"
  fi
  left=$(( deadline - $(date +%s) ))
  if [ "$left" -le 60 ]; then echo "budget spent before $target"; break; fi
  echo "== $target: $(cargo mutants --list "${args[@]}" 2>/dev/null | wc -l) mutants; tests: $tests"
  # -j 1: one build at a time (a 2-core machine). The test timeout is 3x the baseline's,
  # at least 60 s (.cargo/mutants.toml); the whole run stops at the budget.
  start=$(date +%s)
  set +e
  timeout --signal=INT --kill-after=30 "$left" cargo mutants -j 1 "${args[@]}" --output "$OUT/$name" --no-shuffle
  rc=$?
  set -e
  echo "== $target: exit $rc after $(( ($(date +%s) - start) / 60 )) min"
  outs+=("$OUT/$name/mutants.out")
done
report "${outs[@]}"
