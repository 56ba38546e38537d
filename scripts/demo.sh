#!/usr/bin/env bash
# The main job on the bundled sample: describe the MakeHuman avatar, then render its face,
# bust and body offscreen (under Xvfb when there is no display), then its muscle face: joy, and
# contact sheets of the 20 visemes and of the expressions, the body playing captured motion, and
# the avatar speaking English and Mandarin, the motion database, the editor, the glTF export
# in three.js, and the live-help page in Chromium, into out/.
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
# Its levels of detail (OpenMesh decimation to 50, 25 and 10 % of the triangles), face and body.
"${run[@]}" "$avatara" render --avatar "$avatar" --levels --size 400x500 --out out/lod.png >/dev/null
"${run[@]}" "$avatara" face --avatar "$avatar" --sheet visemes --out out/visemes.png >/dev/null
"${run[@]}" "$avatara" face --avatar "$avatar" --sheet expressions --size 160x160 --out out/expressions.png >/dev/null
# The body performing motion capture from assimp-testmodels (found through the data search
# path): CMU's walk and a boxing guard.
"${run[@]}" "$avatara" play --avatar "$avatar" --clip BVH/01_01.bvh --to 6 --out out/walk.mp4 >/dev/null
"${run[@]}" "$avatara" play --avatar "$avatar" --clip BVH/Boxing_Toes.bvh --from 2 --to 8 --out out/boxing.mp4 >/dev/null
# Speech: espeak-ng's English and Mandarin voices (Chinese characters read as tone-numbered pinyin),
# lips on their phonemes.
"${run[@]}" "$avatara" say --avatar "$avatar" --lang en --out out/hello-en.mp4 \
  --text "Hello, I am Avatara. Bob met Pam by the pub, and we talked about maps." >/dev/null
"${run[@]}" "$avatara" say --avatar "$avatar" --lang zh --out out/hello-zh.mp4 \
  --text "你好，我是阿瓦塔拉。爸爸和妈妈都很好。" >/dev/null
# A real recording (Allison Smith's voice prompt from Debian's asterisk-core-sounds-en-wav)
# lip-synced from its transcript: the lips close for the b, p and m of "but", "mail box",
# "accept", "more messages".
"${run[@]}" "$avatara" say --avatar "$avatar" --audio /usr/share/asterisk/sounds/en_US_f_Allison/vm-mailboxfull.wav \
  --transcript "Sorry, but the user's mail box can't accept more messages." --out out/recorded.mp4 >/dev/null
# A tagged script through the whole pipeline: gestures, expressions and nods on their words.
"${run[@]}" "$avatara" say --avatar "$avatar" --script samples/scripts/welcome.xml --view bust --out out/welcome.mp4 \
  --schedule out/welcome-schedule.xml --metrics out/welcome-metrics.json >/dev/null
