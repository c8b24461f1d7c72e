#!/usr/bin/env bash
# Installs what is missing, builds everything with warnings as errors, and runs every test with CTest;
# then builds the fuzz targets (clang-19, build-fuzz/) and fuzzes each briefly from its committed
# corpus, under CTest too (tools/fuzz.sh --brief; HANDDRIVE_FUZZ_SECONDS per target, default 5).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/tools/setup.sh"
"$root/tools/build.sh" -DHANDDRIVE_WERROR=ON -DHANDDRIVE_BUILD_TESTS=ON
cd "$root/build"
ctest --output-on-failure --parallel "$(nproc)" "$@"
"$root/tools/fuzz.sh" --brief "${HANDDRIVE_FUZZ_SECONDS:-5}"
