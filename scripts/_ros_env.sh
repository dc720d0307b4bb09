# Sourced by the project's scripts: a ROS 2 environment that stays on this
# machine. DDS discovery on loopback only (users on a robot network override
# ROS_AUTOMATIC_DISCOVERY_RANGE themselves), and a ROS domain of our own so
# that parallel runs do not see each other.
export ROS_AUTOMATIC_DISCOVERY_RANGE="${ROS_AUTOMATIC_DISCOVERY_RANGE:-LOCALHOST}"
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
