# Shared set-up for setup.sh and test.sh: sourced, not run.
# Finds the repository, picks a catkin workspace outside it, installs missing Debian packages and
# builds the package there.

REPO="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
# The workspace lives beside the repository (never inside it): <repo>_ws, or $WALLFOLLOW_WS.
WS="${WALLFOLLOW_WS:-$(dirname "$REPO")/$(basename "$REPO")_ws}"
# A pyenv python3 without the ROS modules may come first on PATH; ROS tools need Debian's.
export PATH="/usr/bin:/bin:/usr/sbin:/sbin:$PATH"
export PYTHONNOUSERSITE=1

# Every package the code, the scripts and the tests use, each named directly (a package that only
# comes along as another one's dependency today may not tomorrow). test/integration/check_dependencies.py
# asks dpkg which package owns each module, command and CMake package used and fails naming any
# owner missing here. The C++ message packages (lib*-msgs-dev) do not bring the Python ones.
DEB_PACKAGES=(
  build-essential cmake catkin
  ros-core-dev libroscpp-dev ros-message-generation ros-message-runtime libros-rosgraph-msgs-dev
  libsensor-msgs-dev libgeometry-msgs-dev libnav-msgs-dev libstd-srvs-dev libstd-msgs-dev
  libtf2-ros-dev libtf2-msgs-dev libvisualization-msgs-dev pluginlib-dev librosbag-dev libtopic-tools-dev
  libnodelet-dev libnodeletlib-dev libnodeletlib-tools
  python3-rosbag python3-rostest librostest-dev python3-rospy python3-roslaunch python3-rospkg python3-yaml
  python3-std-msgs python3-geometry-msgs python3-nav-msgs python3-sensor-msgs
  rosbash rospack-tools rviz ros-robot-state-publisher
  libode-dev libyaml-cpp-dev googletest libgtest-dev catkin-lint
  python3-matplotlib python3-numpy python3-pil
  python3-rosgraph python3-rosparam python3-paramiko openssh-client openssh-server
)

log() { printf '\033[1m[wallfollow_rl]\033[0m %s\n' "$*"; }

install_deps() {
  local missing=() p
  for p in "${DEB_PACKAGES[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
  done
  if [ ${#missing[@]} -eq 0 ]; then
    log "all Debian packages present"
    return 0
  fi
  log "installing ${#missing[@]} missing Debian packages: ${missing[*]}"
  local sudo=""
  [ "$(id -u)" -ne 0 ] && sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
}

build() {
  mkdir -p "$WS/src"
  ln -sfn "$REPO" "$WS/src/wallfollow_rl"
  log "building in $WS (catkin_make, Release)"
  (cd "$WS" && catkin_make -DCMAKE_BUILD_TYPE=Release -DCATKIN_ENABLE_TESTING=ON -j"$(nproc)" "$@")
}

source_ws() {
  # shellcheck disable=SC1091
  set +u
  source "$WS/devel/setup.bash"
}
