#!/usr/bin/env bash
# Sets up, builds, and runs every test.
#   scripts/test.sh                              the Release build, in build/
#   scripts/test.sh --sanitize address,undefined the same suite under ASan + UBSan, in build-asan/
#   scripts/test.sh --sanitize thread            the same suite under ThreadSanitizer, in build-tsan/
# A sanitizer build leaves out bench/ (nothing there is a test); any sanitizer report fails
# the test that ran into it (docs/hardening.md).
set -euo pipefail
cd "$(dirname "$0")/.."
sanitize=""
if [[ $# -ge 1 ]]; then
  if [[ $# -ne 2 || "$1" != "--sanitize" ]]; then
    echo "usage: scripts/test.sh [--sanitize address,undefined|thread]" >&2
    exit 2
  fi
  sanitize="$2"
fi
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
ctest --test-dir "$dir" --output-on-failure -j1
