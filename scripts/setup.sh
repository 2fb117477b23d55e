#!/usr/bin/env bash
# Installs the Debian 12 packages the project needs (when missing), configures and builds.
# Used by scripts/run.sh and scripts/test.sh; safe to run again (incremental). LGP_WERROR=1:
# warnings are errors (CI, .ci/run).
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(cmake g++ make pkg-config ccache
  libeigen3-dev libfcl-dev libassimp-dev libyaml-cpp-dev nlohmann-json3-dev libcli11-dev
  libgtest-dev libbenchmark-dev coinor-libipopt-dev libbullet-dev libglpk-dev liburdfdom-dev
  libimgui-dev libstb-dev libglfw3-dev libegl-dev libopengl-dev libgl-dev
  libegl-mesa0 libgl1-mesa-dri libglx-mesa0 libglm-dev xvfb xauth
  libavcodec-dev libavformat-dev libswscale-dev libavutil-dev)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}" >&2
  sudo=""
  [ "$(id -u)" -ne 0 ] && sudo="sudo"
  export DEBIAN_FRONTEND=noninteractive
  $sudo apt-get update -qq
  $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

build_dir="${LGP_BUILD_DIR:-build}"
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
# LGP_WERROR=1 (CI): warnings are errors; LGP_WERROR=0 turns it off again; unset: as configured.
werror=()
case "${LGP_WERROR:-}" in
  1) werror=(-DLGP_WERROR=ON) ;;
  0) werror=(-DLGP_WERROR=OFF) ;;
esac
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release "${launcher[@]}" "${werror[@]}" >/dev/null
cmake --build "$build_dir" -j"$(nproc)"
