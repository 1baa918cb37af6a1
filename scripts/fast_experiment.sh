#!/usr/bin/env bash
# Trains with the in-process trainer (train_fast) for several seeds and checks each greedy table on
# the four behaviour worlds and on a lap of paper.yaml; prints one line per seed, the watched-state
# ratios and a total. This is how the package defaults were chosen (docs/results.md).
#   usage: fast_experiment.sh "TRAIN_FAST ARGS" SEED...
#   e.g.   fast_experiment.sh "--algorithm sarsa_lambda --episodes 1000" 1 2 3 4 5
# Evaluation uses the same --preset/--set/--scan-rate options as training (the discretiser and the
# control period must match), and its fixed sim-to-real conditions (--latency, --dropout,
# --accel-limits; never the --randomise-* ones, which are training's only).
set -eo pipefail
export PATH="/usr/bin:/bin:$PATH"
args="$1"; shift
[ $# -gt 0 ] || { echo "usage: $0 \"TRAIN_FAST ARGS\" SEED..." >&2; exit 2; }
# Options that change the state or the agent must reach the evaluation too.
eval_args=$(echo " $args" | grep -oE -- '--(set|preset|scan-rate|latency|dropout) [^ ]+|--accel-limits' | tr '\n' ' ' || true)
out_root="${FAST_EXPERIMENT_OUT:-/tmp/wallfollow_fast_experiment}"
passed_all=0
lapped=0
both=0
mkdir -p "$out_root"
for seed in "$@"; do
  out="$out_root/seed_$seed"
  rosrun wallfollow_rl train_fast --quiet --seed "$seed" $args --out "$out" > "$out.train.txt" 2>&1 || { cat "$out.train.txt"; exit 1; }
  line="seed $seed:"
  ok=0
  for w in straight inside_corner outside_corner i_turn u_turn; do
    r=$(rosrun wallfollow_rl train_fast --world "$w" --episodes 0 --table "$out/q_table.yaml" $eval_args --eval 60 | grep -c "success" || true)
    line="$line $w=$([ "$r" = 1 ] && echo ok || echo FAIL)"
    ok=$((ok + r))
  done
  lap=$(rosrun wallfollow_rl train_fast --world paper --episodes 0 --table "$out/q_table.yaml" $eval_args --eval 300 | tail -1)
  echo "$line | paper: ${lap#greedy: }"
  [ "$ok" = 5 ] && passed_all=$((passed_all + 1))
  laps=$(echo "$lap" | grep -oE '[0-9]+ laps' | grep -oE '[0-9]+' || echo 0)
  [ "${laps:-0}" -gt 0 ] && lapped=$((lapped + 1)) && [ "$ok" = 5 ] && both=$((both + 1))
done
# Watched-state ratios as docs/results.md and the experiment summary report them: per seed, correct
# choices over all visits to an action's watched states in the last 10 % of the episodes
# (run_experiments.py computes them); then the median over the seeds.
watched=$(python3 - "$out_root" "$@" <<'PY'
import statistics, sys
from wallfollow_rl import eval_common as ec
from wallfollow_rl import run_experiments as rx
root, seeds = sys.argv[1], sys.argv[2:]
per = {a: [] for a in ec.ACTIONS}
for seed in seeds:
    m = rx.final_episode_metrics("%s/seed_%s/episodes.csv" % (root, seed))
    for a in ec.ACTIONS:
        if m.get("final_watched_" + a) is not None:
            per[a].append(m["final_watched_" + a])
print(" ".join("%s %s" % (a, "%.2f" % statistics.median(per[a]) if per[a] else "n/a") for a in ec.ACTIONS))
PY
)
echo "watched-state ratios, last 10 % of the episodes, median over seeds: $watched"
echo "all four behaviours (five worlds) passed for $passed_all of $# seeds"
echo "a crash-free lap of paper.yaml from some start for $lapped of $# seeds; both for $both"
