# Shared by tools/conform and tools/test: install missing Debian packages (as root), configure
# and build into build/. Sourced, not run. Idempotent: a second run only rebuilds what changed.
set -euo pipefail

GLC_ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
GLC_BUILD="$GLC_ROOT/build"

# Build tools and libraries, plus the run-time pieces the -dev packages do not pull in:
# libgl1-mesa-dri (llvmpipe/softpipe for EGL), xvfb + xauth + xdotool (GLFW needs an X display;
# the view test presses keys), chromium (the HTML report is checked in a headless browser),
# clang-format (the format check), clang + libclang-rt-14-dev (tools/fuzz: libFuzzer and clang's
# sanitizer runtimes are in libclang-rt-14-dev, which clang's dependencies only recommend, so a
# --no-recommends install of clang alone cannot link -fsanitize=fuzzer).
GLC_PACKAGES=(cmake ninja-build g++ pkg-config
  libosmesa6-dev libegl-dev libegl-mesa0 libgl1-mesa-dri libglfw3-dev
  libopenimageio-dev libglm-dev catch2 libyaml-cpp-dev
  xvfb xauth xdotool chromium clang-format clang libclang-rt-14-dev)

glc_missing_packages() {
  local missing=() p
  for p in "${GLC_PACKAGES[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" ||
      missing+=("$p")
  done
  echo "${missing[@]:-}"
}

glc_install_packages() {
  local missing
  missing=$(glc_missing_packages)
  [ -z "$missing" ] && return 0
  if [ "$(id -u)" != 0 ]; then
    echo "glconform needs these Debian packages; run as root, then run this command again:" >&2
    echo "  apt-get update && apt-get install -y --no-install-recommends $missing" >&2
    exit 2
  fi
  echo "== installing: $missing"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  # shellcheck disable=SC2086
  apt-get install -y -qq --no-install-recommends $missing
}

glc_build() {
  local generator=()
  command -v ninja >/dev/null && generator=(-G Ninja)
  if [ ! -f "$GLC_BUILD/CMakeCache.txt" ]; then
    cmake -S "$GLC_ROOT" -B "$GLC_BUILD" "${generator[@]}" -DCMAKE_BUILD_TYPE=RelWithDebInfo
  fi
  cmake --build "$GLC_BUILD" --parallel "$(nproc)"
}

glc_install_packages
glc_build
