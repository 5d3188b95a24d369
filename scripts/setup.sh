#!/bin/sh
# Installs the Debian 12 packages that mrslam needs. Idempotent: it only asks apt for
# packages that are missing, so a second run does nothing.
set -eu

PACKAGES="
  build-essential cmake ninja-build pkg-config git
  libbox2d-dev libeigen3-dev libopencv-dev libosmesa6-dev
  liblcm-dev liblcm-bin liblcm-java libglib2.0-dev default-jdk-headless
  catch2 libyaml-cpp-dev libcli11-dev nlohmann-json3-dev libzstd-dev zlib1g-dev
  iproute2 util-linux
  openjdk-17-jre libjchart2d-java libzstd-jni-java xvfb xauth fonts-dejavu-core
  clang-14 libclang-rt-14-dev llvm-14 universal-ctags python3
"
# clang-14 + libclang-rt-14-dev: libFuzzer, ASan and UBSan for scripts/sanitize-test;
# llvm-14: its llvm-symbolizer, without which sanitizer reports carry no file:line.
# universal-ctags + python3: tools/function-lengths, whose ctest holds the function-size rule.
# zlib1g-dev: datasets/ reads the gzip-compressed CARMEN laser logs.
# openjdk-17-jre (the JRE with the X11 toolkit), libjchart2d-java and fonts-dejavu-core:
# `mrslam spy` runs lcm-spy, a Swing window whose classpath needs jchart2d.jar;
# libzstd-jni-java: its map plugin decodes the zstd grids; xvfb + xauth: xvfb-run gives
# lcm-spy a display on a machine without one (its ctest takes a screenshot under Xvfb).

missing=""
for pkg in $PACKAGES; do
  if ! dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed"; then
    missing="$missing $pkg"
  fi
done

if [ -z "$missing" ]; then
  echo "setup: all packages present"
  exit 0
fi

echo "setup: installing:$missing"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
$SUDO apt-get update -q
# shellcheck disable=SC2086
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -q --no-install-recommends $missing
