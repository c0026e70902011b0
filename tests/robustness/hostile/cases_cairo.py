"""Degenerate groups (issue #12, "Cairo refuses what GL renders"): pattern tiles too small or too
many for a raster, groups under transforms past any usable range, viewports nested until their
scale underflows. Each document puts the degenerate part beside a normal blue square; both
backends must render, draw the square, leave the degenerate part out (no red) and name it in a
"vellum: warning: FILE:LINE:COL: " line when the part was dropped."""

import re
import struct
import zlib

from run_hostile import Case

BLUE = (0, 0, 255, 255)
SVG_OPEN = '<svg xmlns="http://www.w3.org/2000/svg" width="100" height="100">\n'
# The normal shape every document carries, at a known place: (10..40, 10..40).
SQUARE = '<rect x="10" y="10" width="30" height="30" fill="#00f"/>\n'


def read_png_rgba(path):
    """The pixels of an 8-bit RGBA, non-interlaced PNG (what `vellum render` writes) as rows of
    (r, g, b, a) tuples; the PNG filters undone here, so the suite needs no imaging package."""
    with open(path, "rb") as f:
        data = f.read()
    pos, idat, width, height = 8, b"", 0, 0
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            width, height, depth, colour, _, _, interlace = struct.unpack(">IIBBBBB", body)
            assert depth == 8 and colour == 6 and interlace == 0, "not 8-bit RGBA"
        elif kind == b"IDAT":
            idat += body
        pos += 12 + length
    raw = zlib.decompress(idat)
    stride = 4 * width
    rows, prev = [], bytearray(stride)
    for y in range(height):
        kind = raw[y * (stride + 1)]
        line = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - 4] if i >= 4 else 0
            b = prev[i]
            c = prev[i - 4] if i >= 4 else 0
            if kind == 1:
                line[i] = (line[i] + a) & 255
            elif kind == 2:
                line[i] = (line[i] + b) & 255
            elif kind == 3:
                line[i] = (line[i] + (a + b) // 2) & 255
            elif kind == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append([tuple(line[x:x + 4]) for x in range(0, stride, 4)])
        prev = line
    return rows


def check_square(warn_line=None, no_red=True):
    """A check: the blue square is drawn, nothing red is anywhere, and (with `warn_line`) stderr
    has a warning naming that line of the input, FILE:LINE:COL."""

    def check(r):
        if r.rc != 0:
            return None  # judge() already failed it (every case here expects a render)
        rows = read_png_rgba(r.out)
        if rows[25][25] != BLUE:
            return f"the normal square is not drawn: pixel (25, 25) is {rows[25][25]}"
        if no_red:
            for y, row in enumerate(rows):
                for x, p in enumerate(row):
                    if p[0] > 128 and p[3] > 128:
                        return f"the degenerate part drew something: pixel ({x}, {y}) is {p}"
        if warn_line is not None:
            pattern = r"vellum: warning: [^\n]*\.svg:%d:\d+: " % warn_line
            if not re.search(pattern, r.stderr):
                return f"no warning matching {pattern!r}: {r.stderr[-800:]!r}"
        return None

    return check


def nested(open_tag, close_tag, depth, inner):
    return open_tag * depth + inner + close_tag * depth


def cases(ctx):
    out = []

    def doc(name, body, warn_line=None, no_red=True):
        path = ctx.write(name + ".svg", SVG_OPEN + SQUARE + body + "</svg>\n")
        out.append(Case(name, ["render", path, "-o", "{out}"], expect="render",
                        check=check_square(warn_line, no_red)))

    # Tiles far below a pixel, repeated ~1e10 times over the rectangle (Cairo: "out of memory"
    # at 12 MB). The tile content is red: drawn or averaged, it must not cover the canvas red.
    # Line 3 of each document is the degenerate element (line 1 <svg>, line 2 the square).
    pattern = ('<defs><pattern id="p" patternUnits="userSpaceOnUse" width="{w}" height="{w}">'
               '<rect width="{w}" height="{w}" fill="#f00"/></pattern></defs>\n'
               '<rect x="50" y="50" width="40" height="40" fill="url(#p)"/>\n')
    doc("pattern-tiny-tile", pattern.format(w="1e-6"), no_red=False)
    doc("pattern-subnormal-tile", pattern.format(w="1e-40"), no_red=False)
    # Many tiles: a 1e-3 tile over a rectangle scaled up 1e5.
    doc("pattern-many-tiles",
        '<defs><pattern id="q" patternUnits="userSpaceOnUse" width="0.001" height="0.001">'
        '<circle r="0.0004" fill="#f00"/></pattern></defs>\n'
        '<g transform="scale(1e5)"><rect x="0.0005" y="0.0005" width="0.0004" height="0.0004" '
        'fill="url(#q)"/></g>\n', no_red=False)
    # Under scale(1e30) a red square far off the canvas: an ordinary transform (determinant
    # 1e60), drawn, with nothing visible and no warning.
    doc("group-scale-1e30",
        '<g transform="scale(1e30)" opacity="0.5"><rect x="50" y="50" width="40" height="40" '
        'fill="#f00"/></g>\n')
    # Six scale(1e30) deep, 1e180: past a double's determinant. Layers, text and strokes inside.
    doc("group-nested-scale-1e30",
        nested('<g transform="scale(1e30)">', "</g>", 5,
               '<g transform="scale(1e30)" opacity="0.5"><text x="0" y="1" font-size="1" '
               'fill="#f00">x</text><rect width="1" height="1" fill="#f00" stroke="#f00"/></g>')
        + "\n", warn_line=3)
    # 155 nested scale(10): 1e155, whose determinant overflows a double.
    doc("group-155-scale-10",
        nested('<g transform="scale(10)">', "</g>", 155,
               '<rect width="40" height="40" fill="#f00" opacity="0.5"/>') + "\n", warn_line=3)
    # Scaled up and back down: the composed transform is ordinary and must draw (green).
    doc("group-scale-up-and-back",
        '<g transform="scale(1e30)"><g transform="scale(1e-30)">'
        '<rect x="60" y="60" width="20" height="20" fill="#0f0"/></g></g>\n')
    # 90 viewports each scaling by 1/100 (and clipping): 1e-180 per axis, a determinant of
    # 1e-360 that underflows a double.
    doc("nested-viewports",
        nested('<svg width="10" height="10" viewBox="0 0 1000 1000">', "</svg>", 90,
               '<rect width="1e130" height="1e130" fill="#f00" opacity="0.5"/>') + "\n",
        warn_line=3)
    # A mask whose content sits under an unusable transform: the mask covers nothing, so the
    # red square it masks is not drawn. (A clipPath takes no <g>; the reader itself ignores a
    # single transform attribute past its coordinate range.)
    doc("mask-content-degenerate",
        '<mask id="m">' + nested('<g transform="scale(1e30)">', "</g>", 7,
                                 '<rect width="100" height="100" fill="#fff"/>') + '</mask>'
        '<g mask="url(#m)"><rect x="50" y="50" width="40" height="40" fill="#f00"/></g>\n',
        warn_line=3)
    return out
