#!/usr/bin/env bash
# Throughput and memory of the batch route, on 127.0.0.1 only.
#
#   tools/batch_load.sh [BATCHES] [CONCURRENCY]    (defaults 20 2)
#
# Starts `legforce serve` on a fresh SQLite database, sends BATCHES batches of 1000
# one-foot braking predictions (the study's mean subject, 1000 different postures
# and pedal loads) with CONCURRENCY curl clients, first whole predictions, then with
# "fields": ["max_activation", "muscles.force_N", "muscles.activation"] (the compact
# answer for oracle callers). The server's resident memory (VmRSS) is sampled every
# 20 ms the whole time: idle before, peak during each phase, and 3 s after it.
# Prints predictions per second (1000 x batches / wall time) per phase.
set -euo pipefail
cd "$(dirname "$0")/.."
B=${1:-20}; C=${2:-2}
PORT=${LOADTEST_PORT:-18183}
ADDR=127.0.0.1:$PORT
WORK=$(mktemp -d /tmp/legforce-batch.XXXXXX)
cargo build --release --quiet --bin legforce
BIN=target/release/legforce
TOKEN=$($BIN token create --scope read --db "$WORK/load.db")
$BIN serve --addr "$ADDR" --db "$WORK/load.db" >"$WORK/serve.out" 2>"$WORK/serve.log" &
PID=$!
trap 'kill -TERM $PID 2>/dev/null || true; wait $PID 2>/dev/null || true' EXIT
for _ in $(seq 50); do grep -q listening "$WORK/serve.out" 2>/dev/null && break; sleep 0.1; done
python3 - "$WORK" <<'PY'
import json, random, sys
random.seed(13)
base = {"subject": {"mass_kg": 74.4, "stature_cm": 178.4, "hip_to_hip_cm": 16.7, "femur_cm": 42.8, "leg_cm": 41.2},
        "strength": {"groups": {"knee_flexors": 0.6225, "knee_extensors": 0.561, "hip_abductors": 0.554, "hip_adductors": 0.593}},
        "task": "one_foot_braking", "criterion": "minmax"}
reqs = []
for _ in range(1000):
    r = dict(base)
    r["posture"] = {"convention": "seed", "hip_flexion": random.uniform(110, 130), "hip_abduction": random.uniform(90, 98),
                    "knee": random.uniform(95, 150), "ankle": random.uniform(80, 100)}
    r["pedal"] = {"force_x_N": random.uniform(100, 700), "force_y_N": random.uniform(50, 400), "torque_z_Nm": random.uniform(0, 35)}
    reqs.append(r)
json.dump({"requests": reqs}, open(sys.argv[1] + "/whole.json", "w"))
json.dump({"requests": reqs, "fields": ["max_activation", "muscles.force_N", "muscles.activation"]}, open(sys.argv[1] + "/fields.json", "w"))
PY
# One sampling process that reads /proc itself: a shell loop forking date/awk/sleep every
# 20 ms cost ~0.2 of a core, taken from the server it measures.
python3 - "$PID" >"$WORK/rss.txt" 2>/dev/null <<'PY' &
import sys, time
pid = sys.argv[1]
try:
    while True:
        with open(f"/proc/{pid}/status") as f:
            kb = next(l.split()[1] for l in f if l.startswith("VmRSS"))
        print(f"{time.time():.6f} {kb}", flush=True)
        time.sleep(0.02)
except (FileNotFoundError, ProcessLookupError, StopIteration):
    pass
PY
SAMPLER=$!
sleep 1
# The server's CPU time so far (user + system), seconds.
cpu() { awk -v hz="$(getconf CLK_TCK)" '{print ($14 + $15) / hz}' /proc/$PID/stat; }
phase() { # name file
  local t0 t1 c0 c1
  echo "$1 start $(date +%s.%N)" >>"$WORK/phases.txt"
  c0=$(cpu)
  t0=$(date +%s.%N)
  for c in $(seq "$C"); do
    ( for _ in $(seq $(( (B + C - c) / C ))); do
        curl -s -o "$WORK/$1.$c.out" -w '%{http_code}\n' -H "Authorization: Bearer $TOKEN" -H 'Content-Type: application/json' \
             --data-binary "@$WORK/$2" "http://$ADDR/v1/predictions:batch"
      done ) >"$WORK/$1.$c.codes" &
  done
  wait $(jobs -p | grep -v "^$SAMPLER$" | grep -v "^$PID$") 2>/dev/null || true
  t1=$(date +%s.%N)
  c1=$(cpu)
  echo "$1 end $t1" >>"$WORK/phases.txt"
  python3 -c "import sys; c=float(sys.argv[2])-float(sys.argv[1]); w=float(sys.argv[4])-float(sys.argv[3]); print(f'$1: server CPU {c:.2f} s over {w:.2f} s wall = {c/w:.2f} cores, {c/int(sys.argv[5])*1000:.3f} ms per prediction')" "$c0" "$c1" "$t0" "$t1" "$((B * 1000))"
  python3 -c "import sys; print(f'{sys.argv[1]}: {int(sys.argv[2])*1000} predictions in {float(sys.argv[4])-float(sys.argv[3]):.2f} s = {int(sys.argv[2])*1000/(float(sys.argv[4])-float(sys.argv[3])):.0f} predictions/s; status', sys.argv[5])" \
      "$1" "$B" "$t0" "$t1" "$(cat "$WORK/$1".*.codes | sort | uniq -c | tr -s ' ' | tr '\n' ';')"
  sleep 3
}
phase whole whole.json
phase fields fields.json
kill $SAMPLER 2>/dev/null || true
python3 - "$WORK" <<'PY'
import sys
w = sys.argv[1]
rss = [tuple(map(float, l.split())) for l in open(w + "/rss.txt") if len(l.split()) == 2]
ph = {}
for l in open(w + "/phases.txt"):
    name, what, t = l.split(); ph.setdefault(name, {})[what] = float(t)
idle = [m for t, m in rss if t < ph["whole"]["start"]]
print(f"idle RSS before: {max(idle)/1024:.1f} MB")
for name, p in ph.items():
    during = [m for t, m in rss if p["start"] <= t <= p["end"]]
    after = [m for t, m in rss if p["end"] + 2.5 <= t <= p["end"] + 3.0]
    print(f"{name}: peak RSS {max(during)/1024:.1f} MB, 3 s after {after[-1]/1024 if after else float('nan'):.1f} MB")
PY
head -c 300 "$WORK/fields.1.out"; echo
