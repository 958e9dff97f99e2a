#!/usr/bin/env bash
# Property-based API testing of a local legforce server against openapi.yaml with
# schemathesis (pip, in a venv under /tmp). 127.0.0.1 only; bounded examples per operation.
#
#   tools/schemathesis.sh [MAX_EXAMPLES]    (default 50)
#
# Starts `legforce serve` on a fresh database with an admin token and checks that no
# response is a 5xx, and that every response conforms to the documented status codes,
# content types and schemas.
set -euo pipefail
cd "$(dirname "$0")/.."
MAX=${1:-50}; shift || true
PORT=${SCHEMATHESIS_PORT:-18182}
ADDR=127.0.0.1:$PORT
VENV=${SCHEMATHESIS_VENV:-/tmp/legforce-schemathesis-venv}
WORK=$(mktemp -d /tmp/legforce-st.XXXXXX)
[ -x "$VENV/bin/schemathesis" ] || { python3 -m venv "$VENV" && "$VENV/bin/pip" install -q schemathesis; }
cargo build --release --quiet --bin legforce
BIN=target/release/legforce
TOKEN=$($BIN token create --scope admin --db "$WORK/st.db")
$BIN serve --addr "$ADDR" --db "$WORK/st.db" --seed-subjects >"$WORK/serve.out" 2>"$WORK/serve.log" &
PID=$!
trap 'kill -TERM $PID 2>/dev/null || true; wait $PID 2>/dev/null || true' EXIT
for _ in $(seq 50); do grep -q listening "$WORK/serve.out" 2>/dev/null && break; sleep 0.1; done
"$VENV/bin/schemathesis" run openapi.yaml --url "http://$ADDR" \
  -H "Authorization: Bearer $TOKEN" \
  --checks all --max-examples "$MAX" --request-timeout 30 "$@"
