# Shared by deploy/run and tests/run: install what is missing (Debian packages only), configure, build.
# shellcheck shell=bash

UPWASH_PACKAGES=(cmake g++ ninja-build libeigen3-dev libyaml-cpp-dev libcli11-dev nlohmann-json3-dev
  libboost-dev libgtest-dev libbenchmark-dev python3 python3-matplotlib python3-numpy
  libfastrtps-dev fastddsgen cyclonedds-dev cyclonedds-tools default-jre-headless iproute2 util-linux nftables
  dpkg-dev file)  # dpkg-dev, file: cpack -G DEB (dpkg-shlibdeps)

# upwash_install_packages: apt-get install whatever of UPWASH_PACKAGES is not installed yet.
upwash_install_packages() {
  local missing=()
  for p in "${UPWASH_PACKAGES[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  if [ ${#missing[@]} -gt 0 ]; then
    echo "== installing: ${missing[*]}"
    local sudo=""
    [ "$(id -u)" -ne 0 ] && sudo="sudo"
    $sudo apt-get update -qq
    DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
  fi
}

# upwash_vendors: the DDS vendors, one per line, the default first (common/dds/VENDORS).
upwash_vendors() { grep -v '^#' "$UPWASH_ROOT/common/dds/VENDORS"; }

# upwash_build BUILD_DIR [cmake args...]: configure (once) and build everything.
upwash_build() {
  local dir="$1"; shift
  cmake -S "$UPWASH_ROOT" -B "$dir" -G Ninja "$@" >/dev/null
  cmake --build "$dir" -j "$(nproc)"
}
