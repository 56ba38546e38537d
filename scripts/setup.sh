#!/usr/bin/env bash
# Installs every Debian package that building, the demo, the tests and the benchmarks need, and
# the node packages the export checks run (tests/web/package-lock.json: the glTF validator,
# three.js, three-vrm, puppeteer-core) into tests/web/node_modules — never globally.
# Idempotent: when everything is present it only asks dpkg, compares one checksum and returns
# in well under a second.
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
  libassimp-dev libpugixml-dev libzip-dev zlib1g-dev
  # images the glTF export decodes and writes (its baked paint texture, graded eye textures)
  libstb-dev
  # speech
  libespeak-ng-dev espeak-ng-data
  # recorded speech aligned with its transcript: pocketsphinx with its English acoustic model;
  # alsa-utils ships real recorded voices ("Front left") the tests and the demo lip-sync
  libpocketsphinx-dev libsphinxbase-dev pocketsphinx-en-us alsa-utils
  # real recorded speech with transcripts: Allison Smith's voice prompts (English, 8 kHz, the
  # transcripts in core-sounds-en.txt.gz) and gcin's recorded Mandarin syllables
  asterisk-core-sounds-en-wav asterisk-core-sounds-en gcin-voice
  # music (asterisk's music on hold), which must leave the mouth at rest
  asterisk-moh-opsound-wav
  # other speakers for training the frame classifier (make train): CMU's flite voices, made
  # from recordings of real people, with their own segment times
  flite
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
  # the exports' checks: node for the glTF validator, Chromium for three.js as users see it
  nodejs chromium
  # the live-help service: Qt's HTTP server and WebSockets; a font with Chinese characters for
  # the page as Chromium shows it (its screenshots, Mandarin answers in the transcript)
  qt6-httpserver-dev qt6-websockets-dev fonts-wqy-microhei
  # the live-help page is checked in Firefox too (its ESR, driven by puppeteer-core over BiDi)
  firefox-esr
)

# One dpkg query for all packages; a package dpkg has never heard of prints nothing.
installed=$(dpkg-query -W -f='${Package} ${Status}\n' "${packages[@]}" 2>/dev/null \
  | awk '$4 == "installed" { print $1 }' || true)
missing=()
for p in "${packages[@]}"; do
  grep -qx -- "$p" <<<"$installed" || missing+=("$p")
done

sudo=""
[[ $(id -u) -eq 0 ]] || sudo="sudo"
export DEBIAN_FRONTEND=noninteractive
updated=0
apt_install() {
  [[ $updated -eq 1 ]] || { $sudo apt-get update -qq; updated=1; }
  $sudo apt-get install -y -qq --no-install-recommends "$@"
}

if [[ ${#missing[@]} -gt 0 ]]; then
  echo "setup: installing ${#missing[@]} missing package(s): ${missing[*]}"
  apt_install "${missing[@]}"
fi
# Debian packages npm apart from nodejs; some nodejs builds carry their own.
command -v npm >/dev/null || { echo "setup: installing npm"; apt_install npm; }

# The node packages, at the versions the lock file pins; reinstalled only when it changes.
web="$(cd "$(dirname "$0")/.." && pwd)/tests/web"
stamp="$web/node_modules/.avatara-lock.sha256"
want=$(sha256sum "$web/package-lock.json" | cut -d' ' -f1)
if [[ ! -f $stamp || $(cat "$stamp") != "$want" ]]; then
  echo "setup: installing the node packages of tests/web"
  (cd "$web" && npm ci --no-audit --no-fund --loglevel=error)
  echo "$want" >"$stamp"
fi
[[ ${#missing[@]} -eq 0 ]] || echo "setup: done"
