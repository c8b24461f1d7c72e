#!/usr/bin/env bash
# Soak runs (issue 11): long runs of the real programs, each watched for memory growth and for
# NaN or infinity in what it writes. Prints a table; exits 1 if any run grows or writes a non-number.
#
#   tools/bench/soak.sh [BUILD_DIR] [OUT_DIR]      (or: ctest -L soak, from the build folder)
#   SOAK_ONLY=autopilot_1h|tracker_10min|rendered_10min tools/bench/soak.sh    one of them
#
# 1. a headless autopilot drive of one simulated hour (telemetry every 0.1 s);
# 2. the tracker on a ten-minute generated video (320x240, 30 fps, the mixed "drive" scenario);
# 3. a ten-minute headless rendered drive, written to a video (640x360, 30 fps).
#
# The resident set is read from /proc/PID/status ten times a second. "Start" is the sample at a quarter
# of the run, after the start-up allocations (track mesh, GL context, codec buffers) have settled
# (the hour's drive takes only seconds, and at a tenth of it the world was still being built);
# "end" is the last sample before the program exits. Growth above kMaxGrowthKiB fails.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
build="${1:-$root/build}"
out="${2:-$build/soak}"
handdrive="$build/game/app/handdrive"
synth="$build/tools/synth/handdrive-synth"
kMaxGrowthKiB=4096
mkdir -p "$out"
for p in "$handdrive" "$synth"; do
  [[ -x "$p" ]] || { echo "soak: $p not built (build first: tools/build.sh)" >&2; exit 2; }
done

rows=()
failed=0

# watch NAME FILE_TO_CHECK COMMAND...: runs COMMAND, samples its resident set, checks FILE_TO_CHECK.
watch() {
  local name="$1" checked="$2"
  shift 2
  [[ -z "${SOAK_ONLY:-}" || "$SOAK_ONLY" == "$name" ]] || return 0
  local samples="$out/$name.rss"
  : >"$samples"
  local t0=$SECONDS
  "$@" >"$out/$name.log" 2>&1 &
  local pid=$!
  while kill -0 "$pid" 2>/dev/null; do
    awk '/^VmRSS:/ {print $2}' "/proc/$pid/status" 2>/dev/null >>"$samples" || true
    sleep 0.1
  done
  local rc=0
  wait "$pid" || rc=$?
  local wall=$((SECONDS - t0))
  # A sample read while the process was exiting can be empty; drop those.
  sed -i '/^$/d' "$samples"
  local n start end peak
  n=$(wc -l <"$samples")
  if ((n < 2)); then
    rows+=("| $name | exit $rc | too short to sample ($n samples) | | | | FAIL |")
    failed=1
    return
  fi
  start=$(sed -n "$((n / 4 + 1))p" "$samples")
  end=$(tail -n 1 "$samples")
  peak=$(sort -n "$samples" | tail -n 1)
  local growth=$((end - start))
  # Any spelling of a non-number a C++ stream or printf can write: nan, -nan, inf, -inf.
  local bad
  bad=$(grep -ciE '(^|[,; ])[-+]?(nan|inf)' "$checked" || true)
  local verdict=ok
  if ((rc != 0 || growth > kMaxGrowthKiB || bad > 0)); then verdict=FAIL; failed=1; fi
  rows+=("| $name | ${wall} s | $((start / 1024)) MiB | $((end / 1024)) MiB | ${growth} KiB | $((peak / 1024)) MiB | $bad | $verdict |")
}

watch autopilot_1h "$out/autopilot_1h.csv" \
  "$handdrive" drive --headless --autopilot --duration 3600 --telemetry "$out/autopilot_1h.csv" --telemetry-interval 0.1

# The video is made first (not watched): the tracker is what is soaked.
[[ -z "${SOAK_ONLY:-}" || "$SOAK_ONLY" == tracker_10min ]] && "$synth" --scenario drive --size 320x240 --fps 30 --duration 600 --seed 7 --out "$out/person_10min.avi" \
  >"$out/synth.log" 2>&1
watch tracker_10min "$out/tracker_10min.csv" \
  "$handdrive" track --input "$out/person_10min.avi" --csv "$out/tracker_10min.csv"

watch rendered_10min "$out/rendered_10min.csv" \
  "$handdrive" drive --headless --autopilot --duration 600 --record "$out/rendered_10min.mp4" --fps 30 \
  --width 640 --height 360 --telemetry "$out/rendered_10min.csv" --telemetry-interval 0.1

echo "| run | wall | RSS start | RSS end | growth | RSS peak | non-numbers | verdict |"
echo "|---|---|---|---|---|---|---|---|"
printf '%s\n' "${rows[@]}"
echo "(start = sample at a quarter of the run; growth limit ${kMaxGrowthKiB} KiB; logs and outputs in $out)"
exit "$failed"
