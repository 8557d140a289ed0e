#!/usr/bin/env bash
# Sets everything up, builds, and runs the whole test suite with ctest.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh
exec ctest --test-dir build --output-on-failure --parallel "$(nproc)" --timeout 900
