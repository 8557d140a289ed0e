#!/usr/bin/env bash
# Configures and builds wtcheck into build/ (binary: build/bin/wtcheck). With no arguments
# it builds everything, the tests included; arguments are the targets to build instead
# (scripts/run-campaign.sh builds only `wtcheck`).
set -euo pipefail
cd "$(dirname "$0")/.."
generator=()
if [ ! -f build/CMakeCache.txt ] && command -v ninja >/dev/null 2>&1; then generator=(-G Ninja); fi
cmake -S . -B build "${generator[@]}" -DCMAKE_BUILD_TYPE=Release -DWTCHECK_BUILD_TESTS=ON
targets=()
for t in "$@"; do targets+=(--target "$t"); done
cmake --build build --parallel "$(nproc)" "${targets[@]}"
