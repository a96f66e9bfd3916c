#!/bin/sh
# font_data_test.sh SRCDIR - the committed glyph tables are what tools/gen_glut_fonts.py makes
# from the installed misc-fixed fonts (so the converter works and nobody edited the table by
# hand). Exit 77 when python3 or the fonts (Debian xfonts-base) are missing.
set -u
src=$1
command -v python3 >/dev/null 2>&1 || { echo "SKIP: python3 not installed"; exit 77; }
[ -f /usr/share/fonts/X11/misc/8x13-ISO8859-1.pcf.gz ] || { echo "SKIP: xfonts-base not installed"; exit 77; }
python3 "$src/tools/gen_glut_fonts.py" | cmp - "$src/src/glut/glut_font_data.c" ||
    { echo "FAIL: src/glut/glut_font_data.c differs from the generator's output"; exit 1; }
echo "font data: generated table matches"
