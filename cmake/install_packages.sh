# Sourced by quickstart.sh and sanitize.sh: emusim_install_missing PACKAGE... installs the
# Debian packages that are not installed yet with apt-get (as root, or through sudo).
# What the build and the CTest suite need:
emusim_base_packages=(cmake make g++ libsimbody-dev liburdfdom-dev liburdfdom-tools libeigen3-dev libcli11-dev
                      catch2 libbenchmark-dev python3-matplotlib)
# What only the CTest suite needs besides: a single-node Slurm cluster for the sweep engine's
# end-to-end test (test/slurm).
emusim_test_packages=(slurm-wlm munge)
emusim_install_missing() {
  local missing=() p sudo=""
  for p in "$@"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  ((${#missing[@]})) || return 0
  echo "emusim: installing ${missing[*]}"
  [[ "$(id -u)" -ne 0 ]] && sudo=sudo
  $sudo apt-get update -q
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -q --no-install-recommends "${missing[@]}"
}
