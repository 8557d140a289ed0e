#!/usr/bin/env bash
# Configures and builds wtcheck and its tests into build/ (binary: build/bin/wtcheck).
set -euo pipefail
cd "$(dirname "$0")/.."
generator=()
if [ ! -f build/CMakeCache.txt ] && command -v ninja >/dev/null 2>&1; then generator=(-G Ninja); fi
cmake -S . -B build "${generator[@]}" -DCMAKE_BUILD_TYPE=Release -DWTCHECK_BUILD_TESTS=ON
cmake --build build --parallel "$(nproc)"
