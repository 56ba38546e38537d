#!/usr/bin/env bash
# Installs every Debian package that building, the demo, the tests and the benchmarks need.
# Idempotent: when everything is present it only asks dpkg and returns in well under a second.
set -euo pipefail

packages=(
  # toolchain
  g++ cmake ninja-build make pkg-config
  # Qt6: base, OpenGL, widgets, the xcb platform for Xvfb
  qt6-base-dev libqt6opengl6-dev qt6-qpa-plugins libgl-dev
  # the editor's preview sound: Qt Multimedia with its media backends (without one, Qt's
  # multimedia classes fail); libqt6multimedia6 brings the ffmpeg and GStreamer plugins
  qt6-multimedia-dev gstreamer1.0-plugins-base
  # geometry, math, storage, formats
  libglm-dev libtinygltf-dev libopenmesh-dev libeigen3-dev libsqlite3-dev libxxhash-dev
  libassimp-dev libpugixml-dev libzip-dev
  # speech
  libespeak-ng-dev espeak-ng-data
  # Mandarin from Chinese characters: tone-numbered readings (Rime Terra Pinyin, traditional
  # characters), a simplified word list with frequencies (Rime Pinyin Simp), and OpenCC to go
  # between the two scripts
  rime-data-terra-pinyin rime-data-pinyin-simp libopencc-dev libopencc-data
  # benchmarks
  libbenchmark-dev
  # headless OpenGL: Xvfb with Mesa's llvmpipe
  xvfb xauth libgl1-mesa-dri libglx-mesa0 fonts-dejavu-core
  # video
  ffmpeg
  # data: the MakeHuman mesh, CMU mocap, broken files for bad-input tests
  assimp-testmodels
)

# One dpkg query for all packages; a package dpkg has never heard of prints nothing.
installed=$(dpkg-query -W -f='${Package} ${Status}\n' "${packages[@]}" 2>/dev/null \
  | awk '$4 == "installed" { print $1 }' || true)
missing=()
for p in "${packages[@]}"; do
  grep -qx -- "$p" <<<"$installed" || missing+=("$p")
done

if [[ ${#missing[@]} -eq 0 ]]; then
  exit 0
fi

echo "setup: installing ${#missing[@]} missing package(s): ${missing[*]}"
sudo=""
[[ $(id -u) -eq 0 ]] || sudo="sudo"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
echo "setup: done"