# The motion database: authored conversational gestures and the CMU captures, cut into units,
# annotated, joined by a transition graph; then a sentence whose greeting and offer (and the
# pointing at "you") are spliced from it, each stroke on its word.
rm -f out/gestures.db out/gestures.db-wal out/gestures.db-shm
"$avatara" db init out/gestures.db --avatar "$avatar" >/dev/null
"$avatara" db import out/gestures.db samples/motions/*.xml BVH/01_01.bvh BVH/Boxing_Toes.bvh >/dev/null
"$avatara" db build-graph out/gestures.db >/dev/null
"$avatara" db check out/gestures.db
"${run[@]}" "$avatara" say --avatar "$avatar" --motion-db out/gestures.db --view body --size 480x640 --out out/gestures.mp4 \
  --text "Hello, and welcome! Here is the form you need." >/dev/null
# Every sample gesture at its stroke, on one sheet (the README's picture).
"${run[@]}" "$avatara" say --avatar "$avatar" --motion-db out/gestures.db --script samples/scripts/gestures.xml \
  --view body --size 330x440 --strokes out/gestures.png >/dev/null
# The editor as an animator opens it: zygomatic major selected, its gizmo, its influence on
# the face, contracted to a smile.
"${run[@]}" "$build/editor/avatara-editor" "$avatar" --screenshot out/editor.png \
  --select zygomatic_major_left --contraction 0.7
# The unit database in the editor: the wave on the annotation timeline at its stroke, and the
# sentence above previewed with its tracks and the gestures spliced from the database.
"${run[@]}" "$build/editor/avatara-editor" "$avatar" --screenshot out/editor-timeline.png \
  --motion-db out/gestures.db --annotate wave --view body
"${run[@]}" "$build/editor/avatara-editor" "$avatar" --screenshot out/editor-preview.png \
  --motion-db out/gestures.db --view body --at 0.3 --say "Hello, and welcome! Here is the form you need."

# The avatar as one package with its motion database, and what it holds.
"$avatara" export --avatar "$avatar" --motion-db out/gestures.db --out out/sample.avatara >/dev/null
"$avatara" info --avatar out/sample.avatara | tail -n 18
# The export: glTF 2.0 with the face as morph targets, shown by three.js in Chromium beside
# Avatara's own render of the same expression from the same camera; then a sentence with its
# gestures as the file's animation (hello.glb, hello.wav, hello.json), played by three.js and
# pictured mid-sentence beside Avatara's own frame of the same moment.
"$avatara" export --avatar "$avatar" --out out/sample.glb
"${run[@]}" "$avatara" face --avatar "$avatar" --expression smile_open --size 640x640 --out out/export-smile-avatara.png \
  --camera-out out/export-smile-camera.json >/dev/null
sentence="Hello, and welcome! Here is the form you need."
"$avatara" export --avatar "$avatar" --motion-db out/gestures.db --out out/hello.glb --text "$sentence" >/dev/null
"${run[@]}" "$avatara" say --avatar "$avatar" --motion-db out/gestures.db --text "$sentence" --view body --size 480x640 \
  --snapshot out/export-avatara.png --at 1.2 --camera-out out/export-camera.json >/dev/null
cat >out/export-browser-job.json <<EOF
{"file": "$(pwd)/out/hello.glb", "width": 480, "height": 640, "background": [0.23, 0.25, 0.28],
 "cameraFile": "$(pwd)/out/export-camera.json", "shots": [{"out": "$(pwd)/out/browser.png", "time": 1.2}]}
EOF
node tests/web/screenshot.mjs out/export-browser-job.json >/dev/null
cat >out/export-smile-job.json <<EOF
{"file": "$(pwd)/out/sample.glb", "width": 640, "height": 640, "background": [0.23, 0.25, 0.28],
 "cameraFile": "$(pwd)/out/export-smile-camera.json",
 "shots": [{"out": "$(pwd)/out/export-smile-browser.png", "weights": {"avatara_expression_smile_open": 1}}]}
EOF
node tests/web/screenshot.mjs out/export-smile-job.json >/dev/null
# VRM 1.0: bound in a T-pose, read by @pixiv/three-vrm, smiling through its "happy" preset.
"$avatara" export --avatar "$avatar" --out out/sample.vrm >/dev/null
cat >out/export-vrm-job.json <<EOF
{"file": "$(pwd)/out/sample.vrm", "vrm": true, "width": 640, "height": 480, "background": [0.23, 0.25, 0.28],
 "camera": {"eye": [0, 0.95, 3.6], "target": [0, 0.85, 0], "fov": 30, "near": 0.1, "far": 20},
 "shots": [{"out": "$(pwd)/out/vrm.png", "expressions": {"happy": 1}}]}
EOF
node tests/web/screenshot.mjs out/export-vrm-job.json >/dev/null
ffmpeg -loglevel error -y -i out/export-avatara.png -i out/browser.png -filter_complex hstack=2 out/export-compare.png
ffmpeg -loglevel error -y -i out/export-smile-avatara.png -i out/export-smile-browser.png -filter_complex hstack=2 out/export-smile.png

# The live-help service on a free port with the packaged avatar (its gestures from the package's
# motion database), visited by Chromium: a greeting, two typed questions, the page caught
# mid-answer with its transcript. The server is stopped when the demo ends, however it ends.
"$build/apps/live-help/avatara-live-help" --avatar out/sample.avatara --port 0 >out/live-help.log 2>&1 &
server=$!
trap 'kill $server 2>/dev/null || true' EXIT
for _ in $(seq 1 240); do grep -q "serving http://" out/live-help.log && break; sleep 0.5; done
url=$(grep -o "http://127.0.0.1:[0-9]*/" out/live-help.log | head -n 1)
[[ -n $url ]] || { echo "the live-help server did not start:"; cat out/live-help.log; exit 1; }
cat >out/live-help-job.json <<JOB
{"url": "$url", "width": 1100, "height": 640, "screenshot": "$(pwd)/out/live-help.png",
 "questions": [{"type": "Can I renew my books?"}, {"type": "Actually, where are the toilets?"}],
 "screenshotQuestion": "And when are you open on Sunday?"}
JOB
node tests/web/live-help.mjs out/live-help-job.json >out/live-help.json
kill $server 2>/dev/null || true

echo
echo "pictures:"
for f in face bust body joy visemes expressions gestures editor editor-timeline editor-preview browser export-compare export-smile vrm live-help; do
  echo "  $(pwd)/out/$f.png"
done

echo "videos:"
for f in walk boxing hello-en hello-zh welcome gestures; do echo "  $(pwd)/out/$f.mp4"; done
echo "schedule and its per-frame measures:"
echo "  $(pwd)/out/welcome-schedule.xml"
echo "  $(pwd)/out/welcome-metrics.json"
echo "motion database:"
echo "  $(pwd)/out/gestures.db"
echo "exports (the package; glTF 2.0, VRM 1.0; the sentence's animation with its speech and timings):"
for f in sample.avatara sample.glb sample.vrm hello.glb hello.wav hello.json; do echo "  $(pwd)/out/$f"; done
echo "the live-help service (then open http://127.0.0.1:8080/; Ctrl-C stops it):"
echo "  $avatara live-help --avatar out/sample.avatara --port 8080"
