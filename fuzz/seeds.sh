#!/usr/bin/env bash
# Seed corpora for the fuzz targets, from the repository's samples and the system's captures:
#   fuzz/seeds.sh OUTDIR AVATARA_BINARY
# Targets whose first byte picks a kind get one seed per kind, the byte prepended.
set -euo pipefail
out=$1
avatara=$2
root=$(cd "$(dirname "$0")/.." && pwd)
samples="$root/samples"
rm -rf "$out"
mkdir -p "$out"/{bvh,face,script,control_protocol,description,motion_database,eaf}

with_kind() {  # with_kind BYTE FILE OUT
  { printf "\\x$(printf %02x "$1")"; cat "$2"; } > "$3"
}

# The captures cut to their first 20 frames: the fuzzer mutates structure, not megabytes.
for f in /usr/share/assimp/models/BVH/*.bvh; do
  awk 'BEGIN { n = -1 } /^Frames:/ { print "Frames: 20"; next } /^Frame Time:/ { print; n = 0; next }
       n < 0 { print; next } n < 20 { print; n++ }' "$f" > "$out/bvh/$(basename "$f")"
done
face="$samples/avatars/makehuman/face"
with_kind 0 "$face/muscles.xml" "$out/face/muscles"
with_kind 1 "$face/action_units.xml" "$out/face/action_units"
with_kind 2 "$face/expressions.xml" "$out/face/expressions"
with_kind 3 "$face/visemes.xml" "$out/face/visemes"
for f in "$samples"/scripts/*; do cp "$f" "$out/script/"; done
# BML as other realizers write it (tests/data/bml), each file a seed.
for f in "$samples"/../tests/data/bml/*; do [ "$(basename "$f")" = expected.xml ] || cp "$f" "$out/script/bml-$(basename "$f")"; done
printf 'eHello, and welcome! Is this the form you need?' > "$out/script/text-en"
printf 'z你好，我不知道。今天是2024年5月3日，一共35元。' > "$out/script/text-zh"
with_kind 0 "$samples/avatars/makehuman/avatar.xml" "$out/description/avatar"
with_kind 1 "$samples/skeletons/biped.xml" "$out/description/biped"
for f in "$samples"/motions/*.xml; do with_kind 2 "$f" "$out/description/clip-$(basename "$f" .xml)"; done
with_kind 3 "$samples/speech/phonemes_en.xml" "$out/description/phonemes-en"
with_kind 3 "$samples/speech/phonemes_zh.xml" "$out/description/phonemes-zh"
with_kind 4 "$samples/speech/behaviour_rules_en.xml" "$out/description/rules-en"
with_kind 4 "$samples/speech/behaviour_rules_zh.xml" "$out/description/rules-zh"
# Without its TTS stage: the target makes pipelines, it does not speak.
grep -v 'name="tts"' "$samples/pipeline/default.xml" > "$out/pipeline.xml"
with_kind 5 "$out/pipeline.xml" "$out/description/pipeline"
rm "$out/pipeline.xml"
cp "$root"/tests/fixtures/*.eaf "$out/eaf/"

# A schedule and a small motion database, made by Avatara itself.
avatar="$samples/avatars/makehuman/avatar.xml"
"$avatara" schedule --avatar "$avatar" --script "$samples/scripts/welcome.xml" --out "$out/control_protocol/welcome.xml" >/dev/null 2>&1
db="$out/motion_database/small.db"
"$avatara" db init "$db" --avatar "$avatar" >/dev/null
"$avatara" db import "$db" "$samples/motions/wave.xml" "$samples/motions/nod.xml" "$samples/motions/offer.xml" >/dev/null 2>&1
"$avatara" db build-graph "$db" >/dev/null 2>&1
"$avatara" db check "$db" >/dev/null
rm -f "$db-wal" "$db-shm"
