#!/usr/bin/env bash
# The tuning and held-out protocol of tracker/TRACKER.md ("Tuning and held-out sets"), run in one go.
# Each set is one `tracker_accuracy` run (all ten scenarios, 320x240 and 640x480); this prints one
# summary row per set and size, HandDrive's tracker only:
#
#   tools/bench/tracker_sets.sh [tuning|heldout|all] [BUILD_DIR] [OUT_DIR]
#   TRACKER_SETS_ONLY="sleeve-none skin" tools/bench/tracker_sets.sh all     only the sets named
#
# Columns: worst per-scenario median hand error (% of the diagonal); identity-swap events summed over
# the four Fig. 7 scenarios and over all ten; hand-frames reported lost while the truth hand is in
# view (and their share of all hand-frames); pooled shape accuracy; worst per-scenario median face
# roll error (deg) and face-centre error (% of the diagonal). Each run's full table is kept in OUT_DIR.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
which="${1:-all}"
build="${2:-$root/build}"
out="${3:-$build/tracker_sets}"
accuracy="$build/tools/bench/tracker_accuracy"
[[ -x "$accuracy" ]] || { echo "tracker_sets: $accuracy not built (build first: tools/build.sh)" >&2; exit 2; }
case "$which" in tuning|heldout|all) ;; *) echo "tracker_sets: '$which': expected tuning, heldout or all" >&2; exit 2;; esac
mkdir -p "$out"

# name|kind|tracker_accuracy options. The protocol: a set never moves from held-out to tuning.
sets=(
  "plain-s1|tuning|--seed 1"
  "plain-s2|tuning|--seed 2"
  "plain-s3|tuning|--seed 3"
  "plain-s4|tuning|--seed 4"
  "cluttered-s1|tuning|--background cluttered --seed 1"
  "cluttered-s2|tuning|--background cluttered --seed 2"
  "cluttered-s3|tuning|--background cluttered --seed 3"
  "cluttered-s4|tuning|--background cluttered --seed 4"
  "sleeve-short-s2|tuning|--sleeve short --seed 2"
  "sleeve-none-s3|tuning|--sleeve none --seed 3"
  "skin-s2|tuning|--background skin --seed 2"
  "skin-none-s4|tuning|--background skin --sleeve none --seed 4"
  "far-s2|tuning|--face-height 0.12 --seed 2"
  "near-s3|tuning|--face-height 0.28 --seed 3"
  "plain-s5|heldout|--seed 5"
  "plain-s6|heldout|--seed 6"
  "photo|heldout|--background photo --noise 3"
  "sleeve-short|heldout|--sleeve short"
  "sleeve-none|heldout|--sleeve none"
  "sleeve-none-s6|heldout|--sleeve none --seed 6 --vary-person"
  "far|heldout|--face-height 0.10"
  "near|heldout|--face-height 0.30"
  "mirrored-told|heldout|--mirrored --tell-mirrored"
  "skin|heldout|--background skin"
  "skin-none|heldout|--background skin --sleeve none"
  "skin-s5|heldout|--background skin --seed 5 --vary-person"
)

printf '%-16s %-8s %-8s %8s %6s %6s %14s %7s %6s %7s\n' set kind size "median%" fig7 swaps "lost (share)" shape% roll face%
for entry in "${sets[@]}"; do
  IFS='|' read -r name kind options <<<"$entry"
  [[ "$which" == all || "$which" == "$kind" ]] || continue
  if [[ -n "${TRACKER_SETS_ONLY:-}" && " $TRACKER_SETS_ONLY " != *" $name "* ]]; then continue; fi
  # shellcheck disable=SC2086  # the options are words
  "$accuracy" $options >"$out/$name.txt" 2>"$out/$name.err" || { echo "tracker_sets: $name failed, see $out/$name.err" >&2; exit 1; }
  # Per-scenario rows: scenario size tracker frames medpx med% p95px p95% swaps lost occl recover shape roll facepx.
  awk -v name="$name" -v kind="$kind" '
    $3 == "HandDrive" && NF == 15 {
      s = $2; diag = 0; split(s, wh, "x"); diag = sqrt(wh[1] * wh[1] + wh[2] * wh[2])
      if (!(s in med) || $6 > med[s]) med[s] = $6
      if ($14 > roll[s]) roll[s] = $14
      if (100 * $15 / diag > face[s]) face[s] = 100 * $15 / diag
      swaps[s] += $9; lost[s] += $10; handFrames[s] += 2 * $4
      if ($1 == "cross_hands" || $1 == "cross_arms" || $1 == "hands_on_arms" || $1 == "hands_over_face") fig7[s] += $9
      if (!(s in order)) { order[s] = ++n; sizes[n] = s }
    }
    $1 == "HandDrive" && NF == 10 { shape[$2] = $7 }
    END {
      for (i = 1; i <= n; ++i) {
        s = sizes[i]
        printf "%-16s %-8s %-8s %8.2f %6d %6d %6d (%4.1f%%) %7s %6.1f %7.2f\n", name, kind, s, med[s], fig7[s], swaps[s],
               lost[s], 100 * lost[s] / handFrames[s], shape[s], roll[s], face[s]
      }
    }' "$out/$name.txt"
done
