#!/usr/bin/env bash
# The main job on the bundled sample: describe the MakeHuman avatar, then render its face,
# bust and body offscreen (under Xvfb when there is no display), then its muscle face: joy, and
# contact sheets of the 20 visemes and of the expressions, into out/.
set -euo pipefail
build=${1:-build}
avatara="$build/apps/avatara/avatara"
avatar=samples/avatars/makehuman/avatar.xml
mkdir -p out

"$avatara" info --avatar "$avatar"
run=()
[[ -n "${DISPLAY:-}" ]] || run=(xvfb-run -a)
"${run[@]}" "$avatara" render --avatar "$avatar" --view face --size 1024x1024 --out out/face.png >/dev/null
"${run[@]}" "$avatara" render --avatar "$avatar" --view bust --size 1280x720 --out out/bust.png >/dev/null
"${run[@]}" "$avatara" render --avatar "$avatar" --view body --size 720x1280 --out out/body.png >/dev/null
"${run[@]}" "$avatara" face --avatar "$avatar" --expression joy --out out/joy.png >/dev/null
"${run[@]}" "$avatara" face --avatar "$avatar" --sheet visemes --out out/visemes.png >/dev/null
"${run[@]}" "$avatara" face --avatar "$avatar" --sheet expressions --size 160x160 --out out/expressions.png >/dev/null

echo
echo "pictures:"
for f in face bust body joy visemes expressions; do echo "  $(pwd)/out/$f.png"; done
