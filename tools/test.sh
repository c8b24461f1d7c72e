#!/usr/bin/env bash
# Installs what is missing, builds everything with warnings as errors, and runs every test with CTest
# (all but the long soak runs, which `ctest -L soak` runs on demand).
#
#   tools/test.sh [--sanitize] [CTEST ARGS...]
#
# --sanitize: afterwards builds everything again into build-sanitize/ with AddressSanitizer and
# UndefinedBehaviorSanitizer, and runs every test there too. CI does both (.ci/run).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
sanitize=0
ctest_args=()
for a in "$@"; do
  if [[ "$a" == --sanitize ]]; then sanitize=1; else ctest_args+=("$a"); fi
done

"$root/tools/setup.sh"
"$root/tools/build.sh" -DHANDDRIVE_WERROR=ON -DHANDDRIVE_BUILD_TESTS=ON
(cd "$root/build" && ctest --output-on-failure --parallel "$(nproc)" -LE soak "${ctest_args[@]}")

if ((sanitize)); then
  echo "test: the same tests under AddressSanitizer and UndefinedBehaviorSanitizer (build-sanitize/)"
  start=$SECONDS
  HANDDRIVE_BUILD_DIR="$root/build-sanitize" "$root/tools/build.sh" \
    -DHANDDRIVE_WERROR=ON -DHANDDRIVE_BUILD_TESTS=ON -DHANDDRIVE_SANITIZE=ON
  # Leaks are reported (LeakSanitizer is part of ASan); suppressions name the third-party ones.
  export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:strict_string_checks=1"
  export LSAN_OPTIONS="suppressions=$root/tools/sanitizer-leaks.supp:print_suppressions=0"
  export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
  (cd "$root/build-sanitize" && ctest --output-on-failure --parallel "$(nproc)" -LE soak "${ctest_args[@]}")
  echo "test: sanitizer build and run took $((SECONDS - start)) s"
fi
