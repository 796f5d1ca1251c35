# Sourced by the cluster tests: `require TOOL...` skips the test (exit 77)
# when a tool is missing, or fails it where NORM_REQUIRE_SLURM=1 (.ci/run
# sets it: there tools/install-deps.sh has installed the packages, so a
# missing one is an error, not a reason to skip).
require() {
  local tool
  for tool in "$@"; do
    command -v "$tool" >/dev/null && continue
    if [ "${NORM_REQUIRE_SLURM:-0}" = 1 ]; then
      echo "FAIL: $tool is not installed (tools/install-deps.sh installs it)"
      exit 1
    fi
    echo "SKIP: $tool is not installed (tools/install-deps.sh installs it)"
    exit 77
  done
}
