#!/usr/bin/env bash
# The Python client in clients/python, generated from openapi.yaml by openapi-python-client
# (PyPI; pinned below with the formatter it runs and the client's own dependencies).
#   tools/python_client.sh            regenerate clients/python (clients/python/tests is kept)
#   tools/python_client.sh --check    regenerate into a temporary directory and fail when it
#                                     differs from the committed client (openapi.yaml changed
#                                     without the client)
# Both leave a virtual environment with the client's dependencies at $LEGFORCE_PYCLIENT_VENV
# (default /tmp/legforce-pyclient-venv): tests/python_client.rs runs the README flow through
# the client with its python (LEGFORCE_PYTHON=$LEGFORCE_PYCLIENT_VENV/bin/python).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
venv=${LEGFORCE_PYCLIENT_VENV:-/tmp/legforce-pyclient-venv}
pins=(openapi-python-client==0.29.1 ruff==0.17.7 httpx==0.28.1 attrs==26.1.0)
mode=${1:-generate}

if ! command -v python3 >/dev/null 2>&1; then
  echo "python client: skipped: python3 not found" >&2
  exit 3
fi
stamp=$venv/.legforce-pins
if [ ! -x "$venv/bin/python" ] || [ "$(cat "$stamp" 2>/dev/null)" != "${pins[*]}" ]; then
  echo "== python client: venv $venv (${pins[*]})"
  python3 -m venv "$venv"
  "$venv/bin/pip" install --quiet --disable-pip-version-check "${pins[@]}"
  echo "${pins[*]}" > "$stamp"
fi

out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
# ruff (the generator's formatting hook) from the venv; run from a neutral directory so that
# no project configuration changes the output.
(cd "$out" && PATH="$venv/bin:$PATH" "$venv/bin/openapi-python-client" generate \
  --path "$root/openapi.yaml" --output-path "$out/client" --meta setup >/dev/null)
rm -rf "$out/client/.ruff_cache"

case "$mode" in
  generate)
    find "$root/clients/python" -mindepth 1 -maxdepth 1 ! -name tests -exec rm -rf {} +
    cp -r "$out/client/." "$root/clients/python/"
    echo "python client: regenerated clients/python from openapi.yaml"
    ;;
  --check)
    if ! diff -r -q --exclude tests --exclude __pycache__ "$out/client" "$root/clients/python"; then
      echo "python client: FAILED: clients/python is not what openapi.yaml generates; run tools/python_client.sh and commit" >&2
      exit 1
    fi
    echo "python client: clients/python matches openapi.yaml"
    ;;
  *)
    echo "usage: tools/python_client.sh [--check]" >&2
    exit 2
    ;;
esac
