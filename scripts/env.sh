# Sourced by every workspace script: the environment ROS on Debian needs (see README, "Environment").
# Debian's rospy lives in /usr/lib/python3/dist-packages: /usr/bin/python3 must win over any other python3.
WS=${WS:-$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)}
export WS
export PATH="/usr/bin:/bin:/usr/sbin:/sbin:$PATH"
# Logs and scratch stay inside the workspace, never in the home directory.
export TB3_SCRATCH="$WS/.scratch"
export ROS_HOME="$TB3_SCRATCH/ros"
export ROS_LOG_DIR="$ROS_HOME/log"
export MPLCONFIGDIR="$TB3_SCRATCH/matplotlib"
export MPLBACKEND=Agg
export XDG_RUNTIME_DIR="$TB3_SCRATCH/xdg"
export PYTHONDONTWRITEBYTECODE=1
# The nodes log through named loggers without repeating their name: the console line carries it.
TB3_ROSCONSOLE_FORMAT='[${severity}] [${time}] [${node}]: ${message}'
export ROSCONSOLE_FORMAT="${ROSCONSOLE_FORMAT:-$TB3_ROSCONSOLE_FORMAT}"
mkdir -p "$ROS_LOG_DIR" "$MPLCONFIGDIR" "$XDG_RUNTIME_DIR"
chmod 700 "$XDG_RUNTIME_DIR"

tb3_fail() { echo "tb3_fsr: ERROR: $*" >&2; exit 1; }

# Sources the built workspace (catkin's setup.bash is not safe under `set -u`).
tb3_source_devel() {
  [ -f "$WS/devel/setup.bash" ] || tb3_fail "the workspace is not built: run scripts/setup (or make setup)"
  set +u
  # shellcheck disable=SC1091
  source "$WS/devel/setup.bash"
  set -u
}

# A free TCP port for a private ROS master, so runs never collide with another master.
tb3_free_port() {
  /usr/bin/python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])'
}
