#!/usr/bin/env sh
# Renders the rustdoc page of a chain the way a reviewer sees it: `cargo doc` on the
# `manipulators` example (the two-link arm E = 70e9, rho = 2700, A = 1e-4, l = 1.0 and 0.6, and a
# damped three-link arm), then a screenshot of the struct's page in headless Chromium (offline,
# no scripts needed: the equations are MathML, which the browser renders natively).
#
#   scripts/doc-screenshot.sh [Struct] [out.png] [height]
#
# Struct defaults to TwoLink, out.png to target/doc-screenshot/<Struct>.png, height to 9000 px (the
# whole TwoLink page, its coupled system and parameter table included)
# (Chromium caps a screenshot at 16384 px). A math font (fonts-stix, fonts-lmodern or DejaVu Math
# TeX Gyre) makes the brackets around matrices and long sums stretch.
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
name=${1:-TwoLink}
out=${2:-$root/target/doc-screenshot/$name.png}
height=${3:-9000}
browser=$(command -v chromium || command -v chromium-browser || command -v google-chrome || true)
if [ -z "$browser" ]; then
    echo "no Chromium found: apt-get update && apt-get install -y chromium" >&2
    exit 1
fi
cd "$root"
cargo doc --no-deps --example manipulators
page=${CARGO_TARGET_DIR:-$root/target}/doc/manipulators/struct.$name.html
mkdir -p "$(dirname "$out")"
profile=$(mktemp -d)
trap 'rm -rf "$profile"' EXIT
"$browser" --headless --no-sandbox --disable-gpu --disable-quic --no-first-run \
    --disable-background-networking --disable-component-update --disable-sync \
    --user-data-dir="$profile" --window-size=1400,"$height" --screenshot="$out" "file://$page"
echo "$out"
