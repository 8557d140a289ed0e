#!/usr/bin/env bash
# Installs wtcheck's build and test dependencies from Debian packages, and the three.js
# peer's npm packages from its lockfile (peers/threejs).
# Idempotent: when every package is already present it installs nothing.
# Must run as root (or through sudo) on Debian 12.
#   setup.sh             everything the build and the tests need (CI, scripts/run-tests.sh)
#   setup.sh --campaign  only what the `wtcheck` binary needs to build (scripts/run-campaign.sh);
#                        the adapters whose libraries are missing are left out of that build
#                        until a full set-up, after which the next build configures them in
#   setup.sh --fuzz      everything, plus the fuzzers' compilers (docs/fuzzing.md)
set -euo pipefail

campaign_only=false
if [ "${1:-}" = "--campaign" ]; then campaign_only=true; fi
# What the `wtcheck` binary cannot be built without.
packages=(
  build-essential cmake ninja-build pkg-config
  libcgal-dev libboost-dev libgmp-dev libmpfr-dev libbenchmark-dev
  libcli11-dev nlohmann-json3-dev libfmt-dev libtbb-dev libembree-dev
)
# The tests, Gappa, the adapters' libraries and the HTML report's render test.
if [ "$campaign_only" = false ]; then
  packages+=(libgtest-dev libgmock-dev gappa libbullet-dev libopenscenegraph-dev chromium)
fi
# Opt-in, not in CI's set-up: `setup.sh --fuzz` adds clang with libFuzzer and the
# sanitizer runtimes, and AFL++, for the fuzz targets (tests/fuzz/, docs/fuzzing.md).
if [ "${1:-}" = "--fuzz" ]; then
  packages+=(clang libclang-rt-14-dev afl++)
fi

# Node.js and npm for the three.js peer (peers/threejs): Debian's, unless the machine has them.
if [ "$campaign_only" = false ]; then
  if ! command -v node >/dev/null 2>&1; then packages+=(nodejs); fi
  if ! command -v npm >/dev/null 2>&1; then packages+=(npm); fi
fi

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

# The three.js peer's npm packages, pinned by its lockfile (npm ci: exactly the locked
# versions); only when they are missing or the lockfile changed since.
install_threejs() {
  if [ "$campaign_only" = true ]; then return 0; fi
  local dir
  dir="$(cd "$(dirname "$0")/.." && pwd)/peers/threejs"
  if [ -f "$dir/node_modules/.package-lock.json" ] && cmp -s "$dir/package-lock.json" "$dir/node_modules/.wtcheck-lock"; then
    return 0
  fi
  echo "setup: npm ci in $dir" >&2
  (cd "$dir" && npm ci --no-audit --no-fund --loglevel=error && cp package-lock.json node_modules/.wtcheck-lock)
}

if [ ${#missing[@]} -eq 0 ]; then
  install_threejs
  exit 0
fi

echo "setup: installing ${missing[*]}" >&2
as_root=()
if [ "$(id -u)" -ne 0 ]; then
  as_root=(sudo)
fi
export DEBIAN_FRONTEND=noninteractive
"${as_root[@]}" apt-get update -qq
"${as_root[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
install_threejs
