"""Decoder bombs: raster images whose headers declare far more pixels than their files hold,
alone, many to a document, in data: URIs and in files next to the document. Each must end as
a render (the image decoded at its drawn size, or left out with a diagnostic when the
document's decoded-pixel budget cannot hold it) or a clean error, never an allocation of
gigabytes. The files are written here (Python's zlib and struct; a minimal baseline JPEG
encoder below), never committed."""

import base64
import struct
import zlib

from run_hostile import Case


# --------------------------------------------------------------------------------------------
# PNG


def png_chunk(kind: bytes, data: bytes) -> bytes:
    return (struct.pack(">I", len(data)) + kind + data +
            struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF))


def png_1bit(width: int, height: int, interlaced: bool = False) -> bytes:
    """A valid greyscale 1-bit PNG of zeros: 16384² compresses to ~33 KB. Interlaced files get
    a header only (their pixel data would need the Adam7 layout); decoders refuse them from the
    header before reading it."""
    ihdr = struct.pack(">IIBBBBB", width, height, 1, 0, 0, 0, 1 if interlaced else 0)
    row = b"\x00" * (1 + (width + 7) // 8)
    z = zlib.compressobj(9)
    data = b"".join(z.compress(row) for _ in range(height)) + z.flush()
    return (b"\x89PNG\r\n\x1a\n" + png_chunk(b"IHDR", ihdr) + png_chunk(b"IDAT", data) +
            png_chunk(b"IEND", b""))


def png_header_only(width: int, height: int) -> bytes:
    """IHDR and IEND only: 57 bytes declaring any size."""
    ihdr = struct.pack(">IIBBBBB", width, height, 8, 6, 0, 0, 0)
    return (b"\x89PNG\r\n\x1a\n" + png_chunk(b"IHDR", ihdr) + png_chunk(b"IDAT", b"") +
            png_chunk(b"IEND", b""))


# --------------------------------------------------------------------------------------------
# JPEG: a greyscale baseline (or progressive) file with one-symbol Huffman tables, so every
# 8×8 block of a flat image is two zero bits ("DC difference 0", "end of block").


def jpeg_segment(marker: int, data: bytes) -> bytes:
    return struct.pack(">BBH", 0xFF, marker, len(data) + 2) + data


def jpeg_flat(width: int, height: int, progressive: bool = False, data: bool = True) -> bytes:
    dqt = jpeg_segment(0xDB, b"\x00" + b"\x01" * 64)
    sof = jpeg_segment(0xC2 if progressive else 0xC0,
                       struct.pack(">BHHB", 8, height, width, 1) + b"\x01\x11\x00")
    one_code = bytes([1] + [0] * 15) + b"\x00"  # one symbol (0), code length 1
    dht = jpeg_segment(0xC4, b"\x00" + one_code) + jpeg_segment(0xC4, b"\x10" + one_code)
    if progressive:
        sos = jpeg_segment(0xDA, b"\x01\x01\x00" + bytes([0, 0, 0]))  # DC first scan only
    else:
        sos = jpeg_segment(0xDA, b"\x01\x01\x00" + bytes([0, 63, 0]))
    blocks = ((width + 7) // 8) * ((height + 7) // 8)
    bits = blocks * (1 if progressive else 2)
    scan = b"\x00" * ((bits + 7) // 8) if data else b""
    return b"\xff\xd8" + dqt + sof + dht + sos + scan + b"\xff\xd9"


def data_uri(kind: str, payload: bytes) -> str:
    return f"data:image/{kind};base64," + base64.b64encode(payload).decode()


def document(body: str, size: str = 'width="100" height="100"') -> str:
    return (f'<svg xmlns="http://www.w3.org/2000/svg" {size}>\n{body}\n</svg>\n')


def image(href: str, extra: str = 'width="100" height="100"') -> str:
    return f'<image href="{href}" {extra}/>'


def cases(ctx):
    out = []

    def renders(name: str, text: str, *args: str):
        """A case whose document (written as NAME.svg) must render."""
        path = ctx.write(name + ".svg", text)
        out.append(Case(name, ["render", path, "-o", "{out}", *args], expect="render"))

    # The attacker's 154-byte JPEG declaring 32768² (3 GB), drawn small, at full size and
    # zoomed in (the drawn size asks for all of it; the budget decides).
    uri = data_uri("jpeg", jpeg_flat(32768, 32768, data=False))
    renders("jpeg-32768-data-uri-small", document(image(uri)))
    renders("jpeg-32768-data-uri-intrinsic-size", document(image(uri, "")))
    renders("jpeg-32768-zoomed", document(f'<g transform="scale(50)">{image(uri)}</g>'))
    # Progressive: libjpeg keeps every coefficient of the full image (6 GB here).
    renders("jpeg-32768-progressive",
            document(image(data_uri("jpeg", jpeg_flat(32768, 32768, progressive=True,
                                                      data=False)))))
    # A real 20000² JPEG (1.5 MB of entropy data), in a file next to the document, drawn at
    # 200² through a viewBox, and at --width 2000.
    ctx.write("big.jpg", jpeg_flat(20000, 20000))
    big = document(image("big.jpg", 'width="20000" height="20000"'),
                   'width="200" height="200" viewBox="0 0 20000 20000"')
    renders("jpeg-20000-file", big)
    renders("jpeg-20000-file-width-2000", big, "--width", "2000")
    # Sixteen distinct 4096² JPEGs drawn at full size (268 Mpx in all), each a corner on a
    # small output so that drawing them costs little: what is tested is the pixel budget.
    many = "\n".join(image(data_uri("jpeg", jpeg_flat(4096 + i, 4096)),
                           f'x="{-4000 - i}" y="-4000" width="4096" height="4096"')
                     for i in range(16))
    renders("jpeg-16x4096-one-document", document(many))

    # Four 33 KB 1-bit PNGs of 16384² (1 GiB each decoded) in one document (distinct data, so
    # that no load is shared).
    png = png_1bit(16384, 16384)
    four = "\n".join(image(data_uri("png", png + bytes(i))) for i in range(4))
    renders("png-4x16384-data-uris", document(four))
    # The same as files next to the document, and one interlaced.
    for i in range(4):
        ctx.write(f"bomb{i}.png", png)
    ctx.write("bomb-interlaced.png", png_1bit(16384, 16384, interlaced=True))
    renders("png-4x16384-files",
            document("\n".join(image(f"bomb{i}.png") for i in range(4)) +
                     image("bomb-interlaced.png")))
    # Headers alone: 57 bytes declaring 32768² and 2^31-1 wide.
    renders("png-header-only",
            document("\n".join(image(data_uri("png", png_header_only(w, h)))
                               for w, h in ((32768, 32768), (2147483647, 1), (1, 2147483647)))))
    # Many PNGs, each within the per-image limit, past the document's budget together.
    mid = png_1bit(4096, 4096)
    renders("png-16x4096-one-document",
            document("\n".join(image(data_uri("png", mid + bytes(i))) for i in range(16))))
    # An SVG image full of bombs, placed eight times: one budget for the whole document.
    inner = data_uri("svg+xml", document(four).encode())
    renders("svg-image-of-png-bombs",
            document("\n".join(image(inner, f'x="{i}" width="10" height="10"')
                               for i in range(8))))
    return out
