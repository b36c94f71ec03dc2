#!/usr/bin/env bash
# Makes the frames of docs/GALLERY.md: each is the last frame of the command written beside it
# there. Usage: tools/make_gallery.sh BUILD/formflight   (from anywhere in the repository)
set -euo pipefail
formflight=$(realpath "${1:?usage: $0 BUILD/formflight}")
cd "$(dirname "$0")/.."
out=docs/gallery
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
last_frame() {  # NAME: the last PNG the command wrote into $work/NAME becomes docs/gallery/NAME.png
  cp "$(ls "$work/$1"/frame_*.png | tail -n 1)" "$out/$1.png"
}
render() {  # NAME ARGS...: formflight render ARGS into $work/NAME
  local name=$1
  shift
  "$formflight" render "$@" --out "$work/$name" --quiet --force
  last_frame "$name"
}
replay() {  # NAME: formflight replay docs/gallery/NAME.replay
  "$formflight" replay "$out/$1.replay" --out "$work/$1" --quiet --force
  last_frame "$1"
}
render tandem_formation assets/scenarios/tandem.toml --size 960x540 --frames 60 --time-per-frame 5
replay formation_day
replay earth_day
replay earth_night
replay ground_tracks
render tandem_earth assets/scenarios/tandem.toml --size 960x540 --frames 40 --time-per-frame 16.7 --camera earth
render triangle_split assets/scenarios/triangle.toml --size 960x540 --frames 60 --time-per-frame 5 --layout split
render triangle_barycentre assets/scenarios/triangle.toml --size 960x540 --frames 60 --time-per-frame 5 \
  --layout split --hill-centre barycentre --camera earth
render cluster6 assets/scenarios/cluster6.toml --size 960x540 --frames 40 --time-per-frame 5 --camera earth
render j2_1e7x assets/scenarios/tandem_j2.toml --size 960x540 --frames 30 --speed 1e7 --camera earth
render attractive assets/scenarios/tandem_attractive.toml --size 960x540 --frames 60 --time-per-frame 5
render small_320x180 assets/scenarios/triangle.toml --size 320x180 --frames 60 --time-per-frame 5 --camera earth
render readme assets/scenarios/tandem.toml --size 960x540 --frames 40 --time-per-frame 16.7 --camera earth \
  --no-overlay
# A 3840x2160 frame, and its middle quarter at full resolution (the formation, its labels and
# the trails as they are drawn at 4K).
render frame_4k assets/scenarios/triangle.toml --size 3840x2160 --frames 20 --time-per-frame 5
python3 tools/png_crop.py "$out/frame_4k.png" 960 540 1920 1080 "$out/crop_4k.png"
rm "$out/frame_4k.png"
