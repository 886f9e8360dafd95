# Sourced by quickstart.sh and sanitize.sh: emusim_install_missing PACKAGE... installs the
# Debian packages that are not installed yet with apt-get (as root, or through sudo).
# What the build and the CTest suite need:
emusim_base_packages=(cmake make g++ libsimbody-dev liburdfdom-dev liburdfdom-tools libeigen3-dev libcli11-dev
                      catch2 libbenchmark-dev python3-matplotlib)
# What only the CTest suite needs besides: a single-node Slurm cluster for the sweep engine's
# end-to-end test (test/slurm).
emusim_test_packages=(slurm-wlm munge)
# The Python package (python/, docs/python.md): pybind11 and Python's headers to build it; pytest,
# nbconvert with a kernel and pandas for its tests and notebook. Installed by the test and install
# commands (not by `run`); without them the Python package is not built and its tests are skipped.
emusim_python_packages=(pybind11-dev python3-dev python3-numpy python3-pytest jupyter-nbconvert python3-ipykernel
                        python3-nbformat python3-pandas)
# The replay page's browser test and video renderer (replay/web, test/replay_page): Debian's
# chromium, driven headless by npm's playwright-core, and ffmpeg. node and npm, which build the
# page's three.js bundle, are the machine's own (Debian's npm would replace its newer nodejs);
# without npm the page is not built and the browser tests report themselves skipped (exit 77).
emusim_replay_packages=(chromium ffmpeg)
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
