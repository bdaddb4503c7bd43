#!/usr/bin/env sh
# Renders a rustdoc page the way a reader sees it, whole: builds the docs of a crate (or takes a
# doc directory already built), measures the page's full height in headless Chromium and takes
# screenshots of all of it, in tiles where it is taller than the 16 384 px a Chromium screenshot
# can hold. Offline, no scripts of the page needed: a chain's equations are MathML, which the
# browser renders natively.
#
#   scripts/doc-screenshot.sh [-p PACKAGE | -e EXAMPLE | -d DOC_DIR] [-c CRATE] [-o OUT_DIR] [-w WIDTH] [ITEM]
#
#   -p PACKAGE   `cargo doc --no-deps -p PACKAGE` (`transflex`, `transflex-runtime`, ...)
#   -e EXAMPLE   `cargo doc --no-deps --example EXAMPLE`; the default, with `manipulators` (the
#                two-link arm E = 70e9, rho = 2700, A = 1e-4, l = 1.0 and 0.6, and a damped
#                three-link arm)
#   -d DOC_DIR   a crate's doc directory already built (`target/doc/transflex_runtime`): no build
#   -c CRATE     the crate's directory under the doc root, where it is not the package's or the
#                example's name with `-` spelled `_` (a `[lib] name`)
#   -o OUT_DIR   where the screenshots go; default `target/doc-screenshot`
#   -w WIDTH     the window's width in px; default 1400
#   ITEM         the page: a struct's name (`TwoLink`, the default: `struct.TwoLink.html`), an
#                item as rustdoc names its file (`enum.Error`, `trait.Real`), `index` for the
#                crate's front page, or a path in the doc directory (`traits/struct.Coefficients`,
#                `all.html`)
#
# A page up to 16 384 px tall is one PNG, OUT_DIR/<ITEM>.png; a taller one is tiles of equal
# height, OUT_DIR/<ITEM>-1.png, -2.png, ... from the top (a `/` of ITEM becomes `-`). The script
# prints each file it writes. A math font (fonts-stix, fonts-lmodern or DejaVu Math TeX Gyre)
# makes the brackets around matrices and long sums stretch. Chromium: apt-get install chromium.
#
# Examples:
#   scripts/doc-screenshot.sh                                   # the manipulators' TwoLink
#   scripts/doc-screenshot.sh ThreeLink                         # a page of several tiles
#   scripts/doc-screenshot.sh -p transflex-runtime enum.Error
#   scripts/doc-screenshot.sh -d target/doc/transflex index
set -eu
usage() {
    awk 'NR > 1 && /^#/ { sub(/^# ?/, ""); print; next } NR > 1 { exit }' "$0" >&2
    exit 2
}
root=$(cd "$(dirname "$0")/.." && pwd)
package='' example='' doc_dir='' crate='' out='' width=1400
while getopts 'p:e:d:c:o:w:h' option; do
    case $option in
        p) package=$OPTARG ;;
        e) example=$OPTARG ;;
        d) doc_dir=$OPTARG ;;
        c) crate=$OPTARG ;;
        o) out=$OPTARG ;;
        w) width=$OPTARG ;;
        *) usage ;;
    esac
done
shift $((OPTIND - 1))
[ $# -le 1 ] || usage
item=${1:-TwoLink}
sources=0
for given in "$package" "$example" "$doc_dir"; do
    [ -z "$given" ] || sources=$((sources + 1))
done
[ "$sources" -le 1 ] || { echo "give one of -p, -e and -d" >&2; usage; }
[ "$sources" -eq 1 ] || example=manipulators
case $width in
    '' | *[!0-9]*) echo "the width is a number of px, got '$width'" >&2; exit 2 ;;
esac

browser=$(command -v chromium || command -v chromium-browser || command -v google-chrome || true)
if [ -z "$browser" ]; then
    echo "no Chromium found: apt-get update && apt-get install -y chromium" >&2
    exit 1
fi

# The crate's doc directory, built unless given.
docs=${CARGO_TARGET_DIR:-$root/target}/doc
if [ -n "$doc_dir" ]; then
    dir=$(cd "$doc_dir" && pwd)
