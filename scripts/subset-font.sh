#!/usr/bin/env bash
# Make the explorer's embedded CJK font: a WOFF2 subset of WenQuanYi Micro Hei (Debian's
# fonts-wqy-microhei, Apache-2.0) with exactly the CJK characters the page can show, so that
# 板凳龙, 龙头 and the bench names (第k节龙身, 龙尾, 龙尾（后）) read on a machine without
# a CJK font. The characters are gathered from the page's files and from the source of the
# bench names; the list goes beside the font, where a test checks it against what the page
# and the API can show.
#
#   scripts/subset-font.sh            # writes crates/dragon-serve/src/page/fonts/
#
# Needs the Debian package (apt-get install -y fonts-wqy-microhei) and python3; fontTools
# and brotli come from PyPI into a virtual environment under target/.
set -euo pipefail
cd "$(dirname "$0")/.."

source_font=/usr/share/fonts/truetype/wqy/wqy-microhei.ttc
out_dir=crates/dragon-serve/src/page/fonts
venv=target/font-venv
[ -f "$source_font" ] || { echo "subset-font.sh: $source_font is missing (apt-get install -y fonts-wqy-microhei)" >&2; exit 2; }
if [ ! -x "$venv/bin/pyftsubset" ]; then
  python3 -m venv "$venv"
  "$venv/bin/pip" install --quiet fonttools brotli
fi
mkdir -p "$out_dir"

# Every CJK character (CJK symbols and ideographs, full-width forms) in the page and in the
# names of benches and handles; one a line, sorted, so the list diffs well.
python3 - crates/dragon-serve/src/page/index.html crates/dragon-serve/src/page/app.js \
  crates/dragon-serve/src/page/app.css crates/dragon-core/src/dragon.rs \
  >"$out_dir/cjk-subset.txt" <<'PY'
import sys
def cjk(c):
    n = ord(c)
    return 0x2E80 <= n <= 0x9FFF or 0xF900 <= n <= 0xFAFF or 0xFF00 <= n <= 0xFFEF
chars = set()
for path in sys.argv[1:]:
    chars.update(c for c in open(path, encoding="utf-8").read() if cjk(c))
print("\n".join(sorted(chars)))
PY

# Face 0 of the collection is the proportional Micro Hei (face 1 is the monospaced one). The
# name table is kept whole, since it carries the copyright and licence.
"$venv/bin/pyftsubset" "$source_font" --font-number=0 \
  --text-file="$out_dir/cjk-subset.txt" --flavor=woff2 --no-hinting --desubroutinize \
  --name-IDs='*' --name-languages='*' --layout-features='*' \
  --output-file="$out_dir/wqy-microhei-subset.woff2"
echo "subset-font.sh: $(wc -l <"$out_dir/cjk-subset.txt") characters," \
  "$(stat -c %s "$out_dir/wqy-microhei-subset.woff2") bytes in $out_dir/wqy-microhei-subset.woff2" >&2
