#!/usr/bin/env bash
# Regenerates docs/results.md. First the package default against the PD baseline and the
# variants it was chosen among (experiments/presets/), in-process on the validation suite
# (experiments/suites/validation.yaml, 3 seeds), then the default alone, once, on the held-out
# seeds and the human-made test worlds (experiments/suites/held_out.yaml, test.yaml). Then the
# 60-state set-up in depth: trains every algorithm over several seeds with config/sixty_states.yaml
# (10 seeds for sarsa_lambda, 5 for the others), the paper's exact settings, and evaluates each
# final table -- and the PD and hand-written baselines -- on the four behaviours (five worlds) and
# on laps of paper.yaml through ROS (lockstep). Resumable: re-running skips finished runs; then
# checks the watched states (PD in them, forced actions). Training uses the in-process trainer
# (identical tables to train.launch, faster); pass --backend ros to train through train.launch.
#   usage: reproduce_results.sh [OUT_DIR] [extra run_experiments.py options]
set -eo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
source_ws
OUT="${1:-$WS/runs/results}"
shift || true
backend=(--backend inprocess)
[[ " $* " == *" --backend "* ]] && backend=()
failed=0
# A failed run is reported and the others still run; re-running this script retries it. Runs and
# suites use every core by default (pass --jobs N to use fewer, or --backend ros --hosts FILE).
run() { rosrun wallfollow_rl run_experiments.py --episodes 1000 "${backend[@]}" "$@" || failed=1; }
start=$(date +%s)
suite() { rosrun wallfollow_rl suite.py "$@" || failed=1; }
suite --suite validation --out "$OUT/suite" --seeds 1-3 --conditions 10hz,5hz \
  --variants default,families_10hz,families_all_randomised,paper_world_only > "$OUT/suite_validation.md"
suite --suite held_out --out "$OUT/suite_held_out" --seeds 1-10 --conditions 10hz,5hz --pd-actions --pictures \
  --variants default > "$OUT/suite_held_out.md"
suite --suite test --out "$OUT/suite_test" --seeds 1-10 --conditions 10hz,5hz --pd-actions --pictures \
  --variants default > "$OUT/suite_test.md"
# The default's seeds 1-3 refined by rollouts on their own selection worlds, judged once.
mkdir -p "$OUT/refined"
for s in 1 2 3; do
  [ -s "$OUT/refined/seed_$s/q_table.yaml" ] && [ -s "$OUT/refined/seed_$s.done" ] && continue
  rosrun wallfollow_rl refine_table.py "$OUT/suite_held_out/default/seed_$s/q_table.yaml" --out "$OUT/refined/seed_$s" \
    > "$OUT/refined/seed_$s.log" 2>&1 && touch "$OUT/refined/seed_$s.done" || failed=1
done
suite --suite validation --out "$OUT/suite_refined" --seeds 1-3 --conditions 10hz,5hz --variants default \
  --tables refined="$OUT/refined" > "$OUT/suite_validation_refined.md"
suite --suite test --out "$OUT/suite_test_refined" --seeds 1-3 --conditions 10hz,5hz --variants '' \
  --tables refined="$OUT/refined" > "$OUT/suite_test_refined.md"
log "suites: $OUT/suite_validation.md, $OUT/suite_held_out.md, $OUT/suite_test.md, $OUT/suite_validation_refined.md, $OUT/suite_test_refined.md ($(( $(date +%s) - start )) s)"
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
