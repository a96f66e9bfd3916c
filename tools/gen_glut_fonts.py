#!/usr/bin/env python3
"""gen_glut_fonts.py - turns the X11 "misc-fixed" bitmap fonts (public domain; Debian xfonts-base,
/usr/share/fonts/X11/misc/8x13-ISO8859-1.pcf.gz and 9x15-ISO8859-1.pcf.gz) into the C glyph
tables of softgl-glut (src/glut/glut_font_data.c), in the layout glBitmap wants.

Usage: tools/gen_glut_fonts.py [--traditional] [FONTDIR] > src/glut/glut_font_data.c

FONTDIR is the directory holding the PCF files (default /usr/share/fonts/X11/misc). With
--traditional each font is read from FONTDIR/trad--NAME.pcf.gz where that file exists: the copy
Debian's xfonts-traditional builds next to the original (its postinst runs
`update-xfonts-traditional --update`) with some glyphs put back to their pre-ISO 10646 shapes.
The committed table is made WITHOUT it. Measured against freeglut 3.4 (tests/glut_backend fonts
test): xfonts-traditional 1.8.0 has no rules for 8x13 (it is left unchanged) and in 9x15 edits
only ' and `; the quote then matches freeglut but the backquote still does not, so 44 of the 45
differing glyphs would remain (8x13 ' * - B D ` and 29 Latin-1 characters; 9x15 $ * 7 B D E F ` 208)
and the classic bitmap_text test would fail the same (32.39 dB): one glyph is not worth the
extra package.

Each glyph becomes one glBitmap image covering the whole character cell: `advance` pixels wide
(the font's character width, which is also the raster-position move), `height` rows, bottom row
first, each row padded to whole bytes, most significant bit = leftmost pixel (GLUT draws with
GL_UNPACK_LSB_FIRST false and alignment 1). The cell's origin row is `yorig` rows above its bottom
(the font descent), so the baseline lands on the raster position as in freeglut. The cell height
is the font's ascent + descent plus the `extra_top` empty rows freeglut's cells have above the
ascent (measured under Xvfb: freeglut reports height 14 for 8x13 and 16 for 9x15).

Only the PCF tables needed are read: METRICS, BITMAPS, BDF_ENCODINGS and ACCELERATORS.
"""
import gzip
import os
import struct
import sys

PCF_ACCELERATORS = 1 << 1
PCF_METRICS = 1 << 2
PCF_BITMAPS = 1 << 3
PCF_BDF_ENCODINGS = 1 << 5
PCF_BDF_ACCELERATORS = 1 << 8
PCF_COMPRESSED_METRICS = 0x100

# (C name, file, extra empty rows on top of ascent+descent so that the cell height is freeglut's)
FONTS = [("8x13", "8x13-ISO8859-1.pcf.gz", 1), ("9x15", "9x15-ISO8859-1.pcf.gz", 1)]


class Reader:
    """Reads one PCF table; the table's own format word says its byte order."""

    def __init__(self, data, offset):
        self.data = data
        self.pos = offset
        (self.format,) = struct.unpack_from("<i", data, offset)
        self.pos += 4
        self.big = bool(self.format & (1 << 2))

    def i32(self):
        (v,) = struct.unpack_from(">i" if self.big else "<i", self.data, self.pos)
        self.pos += 4
        return v

    def i16(self):
        (v,) = struct.unpack_from(">h" if self.big else "<h", self.data, self.pos)
        self.pos += 2
        return v

    def u8(self):
        v = self.data[self.pos]
        self.pos += 1
        return v


def fail(path, why):
    sys.exit("gen_glut_fonts.py: %s: %s" % (path, why))


