#!/usr/bin/env bash
# Installs every Debian package ribfarm needs to build, test and run.
# Idempotent: apt-get skips what is already installed. Run as root (or via sudo).
set -euo pipefail

packages=(
  # toolchain
  build-essential cmake ninja-build pkg-config git
  clang llvm libclang-rt-14-dev   # libFuzzer target and the sanitizer build
  # core libraries
  zlib1g-dev libzstd-dev libfmt-dev libspdlog-dev libcli11-dev
  libgtest-dev libgmock-dev
  # renderer
  libembree-dev libopenimageio-dev openimageio-tools libtiff-dev libtbb-dev
  # farm
  libzmq3-dev cppzmq-dev libsodium-dev libprotobuf-dev protobuf-compiler
  libsqlite3-dev libcpp-httplib-dev nlohmann-json3-dev
  # the web monitor's HTTPS (cpp-httplib as Debian builds it, with OpenSSL), its tests' certificate
  # and browser
  libssl-dev openssl chromium chromium-driver python3-selenium
  # the coordinator's state on PostgreSQL (libpq), and the server its tests start (util-linux's
  # setpriv runs it as nobody when the tests run as root)
  libpq-dev postgresql util-linux
  # video
  libavcodec-dev libavformat-dev libavutil-dev libswscale-dev ffmpeg
  # the benchmarks' plots (bench/plots/*.py)
  python3-matplotlib
  # fault and multi-host tests
  iproute2 iptables
  # deploy/validate.sh: systemd units and the Kubernetes and compose YAML
  systemd python3-yaml
  # the Python package's tests (client/python: pytest, its two modules, frames read back) and
  # the fresh virtual environment one of them pip-installs it into
  python3-pytest python3-zmq python3-protobuf python3-openimageio python3-venv
  # the Blender add-on (client/blender) and its headless tests
  blender
)

SUDO=""
if [[ $(id -u) -ne 0 ]]; then SUDO="sudo"; fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if ((${#missing[@]})); then
  echo "install-deps: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update
  $SUDO apt-get install -y --no-install-recommends "${missing[@]}"
else
  echo "install-deps: all ${#packages[@]} packages present"
fi
