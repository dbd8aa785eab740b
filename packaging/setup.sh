#!/usr/bin/env bash
# DyRET Workbench set-up on Debian 12: installs the missing Debian packages, configures and
# builds Release, then either starts the workbench or runs the whole test suite.
#
#   packaging/setup.sh run     # install, build, start the workbench on the bundled DyRET (simulation)
#   packaging/setup.sh test    # install, build, run every test (ctest under xvfb-run)
#   packaging/setup.sh build   # install and build only
#
# Environment: DYRET_BUILD_DIR (default: build), DYRET_BUILD_GUI (default: ON), DYRET_JOBS.
set -euo pipefail

action="${1:-build}"
case "$action" in run | test | build) ;; *)
  echo "usage: $0 run|test|build" >&2
  exit 2
  ;;
esac

repo_dir="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${DYRET_BUILD_DIR:-$repo_dir/build}"
build_gui="${DYRET_BUILD_GUI:-ON}"
jobs="${DYRET_JOBS:-$(nproc)}"

# Build tools and libraries (see README "Dependencies" for why each one).
packages=(
  cmake g++ make pkg-config
  libgtest-dev googletest
  libeigen3-dev libbullet-dev liburdfdom-dev libyaml-cpp-dev libsqlite3-dev libcli11-dev nlohmann-json3-dev librsvg2-dev
  libnlopt-dev
  libopenmpi-dev openmpi-bin
  libmujoco-dev
)
if [[ "$build_gui" == "ON" ]]; then
  packages+=(
    qtbase5-dev libqt5opengl5-dev libqt5svg5-dev libqwt-qt5-dev
    libgl-dev libglu1-mesa-dev libgl1-mesa-dri
  )
fi
# Tests run under a real X server with software OpenGL.
if [[ "$action" == "test" || "$action" == "run" ]]; then
  packages+=(xvfb xauth)
fi

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}" >&2
  sudo_cmd=()
  if [[ $(id -u) -ne 0 ]]; then sudo_cmd=(sudo); fi
  "${sudo_cmd[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

cmake -S "$repo_dir" -B "$build_dir" -DCMAKE_BUILD_TYPE=Release -DDYRET_BUILD_GUI="$build_gui"
cmake --build "$build_dir" -j "$jobs"

export XDG_RUNTIME_DIR="${XDG_RUNTIME_DIR:-$(mktemp -d)}"
case "$action" in
  run)
    if [[ -n "${DISPLAY:-}" ]]; then
      exec "$build_dir/app/workbench/dyret-workbench" "${@:2}"
    fi
    echo "setup: no DISPLAY; starting the workbench under xvfb-run" >&2
    exec xvfb-run -a -s "-screen 0 1600x1000x24" "$build_dir/app/workbench/dyret-workbench" "${@:2}"
    ;;
  test)
    cd "$build_dir"
    if [[ "$build_gui" == "ON" ]]; then
      exec xvfb-run -a -s "-screen 0 1600x1000x24" ctest --output-on-failure -j "$jobs"
    fi
    exec ctest --output-on-failure -j "$jobs"
    ;;
esac
