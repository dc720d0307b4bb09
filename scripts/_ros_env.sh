# Sourced by the project's scripts: a ROS 2 environment that stays on this
# machine (the same defaults as gpsr_smach/node/ros_env.py). DDS discovery on
# loopback only, DDS sockets bound to loopback only (the Fast DDS profile
# gpsr_smach/data/fastdds_loopback.xml), and a ROS domain of our own so that
# parallel runs do not see each other. A variable set beforehand wins: on a
# robot network set ROS_AUTOMATIC_DISCOVERY_RANGE and
# FASTRTPS_DEFAULT_PROFILES_FILE (empty: Fast DDS's defaults) yourself.
_gpsr_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
export ROS_AUTOMATIC_DISCOVERY_RANGE="${ROS_AUTOMATIC_DISCOVERY_RANGE:-LOCALHOST}"
export FASTRTPS_DEFAULT_PROFILES_FILE="${FASTRTPS_DEFAULT_PROFILES_FILE-$_gpsr_root/gpsr_smach/data/fastdds_loopback.xml}"
export MESA_SHADER_CACHE_DISABLE=true

# Claim a free ROS domain id (10..100) with a lock file held until the script exits.
gpsr_claim_domain() {
  if [ -n "${ROS_DOMAIN_ID:-}" ]; then return 0; fi
  local id
  for id in $(shuf -i 10-100); do
    exec {GPSR_DOMAIN_FD}>"/tmp/gpsr-ros-domain-$id.lock"
    if flock -n "$GPSR_DOMAIN_FD"; then
      export ROS_DOMAIN_ID=$id
      return 0
    fi
    exec {GPSR_DOMAIN_FD}>&-
  done
  echo "no free ROS domain id in 10..100" >&2
  return 1
}
