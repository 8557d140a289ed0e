#!/usr/bin/env bash
# Sets up what the `wtcheck` binary needs, builds only it, and runs the default campaign
# (all kernels, all generators, under a minute on two cores). The tests, and the adapters
# whose libraries the campaign does not need, come with scripts/run-tests.sh. Extra
# arguments go to `wtcheck campaign`.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh --campaign
bash scripts/build.sh --campaign
exec build/bin/wtcheck campaign "$@"
