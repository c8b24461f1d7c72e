#!/usr/bin/env bash
# The tuning and held-out protocol of tracker/TRACKER.md ("Tuning and held-out sets"), run in one go.
# Each set is one `tracker_accuracy` run (all ten scenarios, 320x240 and 640x480); this prints one
# summary row per set and size (HandDrive's tracker; the CamShift baseline's too on request):
#
#   tools/bench/tracker_sets.sh [tuning|heldout|all] [BUILD_DIR] [OUT_DIR]
#   TRACKER_SETS_ONLY="sleeve-none skin" tools/bench/tracker_sets.sh all     only the sets named
#   TRACKER_SETS_CAMSHIFT=1 tools/bench/tracker_sets.sh all                   CamShift's rows too
#   TRACKER_SETS_JOBS=1 tools/bench/tracker_sets.sh all                       one run at a time (default: one per core)
#
# Columns: worst per-scenario median hand error (% of the diagonal; n/a when a scenario had no hand
# tracked at all); identity-swap events summed over
# the four Fig. 7 scenarios and over all ten; hand-frames reported lost while the truth hand is in
# view (and their share of all hand-frames); pooled shape accuracy; worst per-scenario median face
# roll error (deg) and face-centre error (% of the diagonal); frames spent swapped, summed over all ten
# (a swap that is put right and happens again counts twice in `swaps`, its frames once each). Each
# run's full table is kept in OUT_DIR.
# The real sets' summaries follow (tools/bench/tracker_real): the real tuning set with "tuning" and "all",
# the held-out real set with "heldout" and "all".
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
  "bystanders-s3|tuning|--bystanders 1 --seed 3"
  "skin-clothing-s4|tuning|--clothing skin --seed 4"
  "exposure-s2|tuning|--exposure --seed 2"
  "reach-short-s3|tuning|--reach 1 --sleeve short --seed 3"
  "reach-s2|tuning|--reach 1 --seed 2"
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
  "bystanders|heldout|--bystanders 2"
  "skin-clothing|heldout|--clothing skin"
  "exposure|heldout|--exposure --lighting"
  "reach|heldout|--reach 0.7"
  "reach-none-s5|heldout|--reach 1 --sleeve none --seed 5 --vary-person"
)

chosen=()
for entry in "${sets[@]}"; do
  IFS='|' read -r name kind options <<<"$entry"
  [[ "$which" == all || "$which" == "$kind" ]] || continue
  if [[ -n "${TRACKER_SETS_ONLY:-}" && " $TRACKER_SETS_ONLY " != *" $name "* ]]; then continue; fi
  chosen+=("$entry")
done

# The runs are independent (a fixed seed each, and no figure but the timings depends on the
# clock), so they go side by side, at most TRACKER_SETS_JOBS at a time; the rows are printed
# afterwards in the order above. (The ms/frame lines of the full tables are then timed side by
# side too: for timings, tracker_latency.)
parallel="${TRACKER_SETS_JOBS:-$(nproc 2>/dev/null || echo 1)}"
[[ "$parallel" =~ ^[1-9][0-9]*$ ]] || { echo "tracker_sets: TRACKER_SETS_JOBS='$parallel': expected a positive whole number" >&2; exit 2; }
for entry in "${chosen[@]}"; do
  IFS='|' read -r name kind options <<<"$entry"
  while (( $(jobs -rp | wc -l) >= parallel )); do wait -n || true; done
  rm -f "$out/$name.failed"
  # shellcheck disable=SC2086  # the options are words
  { "$accuracy" $options >"$out/$name.txt" 2>"$out/$name.err" || touch "$out/$name.failed"; } &
done
wait
for entry in "${chosen[@]}"; do
  IFS='|' read -r name kind options <<<"$entry"
  [[ ! -e "$out/$name.failed" ]] || { echo "tracker_sets: $name failed, see $out/$name.err" >&2; exit 1; }
done

printf '%-16s %-8s %-9s %-8s %8s %6s %6s %14s %7s %6s %7s %8s\n' set kind tracker size "median%" fig7 swaps "lost (share)" shape% roll face% swapped
for entry in "${chosen[@]}"; do
  IFS='|' read -r name kind options <<<"$entry"
  # Per-scenario rows: scenario size tracker frames medpx med% p95px p95% swaps lost occl recover shape roll facepx
  # swapped.
  awk -v name="$name" -v kind="$kind" -v camshift="${TRACKER_SETS_CAMSHIFT:-0}" '
    ($3 == "HandDrive" || $3 == "CamShift") && NF == 16 {
      k = $3 " " $2; split($2, wh, "x"); diag = sqrt(wh[1] * wh[1] + wh[2] * wh[2])
      if ($6 == "-") unmeasured[k] = 1  # no hand-frame tracked at all in a scenario
      else if (!(k in med) || $6 > med[k]) med[k] = $6
      if ($14 > roll[k]) roll[k] = $14
      if (100 * $15 / diag > face[k]) face[k] = 100 * $15 / diag
      swaps[k] += $9; lost[k] += $10; handFrames[k] += 2 * $4; swapped[k] += $16
      if ($1 == "cross_hands" || $1 == "cross_arms" || $1 == "hands_on_arms" || $1 == "hands_over_face") fig7[k] += $9
      if (!(k in order)) { order[k] = ++n; keys[n] = k }
    }
    ($1 == "HandDrive" || $1 == "CamShift") && NF == 10 { shape[$1 " " $2] = $7 }
    END {
      for (pass = 1; pass <= 2; ++pass)
        for (i = 1; i <= n; ++i) {
          k = keys[i]; split(k, tk, " ")
          if ((pass == 1) != (tk[1] == "HandDrive")) continue
          if (pass == 2 && !camshift) continue
          worst = k in unmeasured ? "n/a" : sprintf("%.2f", med[k])
          printf "%-16s %-8s %-9s %-8s %8s %6d %6d %6d (%4.1f%%) %7s %6.1f %7.2f %8d\n", name, kind, tk[1], tk[2], worst, fig7[k],
                 swaps[k], lost[k], 100 * lost[k] / handFrames[k], shape[k], roll[k], face[k], swapped[k]
        }
    }' "$out/$name.txt"
done

# The real sets: tests/data/real_tuning/ (tuned on) with "tuning" and "all", tests/data/real/
# (held out as a whole) with "heldout" and "all"; their summary lines, the full tables in OUT_DIR.
real="$build/tools/bench/tracker_real"
run_real() {  # name items.csv kind
  if [[ ! -x "$real" ]]; then echo "tracker_sets: $real not built: no $1 row" >&2; return; fi
  "$real" --set "$2" >"$out/$1.txt" 2>"$out/$1.err" || true
  grep '^summary' "$out/$1.txt" | sed "s/^/$1 ($3): /" || echo "tracker_sets: tracker_real printed no summary, see $out/$1.err" >&2
}
if [[ -z "${TRACKER_SETS_ONLY:-}" ]]; then
  [[ "$which" == heldout ]] || run_real real-tuning "$root/tests/data/real_tuning/items.csv" tuning
  [[ "$which" == tuning ]] || run_real real "$root/tests/data/real/items.csv" heldout
fi
