#!/usr/bin/env bash
# The README's first command: installs the missing Debian packages, builds the package in a catkin
# workspace beside the repository, and trains a Q-table on the default world (headless, lockstep).
# Extra arguments are passed to train.launch, e.g. `bash scripts/setup.sh algorithm:=sarsa`.
set -eo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"

install_deps
build
source_ws
OUT="${WALLFOLLOW_OUT:-$WS/runs/first_run}"
mkdir -p "$OUT"
log "training on the default world; results go to $OUT"
# launch_checked.py runs train.launch and exits with the learner's status (roslaunch itself exits 0
# when the learner fails); set -e then stops here with its reason.
python3 "$REPO/scripts/launch_checked.py" --expect "$OUT/q_table.yaml" train.launch out:="$OUT" "$@"
log "Q-table: $OUT/q_table.yaml   statistics: $OUT/episodes.csv"
log "drive it:  source $WS/devel/setup.bash && roslaunch wallfollow_rl run.launch q_table:=$OUT/q_table.yaml"
