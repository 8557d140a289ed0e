#!/usr/bin/env bash
# Configures and builds wtcheck into build/ (binary: build/bin/wtcheck).
#   build.sh             everything, the tests included (scripts/run-tests.sh, CI)
#   build.sh --campaign  only the `wtcheck` binary (scripts/run-campaign.sh); a new build
#                        folder is configured without the tests, an existing one as it is
set -euo pipefail
cd "$(dirname "$0")/.."
generator=()
if [ ! -f build/CMakeCache.txt ] && command -v ninja >/dev/null 2>&1; then generator=(-G Ninja); fi
if [ "${1:-}" = "--campaign" ]; then
  tests=()
  if [ ! -f build/CMakeCache.txt ]; then tests=(-DWTCHECK_BUILD_TESTS=OFF); fi
  cmake -S . -B build "${generator[@]}" -DCMAKE_BUILD_TYPE=Release "${tests[@]}"
  cmake --build build --parallel "$(nproc)" --target wtcheck
else
  cmake -S . -B build "${generator[@]}" -DCMAKE_BUILD_TYPE=Release -DWTCHECK_BUILD_TESTS=ON
  cmake --build build --parallel "$(nproc)"
fi
