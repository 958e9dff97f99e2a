#!/usr/bin/env bash
# Checks openapi.yaml the way a client author would use it (issue 10):
#   1. openapi-typescript generates the TypeScript types; fails when a schema, or a request or
#      response body, comes out as Record<string, never> (an object a client can put nothing in);
#   2. tsc --noEmit --strict type-checks requests.ts (the README's prediction request, a generic
#      load case, and two requests that must be refused) and README.md's own curl example
#      against the generated types;
#   3. redocly lint with the recommended rules; fails on any error, prints the warnings.
# Usage, from the repo root: tools/openapi_clients/check.sh [path/to/openapi.yaml]
# (default openapi.yaml). Exits 0 without checking where npm is missing. The first run (or
# one after package-lock.json changed) runs `npm ci` into tools/openapi_clients/node_modules.
set -uo pipefail

if ! command -v npm >/dev/null 2>&1; then
  echo "openapi client check skipped: npm not found"
  exit 0
fi

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=$(cd "$here/../.." && pwd)
spec=${1:-openapi.yaml}
start=$SECONDS
if [ ! -f "$spec" ]; then
  echo "openapi client check: no such file: $spec" >&2
  exit 2
fi
spec_abs=$(cd "$(dirname "$spec")" && pwd)/$(basename "$spec")

# The pinned tools, installed once per package-lock.json.
stamp=$here/node_modules/.legforce-package-lock.json
if ! cmp -s "$here/package-lock.json" "$stamp"; then
  echo "== npm ci (tools/openapi_clients)"
  if ! (cd "$here" && npm ci --no-audit --no-fund --loglevel=error); then
    echo "openapi client check: FAILED: npm ci in tools/openapi_clients did not succeed"
    exit 1
  fi
  cp "$here/package-lock.json" "$stamp"
fi
bin=$here/node_modules/.bin
export REDOCLY_TELEMETRY=off REDOCLY_SUPPRESS_UPDATE_NOTICE=true NO_UPDATE_NOTIFIER=1

work=$(mktemp -d "${TMPDIR:-/tmp}/openapi-clients.XXXXXX")
failed=()
last() { tail -n 1 "$1"; }
field() { sed -n "s/.*\b$1=\([0-9]*\).*/\1/p" <<<"$2"; }

# 1. openapi-typescript ------------------------------------------------------------------
echo "== openapi-typescript $("$bin/openapi-typescript" --version 2>/dev/null | tr -d v): $spec"
types_summary="types not generated"
if "$bin/openapi-typescript" "$spec_abs" -o "$work/schema.d.ts" >"$work/ots.log" 2>&1; then
  node "$here/check.mjs" empty-types "$work/schema.d.ts" >"$work/empty.log"
  rc=$?
  sed '$d' "$work/empty.log"
  counts=$(last "$work/empty.log")
  schemas=$(field schemas "$counts") bodies=$(field bodies "$counts") empty=$(field empty "$counts") affected=$(field bodies_affected "$counts")
  types_summary="$schemas schemas + $bodies bodies, $empty Record<string, never>"
  if [ "$rc" -ne 0 ]; then
    [ "${affected:-0}" -gt 0 ] && types_summary+=" ($affected bodies reach one)"
    failed+=("openapi-typescript")
  fi
  echo "   $types_summary"
else
  cat "$work/ots.log"
  failed+=("openapi-typescript")
fi

# 2. tsc --strict --------------------------------------------------------------------------
tsc_summary="not run"
if [ -f "$work/schema.d.ts" ]; then
  echo "== tsc $("$bin/tsc" --version | sed 's/Version //') --noEmit --strict: requests.ts"
  cp "$here/requests.ts" "$work/requests.ts"
  files=(requests.ts)
  refused=$(grep -c '^// @ts-expect-error' "$here/requests.ts")
  accepted=$(( $(grep -c '^export const [A-Za-z]*: ' "$here/requests.ts") - refused ))
  node "$here/check.mjs" readme "$root/README.md" "$work/readme_live.ts" >"$work/readme.log"
  case $? in
    0) files+=(readme_live.ts); accepted=$((accepted + 1)); echo "   and README.md's curl example (readme_live.ts)" ;;
    3) cat "$work/readme.log"; echo "   (only the copy in requests.ts is checked)" ;;
    *) cat "$work/readme.log"; failed+=("README request") ;;
  esac
  if (cd "$work" && "$bin/tsc" --noEmit --strict --target es2022 --module esnext --moduleResolution bundler "${files[@]}") >"$work/tsc.log" 2>&1; then
    tsc_summary="$accepted requests accepted, $refused refused as expected"
  else
    sed 's/^/   /' "$work/tsc.log"
    tsc_summary="$(grep -c 'error TS' "$work/tsc.log") type errors"
    failed+=("tsc")
  fi
  echo "   $tsc_summary"
fi

# 3. redocly lint (recommended) ---------------------------------------------------------
echo "== redocly lint $("$bin/redocly" --version 2>/dev/null | head -n 1) (recommended rules): $spec"
"$bin/redocly" lint --config "$here/redocly.yaml" --format=json "$spec_abs" >"$work/redocly.json" 2>"$work/redocly.err"
if node "$here/check.mjs" redocly "$work/redocly.json" >"$work/redocly.log" 2>&1; then :; else
  grep -q '^errors=' "$work/redocly.log" || { grep -v '[║╔╚]' "$work/redocly.err"; cat "$work/redocly.log"; }
  failed+=("redocly")
fi
sed '$d' "$work/redocly.log"
counts=$(last "$work/redocly.log")
redocly_summary="$(field errors "$counts") errors, $(field warnings "$counts") warnings"
echo "   $redocly_summary"

# Summary ---------------------------------------------------------------------------------
secs=$((SECONDS - start))
if [ ${#failed[@]} -eq 0 ]; then
  rm -rf "$work"
  echo "openapi client check: OK ($spec): $types_summary; tsc --strict: $tsc_summary; redocly: $redocly_summary; ${secs}s"
else
  echo "openapi client check: FAILED (${failed[*]}) ($spec): $types_summary; tsc --strict: $tsc_summary; redocly: $redocly_summary; ${secs}s; files kept in $work"
  exit 1
fi
