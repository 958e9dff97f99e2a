#!/usr/bin/env bash
# Load test of the legforce service on 127.0.0.1 only, bounded in count and time.
#
#   tools/loadtest.sh [REQUESTS] [CONCURRENCY] [MAX_SECONDS]    (defaults 2000 4 60)
#
# Builds the release binary, starts `legforce serve` on a fresh database in a temp
# directory, creates a read token, and drives POST /v1/predictions (the study's mean
# subject request) and GET /healthz. Uses `oha` when it is on PATH (cargo install oha),
# else the bundled generator (examples/loadgen.rs). Stops the server it started.
# Then the store-bound requests: GET /v1/subjects (token check and one page) and
# POST /v1/subjects (a committed write each).
#
# LOADTEST_DB=postgres://... runs the same on a PostgreSQL database instead of the
# temporary SQLite file (a scratch database: the write phase adds REQUESTS subjects).
set -euo pipefail
cd "$(dirname "$0")/.."
N=${1:-2000}; C=${2:-4}; T=${3:-60}
PORT=${LOADTEST_PORT:-18181}
ADDR=127.0.0.1:$PORT
WORK=$(mktemp -d /tmp/legforce-load.XXXXXX)
cargo build --release --quiet --bin legforce --example loadgen
BIN=target/release/legforce
DB=${LOADTEST_DB:-$WORK/load.db}
TOKEN=$($BIN token create --scope read --db "$DB")
WTOKEN=$($BIN token create --scope write --db "$DB")
$BIN serve --addr "$ADDR" --db "$DB" --seed-subjects >"$WORK/serve.out" 2>"$WORK/serve.log" &
PID=$!
trap 'kill -TERM $PID 2>/dev/null || true; wait $PID 2>/dev/null || true' EXIT
for _ in $(seq 50); do grep -q listening "$WORK/serve.out" 2>/dev/null && break; sleep 0.1; done
cat >"$WORK/predict.json" <<'JSON'
{"subject":{"mass_kg":74.4,"stature_cm":178.4,"hip_to_hip_cm":16.7,"femur_cm":42.8,"leg_cm":41.2},
 "strength":{"groups":{"knee_flexors":0.6225,"knee_extensors":0.561,"hip_abductors":0.554,"hip_adductors":0.593}},
 "task":"one_foot_braking","posture":{"convention":"seed","hip_flexion":121.5,"hip_abduction":94.6,"knee":144.3,"ankle":88.7},
 "pedal":{"force_x_N":603.1,"force_y_N":347.6,"torque_z_Nm":33.6},"criterion":"minmax"}
JSON
echo "== GET /healthz every 10 ms on 1 connection for as long as the predictions run, results after"
target/release/examples/loadgen --url "http://$ADDR/healthz" --requests 1000000 --concurrency 1 --max-seconds "$T" \
    --interval-ms 10 --stop-file "$WORK/predictions.done" >"$WORK/health_under_load.txt" 2>&1 &
HPID=$!
echo "== POST /v1/predictions ($N requests, concurrency $C, at most ${T}s)"
if command -v oha >/dev/null; then
  oha --no-tui -n "$N" -c "$C" -z "${T}s" -m POST -H "Authorization: Bearer $TOKEN" -T application/json \
      -D "$WORK/predict.json" "http://$ADDR/v1/predictions"
else
  target/release/examples/loadgen --url "http://$ADDR/v1/predictions" --token "$TOKEN" --body "$WORK/predict.json" \
      --requests "$N" --concurrency "$C" --max-seconds "$T"
fi
touch "$WORK/predictions.done"
wait $HPID || true
echo "== GET /healthz under that load (the whole window)"
cat "$WORK/health_under_load.txt"
echo "== GET /healthz alone ($N requests)"
target/release/examples/loadgen --url "http://$ADDR/healthz" --requests "$N" --concurrency "$C" --max-seconds "$T"
echo "== solve times from /metrics"
curl -s -H "Authorization: Bearer $TOKEN" "http://$ADDR/metrics" | grep -E '^legforce_solve_seconds_(sum|count)' || true
echo "== GET /v1/subjects?limit=12 ($N requests, concurrency $C): store-bound reads"
target/release/examples/loadgen --url "http://$ADDR/v1/subjects?limit=12" --token "$TOKEN" --requests "$N" --concurrency "$C" --max-seconds "$T"
echo '{"name":"load","anthropometry":{"mass_kg":74.4,"stature_cm":178.4,"hip_to_hip_cm":16.7,"femur_cm":42.8,"leg_cm":41.2}}' >"$WORK/subject.json"
echo "== POST /v1/subjects ($N requests, concurrency $C): store-bound committed writes"
target/release/examples/loadgen --url "http://$ADDR/v1/subjects" --token "$WTOKEN" --body "$WORK/subject.json" --requests "$N" --concurrency "$C" --max-seconds "$T"