elif [ -n "$package" ]; then
    (cd "$root" && cargo doc --no-deps -p "$package")
    dir=$docs/${crate:-$(printf '%s' "$package" | tr - _)}
else
    (cd "$root" && cargo doc --no-deps --example "$example")
    dir=$docs/${crate:-$(printf '%s' "$example" | tr - _)}
fi

# The page's file: a path as given, `kind.Name` with `.html`, `index`, or a struct's name.
case $item in
    */*) sub=${item%/*}/ name=${item##*/} ;;
    *) sub='' name=$item ;;
esac
case $name in
    *.html) file=$name ;;
    index) file=index.html ;;
    *.*) file=$name.html ;;
    *) file=struct.$name.html ;;
esac
page=$dir/$sub$file
if [ ! -f "$page" ]; then
    echo "no page $page; the crate's pages:" >&2
    (cd "$dir" && find . -name '*.html' | sed 's|^\./||' | sort | head -40) >&2
    exit 1
fi
stem=$(printf '%s' "$sub$file" | sed 's|\.html$||; s|^struct\.||; s|/struct\.|/|; s|/|-|g')
out=${out:-$root/target/doc-screenshot}
mkdir -p "$out"
out=$(cd "$out" && pwd)

# A file URL of the page (percent-encoded where a path's characters would end or bend it).
url=file://$(printf '%s' "$page" | sed 's/%/%25/g; s/ /%20/g; s/#/%23/g; s/?/%3F/g; s/"/%22/g')

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# Every run in a fresh profile, offline, and allowed to read the framed page's file (for its
# height).
browse() {
    rm -rf "$work/profile"
    "$browser" --headless --no-sandbox --disable-gpu --disable-quic --no-first-run \
        --disable-background-networking --disable-component-update --disable-sync \
        --user-data-dir="$work/profile" --allow-file-access-from-files --hide-scrollbars \
        --virtual-time-budget=20000 "$@" 2>"$work/chromium.log" || {
        cat "$work/chromium.log" >&2
        exit 1
    }
}

# The height: the page framed at the screenshots' width, measured once its fonts have loaded.
cat >"$work/measure.html" <<EOF
<!doctype html><html><body style="margin:0">
<pre id="height">pending</pre>
<iframe id="page" src="$url" style="border:0;width:${width}px;height:1000px"></iframe>
<script>
const frame = document.getElementById('page');
frame.addEventListener('load', () => {
  const doc = frame.contentDocument;
  const done = () => {
    document.getElementById('height').textContent = String(doc.documentElement.scrollHeight);
  };
  (doc.fonts ? doc.fonts.ready : Promise.resolve()).then(done, done);
});
</script></body></html>
EOF
browse --dump-dom "file://$work/measure.html" >"$work/measured.html"
height=$(sed -n 's/.*<pre id="height">\([0-9][0-9]*\)<\/pre>.*/\1/p' "$work/measured.html")
if [ -z "$height" ] || [ "$height" -le 0 ]; then
    echo "could not measure the height of $page" >&2
    cat "$work/chromium.log" >&2
    exit 1
fi

# The tiles: the whole page framed at its full height, shifted up by each tile's offset, in a
# window of the tile's height.
limit=16384
tiles=$(((height + limit - 1) / limit))
tile=$(((height + tiles - 1) / tiles))
rm -f "$out/$stem.png" "$out/$stem"-[0-9]*.png
k=1
while [ "$k" -le "$tiles" ]; do
    top=$(((k - 1) * tile))
    rows=$((height - top < tile ? height - top : tile))
    if [ "$tiles" -eq 1 ]; then shot=$out/$stem.png; else shot=$out/$stem-$k.png; fi
    cat >"$work/tile.html" <<EOF
<!doctype html><html><head><style>html, body { margin: 0; overflow: hidden }</style></head><body>
<iframe src="$url" scrolling="no"
  style="position:absolute;left:0;top:-${top}px;border:0;width:${width}px;height:${height}px"></iframe>
</body></html>
EOF
    browse --window-size="$width,$rows" --screenshot="$shot" "file://$work/tile.html"
    echo "$shot"
    k=$((k + 1))
done
echo "$page: $height px at $width px wide, $tiles tile(s)" >&2
