#!/usr/bin/env bash
# The README's first command: installs the missing Debian packages, builds the package in a catkin
# workspace beside the repository, and trains a Q-table on the default world (headless, lockstep).
# Extra arguments are passed to train.launch, e.g. `bash scripts/setup.sh algorithm:=sarsa`.
# It trains with the simulator and the learner as nodelets in one manager (nodelet:=true): the
# same table as separate nodes (test_train_nodelet), its steps 6-7x faster; nodelet:=false trains as nodes.
set -eo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"

install_deps
build
source_ws
OUT="${WALLFOLLOW_OUT:-$WS/runs/first_run}"
mkdir -p "$OUT"
log "training on the default world; results go to $OUT"
# launch_checked.py runs train.launch and exits with the learner's status (roslaunch itself exits 0
# when the learner fails); set -e then stops here with its reason. The user's arguments come last:
# roslaunch takes the last value given, so nodelet:=false wins.
python3 "$REPO/scripts/launch_checked.py" --expect "$OUT/q_table.yaml" train.launch out:="$OUT" nodelet:=true "$@"
log "Q-table: $OUT/q_table.yaml   statistics: $OUT/episodes.csv"
log "drive it:  source $WS/devel/setup.bash && roslaunch wallfollow_rl run.launch q_table:=$OUT/q_table.yaml"
