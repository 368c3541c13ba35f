#!/usr/bin/env bash
# Sets up, builds, and runs every test.
#   scripts/test.sh                              the Release build, in build/
#   scripts/test.sh --sanitize address,undefined the same suite under ASan + UBSan, in build-asan/
#   scripts/test.sh --sanitize thread            the same suite under ThreadSanitizer, in build-tsan/
#   --exclude REGEX                              leaves out the tests whose names match
# A sanitizer build leaves out bench/ (nothing there is a test); any sanitizer report fails
# the test that ran into it (docs/hardening.md).
set -euo pipefail
cd "$(dirname "$0")/.."
sanitize=""
exclude=""
usage="usage: scripts/test.sh [--sanitize address,undefined|thread] [--exclude REGEX]"
while [[ $# -gt 0 ]]; do
  case "$1" in
    --sanitize) [[ $# -ge 2 ]] || { echo "$usage" >&2; exit 2; }; sanitize="$2"; shift 2 ;;
    --exclude) [[ $# -ge 2 ]] || { echo "$usage" >&2; exit 2; }; exclude="$2"; shift 2 ;;
    *) echo "$usage" >&2; exit 2 ;;
  esac
done
./scripts/setup.sh
case "$sanitize" in
  "")
    cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
    dir=build ;;
  address,undefined)
    cmake -S . -B build-asan -DMJRESCUE_SANITIZE=address,undefined -DMJRESCUE_BUILD_BENCH=OFF >/dev/null
    dir=build-asan ;;
  thread)
    cmake -S . -B build-tsan -DMJRESCUE_SANITIZE=thread -DMJRESCUE_BUILD_BENCH=OFF >/dev/null
    dir=build-tsan ;;
  *)
    echo "scripts/test.sh: --sanitize '$sanitize' is not address,undefined or thread" >&2
    exit 2 ;;
esac
cmake --build "$dir" -j"$(nproc)"
ctest --test-dir "$dir" --output-on-failure -j1 ${exclude:+-E "$exclude"}