def read_pcf(path):
    with gzip.open(path, "rb") as f:
        data = f.read()
    if data[:4] != b"\x01fcp":
        fail(path, "not a PCF file (bad magic)")
    (count,) = struct.unpack_from("<i", data, 4)
    tables = {}
    for i in range(count):
        ttype, _fmt, size, offset = struct.unpack_from("<iiii", data, 8 + 16 * i)
        if offset + 4 > len(data):
            fail(path, "table %d runs past the end of the file" % ttype)
        tables[ttype] = offset
    for need in (PCF_METRICS, PCF_BITMAPS, PCF_BDF_ENCODINGS):
        if need not in tables:
            fail(path, "missing PCF table %d" % need)

    r = Reader(data, tables[PCF_METRICS])
    metrics = []
    if r.format & PCF_COMPRESSED_METRICS:
        n = r.i16()
        for _ in range(n):
            lsb, rsb, width, asc, desc = (r.u8() - 0x80 for _ in range(5))
            metrics.append((lsb, rsb, width, asc, desc))
    else:
        n = r.i32()
        for _ in range(n):
            lsb, rsb, width, asc, desc, _attr = (r.i16() for _ in range(6))
            metrics.append((lsb, rsb, width, asc, desc))

    r = Reader(data, tables[PCF_BITMAPS])
    n = r.i32()
    if n != len(metrics):
        fail(path, "%d bitmaps for %d metrics" % (n, len(metrics)))
    offsets = [r.i32() for _ in range(n)]
    sizes = [r.i32() for _ in range(4)]
    pad = 1 << (r.format & 3)
    msb_bits = bool(r.format & (1 << 3))
    if (r.format >> 4) & 3:
        fail(path, "scan units other than bytes are not supported")
    base = r.pos
    bitmap_bytes = sizes[r.format & 3]

    glyphs = []
    for (lsb, rsb, width, asc, desc), off in zip(metrics, offsets):
        w = rsb - lsb
        stride = ((w + 7) // 8 + pad - 1) // pad * pad
        rows = []
        for y in range(asc + desc):
            start = base + off + y * stride
            if off + (y + 1) * stride > bitmap_bytes:
                fail(path, "glyph bitmap runs past the bitmap table")
            row = []
            for x in range(w):
                byte = data[start + x // 8]
                bit = (byte >> (7 - x % 8)) & 1 if msb_bits else (byte >> (x % 8)) & 1
                row.append(bit)
            rows.append(row)  # top row first
        glyphs.append((lsb, width, asc, desc, rows))

    r = Reader(data, tables[PCF_BDF_ENCODINGS])
    min2, max2, min1, max1, _default = (r.i16() for _ in range(5))
    encoding = {}
    for b1 in range(min1, max1 + 1):
        for b2 in range(min2, max2 + 1):
            idx = r.i16() & 0xFFFF
            if idx != 0xFFFF:
                encoding[(b1 << 8) | b2] = idx

    acc = tables.get(PCF_BDF_ACCELERATORS, tables.get(PCF_ACCELERATORS))
    if acc is None:
        fail(path, "missing accelerator table (font ascent/descent)")
    r = Reader(data, acc)
    r.pos += 8  # noOverlap .. inkMetrics, drawDirection, padding: one byte each
    font_ascent = r.i32()
    font_descent = r.i32()
    return glyphs, encoding, font_ascent, font_descent


def emit(name, path, extra_top, out, traditional):
    glyphs, encoding, ascent, descent = read_pcf(path)
    height = ascent + descent + extra_top
    advance = None
    cells = []
    for c in range(256):
        if c not in encoding:
            cells.append(None)
            continue
        lsb, width, asc, desc, rows = glyphs[encoding[c]]
        if advance is None:
            advance = width
        elif width != advance:
            fail(path, "character %d is %d wide, not %d: not a fixed font" % (c, width, advance))
        # The cell, bottom row first: cell row 0 is `descent` rows below the baseline.
        cell = [[0] * advance for _ in range(height)]
        for y, row in enumerate(rows):
            cy = descent + (asc - 1 - y)  # row y of the glyph counts down from its top
            for x, bit in enumerate(row):
                cx = lsb + x
                if bit and not (0 <= cx < advance and 0 <= cy < height):
                    fail(path, "character %d has ink outside its cell" % c)
                if bit:
                    cell[cy][cx] = 1
        cells.append(cell)
    stride = (advance + 7) // 8
    source = "ISO 8859-1, xfonts-traditional shapes" if traditional else "ISO 8859-1"
    out.write("/* misc-fixed %s (%s): %d x %d cells, baseline %d rows above the bottom. */\n"
              % (name, source, advance, height, descent))
    out.write("static const GLubyte font_%s_bits[256][%d] = {\n" % (name.replace("x", "_"), stride * height))
    for c, cell in enumerate(cells):
        data = []
        if cell is not None:
            for row in cell:
                for b in range(stride):
                    byte = 0
                    for x in range(8):
                        px = b * 8 + x
                        if px < advance and row[px]:
                            byte |= 0x80 >> x
                    data.append(byte)
        else:
            data = [0] * (stride * height)
        label = ("'%s'" % chr(c)) if 32 < c < 127 and chr(c) not in "'\\" else "%d" % c
        out.write("    {%s}, /* %s */\n" % (", ".join("0x%02x" % v for v in data), label))
    out.write("};\n")
    sym = name.replace("x", "_")
    out.write("const sgl_glut_font sgl_glut_font_%s = {%d, %d, %d, %d, %d, &font_%s_bits[0][0]};\n\n"
              % (sym, advance, height, 0, descent, stride * height, sym))


def main():
    args = sys.argv[1:]
    traditional = "--traditional" in args
    args = [a for a in args if a != "--traditional"]
    if len(args) > 1 or any(a.startswith("-") for a in args):
        sys.exit("usage: gen_glut_fonts.py [--traditional] [FONTDIR]")
    fontdir = args[0] if args else "/usr/share/fonts/X11/misc"
    out = sys.stdout
    out.write("/* glut_font_data.c - glyph bitmaps of the 8x13 and 9x15 GLUT fonts, generated by\n"
              " * tools/gen_glut_fonts.py from the public-domain X11 misc-fixed fonts (xfonts-base).\n"
              " * Do not edit: rerun the script. */\n")
    out.write('#include "glut_font.h"\n\n')
    for name, fname, extra in FONTS:
        path = os.path.join(fontdir, fname)
        trad = os.path.join(fontdir, "trad--" + fname)
        use_trad = traditional and os.path.exists(trad)
        emit(name, trad if use_trad else path, extra, out, use_trad)


if __name__ == "__main__":
    main()
