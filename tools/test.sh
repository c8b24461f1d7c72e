#!/usr/bin/env bash
# Installs what is missing, builds everything with warnings as errors, and runs every test with CTest.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/tools/setup.sh"
"$root/tools/build.sh" -DHANDDRIVE_WERROR=ON -DHANDDRIVE_BUILD_TESTS=ON
cd "$root/build"
ctest --output-on-failure --parallel "$(nproc)" "$@"
