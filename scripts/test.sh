#!/usr/bin/env bash
# Every test: linters, type checks, unit tests of every package, workspace tests.
set -uo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
venv="$root/.venv"
status=0
step() { printf '\n== %s\n' "$1"; }

step "ruff"
"$venv/bin/ruff" check src test bench scripts || status=1

step "mypy (the ROS-free cores)"
"$venv/bin/mypy" --config-file pyproject.toml || status=1

step "pytest (packages and workspace)"
"$venv/bin/python" -m pytest src/*/test test bench/test_*.py "$@"
code=$?
if [ $code -eq 5 ]; then echo "pytest collected no tests" >&2; status=1; elif [ $code -ne 0 ]; then status=1; fi
exit $status
