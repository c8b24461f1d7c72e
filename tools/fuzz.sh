#!/usr/bin/env bash
# Builds and runs the libFuzzer targets of tests/fuzz (clang++-19, ASan + UBSan) in build-fuzz/.
#
#   tools/fuzz.sh                   build every target
#   tools/fuzz.sh --brief [SECONDS] build, then fuzz each target SECONDS (default 5) from its corpus
#                                   under CTest; fails on any crash (tools/test.sh runs this)
#   tools/fuzz.sh TARGET SECONDS    build, then fuzz one target (e.g. drive_script) for longer; new
#                                   inputs go to build-fuzz/corpus/TARGET/, crashes to build-fuzz/crashes/TARGET/
#   tools/fuzz.sh --list            the targets
# Extra libFuzzer options for a long run: FUZZ_ARGS="-jobs=2 -workers=2" tools/fuzz.sh gltf 600
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$root/build-fuzz"
cxx="${HANDDRIVE_FUZZ_CXX:-clang++-19}"
command -v "$cxx" >/dev/null || { echo "fuzz.sh: $cxx not found (tools/setup.sh installs clang-19 and libclang-rt-19-dev)" >&2; exit 1; }
targets() { sed -n 's/^handdrive_add_fuzz_target(\([a-z0-9_]*\).*/\1/p' "$root/tests/fuzz/CMakeLists.txt"; }

if [[ "${1:-}" == "--list" ]]; then targets; exit 0; fi
seconds=5
[[ "${1:-}" == "--brief" && -n "${2:-}" ]] && seconds="$2"
[[ -n "${1:-}" && "${1:-}" != "--brief" ]] && seconds="${2:?usage: tools/fuzz.sh TARGET SECONDS}"

launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
generator=()
[[ -f "$build/CMakeCache.txt" ]] || generator=(-G Ninja)
cmake -S "$root" -B "$build" "${generator[@]}" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER="$cxx" \
  -DHANDDRIVE_FUZZ=ON -DHANDDRIVE_WERROR=ON -DHANDDRIVE_FUZZ_SECONDS="$seconds" "${launcher[@]}" >/dev/null
cmake --build "$build" --parallel "$(nproc)"

case "${1:-}" in
  "") exit 0 ;;
  --brief) exec ctest --test-dir "$build" --output-on-failure --parallel "$(nproc)" ;;
esac
target="$1"
targets | grep -qx "$target" || { echo "fuzz.sh: no target '$target' (tools/fuzz.sh --list)" >&2; exit 1; }
mkdir -p "$build/corpus/$target" "$build/crashes/$target"
# shellcheck disable=SC2086
exec "$build/tests/fuzz/fuzz_$target" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
  -artifact_prefix="$build/crashes/$target/" ${FUZZ_ARGS:-} "$build/corpus/$target" "$root/tests/fuzz/$target/corpus"
