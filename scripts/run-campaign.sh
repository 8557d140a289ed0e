#!/usr/bin/env bash
# Sets everything up and runs the default campaign (all kernels, all generators, about a
# minute on two cores). Builds only the `wtcheck` binary (the tests are built by
# scripts/run-tests.sh). Extra arguments go to `wtcheck campaign`.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh wtcheck
exec build/bin/wtcheck campaign "$@"
