#!/usr/bin/env bash
# Regenerates docs/results.md. First the package default against the PD baseline, the hand
# table, the 60-state set-up and the paper preset, in-process on paper.yaml and on 20 generated
# validation worlds, then once on the 20 held-out ones (scripts/world_suite.py, 10 seeds). Then
# the 60-state set-up in depth: trains every algorithm over several seeds with config/sixty_states.yaml
# (10 seeds for sarsa_lambda, 5 for the others), the paper's exact settings, and
# evaluates each final table -- and the PD and hand-written baselines -- on the four behaviours
# (five worlds) and on laps of paper.yaml through ROS (lockstep). Resumable: re-running skips
# finished runs; then checks the watched states (PD in them, forced actions). Training uses the in-process trainer (identical tables to train.launch, faster);
# pass --backend ros to train through train.launch instead.
#   usage: reproduce_results.sh [OUT_DIR] [extra run_experiments.py options]
set -eo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
source_ws
OUT="${1:-$WS/runs/results}"
shift || true
backend=(--backend inprocess)
[[ " $* " == *" --backend "* ]] && backend=()
failed=0
# A failed run is reported and the others still run; re-running this script retries it.
run() { rosrun wallfollow_rl run_experiments.py --episodes 1000 --jobs 2 "${backend[@]}" "$@" || failed=1; }
start=$(date +%s)
suite() { rosrun wallfollow_rl world_suite.py --out "$OUT/worlds_suite" --jobs 2 "$@" || failed=1; }
suite --seeds 1-3 --variants paper,sixty_states,default,default_no_heading,default_paper_actions,default_paper_reward,default_multi \
  > "$OUT/worlds_suite_validation.md"
# The package default (3000 episodes, checkpoint selection) against the 2000-episode last tables.
suite --seeds 1-10 --variants default,default_selected_3000 > "$OUT/worlds_suite_selection.md"
# The selection margin and the finer right / heading bins, on the validation worlds (the package
# default, default_selected_3000_m3, was chosen here). Each _m2/_m3 variant trains its runs again:
# the same tables as the variant without the suffix, another checkpoint chosen.
suite --seeds 1-10 --variants default_selected_3000,default_selected_3000_m2,default_selected_3000_m3,default_fine_right,default_fine_right_fc,default_fine_right_fc_m2,default_fine_right_fc_m3 \
  > "$OUT/worlds_suite_margin.md"
suite --seeds 1-3 --variants default_fine_heading,default_fine_both > "$OUT/worlds_suite_heading_bins.md"
# The second held-out set (9100-9119, the default without a margin) and the third (9200-9219, the
# previous package default); the first (9000-9019, the 2000-episode default) was reported once.
suite --seeds 1-10 --variants paper,sixty_states,default,default_selected_3000 --held-out --eval-seed 9100 \
  > "$OUT/worlds_suite_held_out.md"
suite --seeds 1-10 --variants paper,sixty_states,default,default_selected_3000,default_selected_3000_m3 --held-out \
  --eval-seed 9200 > "$OUT/worlds_suite_held_out_3.md"
# Slight turns at 0.4 rad/s (the package default since) and 0.3, a narrower front sector, on the
# validation worlds; then the fourth held-out set (9300-9319) for the package default.
suite --seeds 1-10 --variants default_selected_3000_m3,default_slight_0p4 > "$OUT/worlds_suite_slight.md"
suite --seeds 1-5 --variants default_slight_0p3 > "$OUT/worlds_suite_slight_0p3.md"
suite --seeds 1-2 --variants default_front20 > "$OUT/worlds_suite_front20.md"
suite --seeds 1-10 --variants paper,sixty_states,default_selected_3000_m3,default_slight_0p4,default_slight_0p4_last_2000 \
  --held-out --eval-seed 9300 > "$OUT/worlds_suite_held_out_4.md"
# The bearing and the corners (docs/results.md) on the validation worlds; then the fifth held-out
# set (9400-9419) for the previous package default (the front over the sector).
suite --seeds 1-10 --variants default_slight_0p4,default_slight_0p4_front0p6,default_slight_0p4_bearing,default_slight_0p4_bearing_m0,default_slight_0p4_bearing_front0p6,default_slight_0p4_bearing_front0p6_m0 \
  > "$OUT/worlds_suite_bearing.md"
suite --seeds 1-5 --variants default_slight_0p4_hr1p0,default_slight_0p4_front0p62,default_slight_0p4_front0p6_hr1p0 \
  > "$OUT/worlds_suite_corners.md"
suite --seeds 1-10 --variants paper,sixty_states,default_slight_0p4,default_slight_0p4_bearing_m0,default_slight_0p4_bearing_front0p6_m0 \
  --held-out --eval-seed 9400 > "$OUT/worlds_suite_held_out_5.md"
# The front in the lane ahead (state.front_width, the package default since) on the validation
# worlds; then the sixth held-out set (9500-9519) for the package default.
suite --seeds 1-10 --variants default_slight_0p4_bearing_front0p6_m0_lane0p4,default_slight_0p4_bearing_front0p6_m0_lane0p6 \
  > "$OUT/worlds_suite_lane.md"
suite --seeds 1-10 --variants paper,sixty_states,default_slight_0p4,default_slight_0p4_bearing_front0p6_m0,default_slight_0p4_bearing_front0p6_m0_lane0p4 \
  --held-out --eval-seed 9500 > "$OUT/worlds_suite_held_out_6.md"
log "world suites: $OUT/worlds_suite_validation.md, $OUT/worlds_suite_held_out.md ($(( $(date +%s) - start )) s)"
start=$(date +%s)
# The 60-state set-up (the watched-state diagnostic exists only there); results in OUT/default.
run --out "$OUT/default" --preset sixty_states --algorithms sarsa_lambda --seeds 1-10 --baselines "$@"
log "10-seed sarsa_lambda experiment (training + evaluation) took $(( $(date +%s) - start )) s"
run --out "$OUT/default" --preset sixty_states --algorithms q_learning,sarsa,expected_sarsa,double_q --seeds 1-5 "$@"
run --out "$OUT/paper" --preset paper --algorithms q_learning,sarsa --seeds 1-5 "$@"
# The checks of the watched states in docs/results.md (learner-independent): what the PD baseline does in
# them, and the default tables with each watched state's action forced, one state at a time.
checks="$OUT/default/watched_checks"
mkdir -p "$checks"
rosrun wallfollow_rl pd_state_actions --world paper --seconds 300 --out "$checks/pd_state_actions.csv" \
  > "$checks/pd_state_actions.txt" || failed=1
tables=("$OUT"/default/sarsa_lambda/seed_*/q_table.yaml)
if [ -s "$checks/per_state.txt" ] && grep -q '^variant:' "$checks/per_state.txt"; then
  log "watched-state counterfactual done before: $checks/per_state.txt"
elif [ -e "${tables[0]}" ]; then
  log "forcing each watched state's action into ${#tables[@]} sarsa_lambda tables (about a minute per table)"
  rosrun wallfollow_rl watched_counterfactual.py "${tables[@]}" --per-state --out "$checks/tables" \
    > "$checks/per_state.txt.part" && mv "$checks/per_state.txt.part" "$checks/per_state.txt" || failed=1
fi
log "all experiments took $(( $(date +%s) - start )) s; summaries: $OUT/default/summary.md $OUT/paper/summary.md, watched-state checks: $checks"
[ "$failed" = 0 ] || { log "some runs failed (see above); run this script again to retry them"; exit 1; }
