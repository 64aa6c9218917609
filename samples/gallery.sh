#!/usr/bin/env bash
# Regenerates every picture of the README's Gallery into samples/gallery/ with build/svgen (lavapipe
# when no GPU is there) and oiiotool (openimageio-tools) for the contact sheets. One function per
# picture; main lists them, so another picture is one more function and one more line.
#   bash samples/gallery.sh            (from the repository root, after building)
set -euo pipefail
cd "$(dirname "$0")/.."
SVGEN=${SVGEN:-build/svgen}
OUT=samples/gallery
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
mkdir -p "$OUT"

# Three coloured lights over the showcase scene: a warm and a cool point light, a green sun.
LIGHTS="--light point:2.5,4,1.5@0.8,0.45,0.2 --light point:-2.5,3.5,2@0.2,0.4,0.8 --light dir:0.3,-1,-0.4@0.25,0.55,0.25"
VIEW="--width 480 --height 360"

render() { "$SVGEN" render "$@" > /dev/null; }

# Every sample scene (samples/scenes/*.gltf, the builtin: scenes written out) under the three lights.
scenes() {
    local tiles=()
    for scene in samples/scenes/*.gltf; do
        local name
        name=$(basename "$scene" .gltf)
        render "$scene" $LIGHTS --width 240 --height 180 --out "$TMP/$name.png"
        tiles+=("$TMP/$name.png")
    done
    oiiotool "${tiles[@]}" --mosaic 5x2 -o "$OUT/scenes.png"
}

# The shadow volumes of the three lights, translucent in each light's colour.
volumes() { render builtin:default $LIGHTS $VIEW --show volumes --out "$OUT/volumes.png"; }

# How many volumes each visible point lies in, all lights summed.
counts() { render builtin:default $LIGHTS $VIEW --show counts --out "$OUT/counts.png"; }

# Hard shadows beside the soft approximation: each point light a cluster of 8.
area_light() {
    local soft="--light point:2.5,4,1.5 --light point:-2.5,3.5,2"
    render builtin:default $soft $VIEW --out "$TMP/hard.png"
    render builtin:default $soft $VIEW --area-light 8 --area-radius 0.35 --out "$TMP/soft.png"
    oiiotool "$TMP/hard.png" "$TMP/soft.png" --mosaic 2x1 -o "$OUT/area-light.png"
}

# Animated glTF as contact sheets: the node-animated orbit scene with its volumes shown, and the
# skinned tube folding through itself, eight frames each (svgen animate, deformed on the GPU).
animation() {
    "$SVGEN" animate samples/scenes/orbit.gltf $LIGHTS --width 240 --height 180 --fps 2 --frames 8 --show volumes \
        --out "$TMP/orbit_%d.png" > /dev/null
    oiiotool "$TMP"/orbit_{0..7}.png --mosaic 4x2 -o "$OUT/animation-orbit.png"
    "$SVGEN" animate samples/scenes/fold.gltf $LIGHTS --width 240 --height 180 --fps 3.5 --frames 8 \
        --out "$TMP/fold_%d.png" > /dev/null
    oiiotool "$TMP"/fold_{0..7}.png --mosaic 4x2 -o "$OUT/animation-fold.png"
}

main() {
    scenes
    animation
    volumes
    counts
    area_light
    ls -l "$OUT"
}

main "$@"
