"""Unbounded and odd inputs (issue #12, "Unbounded input", "Messages"): every input path reads
through one bounded reader, so endless streams, devices that report no size and huge files all
stop at the limit, and directories, FIFOs and missing files are refused with the reason."""

import os
import sys

from run_hostile import Case

SVG = ('<svg xmlns="http://www.w3.org/2000/svg" width="20" height="20">'
       '<rect width="20" height="20" fill="green"/></svg>\n')
LIMIT = r"document is larger than the 64 MiB limit"


def sized_file(ctx, name, size, fill=b" "):
    """A file of `size` bytes of `fill`, made once (cases() runs for every case's process)."""
    p = ctx.path(name)
    if not (os.path.isfile(p) and os.path.getsize(p) == size):
        with open(p + ".part", "wb") as f:
            block = fill * (1 << 20)
            left = size
            while left > 0:
                f.write(block[:min(left, len(block))])
                left -= len(block)
        os.replace(p + ".part", p)
    return p


def fifo(ctx, name):
    p = ctx.path(name)
    if not os.path.exists(p):
        os.mkfifo(p)
    return p


def writer_cmd(path, text):
    """A producer that writes `text` into the FIFO `path` once vellum opens it, then exits."""
    return [sys.executable, "-c",
            "import sys\nwith open(sys.argv[1], 'w') as f: f.write(sys.argv[2])", path, text]


def endless_writer_cmd(path):
    """A producer that writes whitespace into the FIFO `path` until its reader goes."""
    return [sys.executable, "-c",
            "import sys\nf = open(sys.argv[1], 'wb')\nb = b' ' * 65536\n"
            "try:\n    while True: f.write(b)\nexcept BrokenPipeError: pass", path]


def cases(ctx):
    doc = ctx.write("ok.svg", SVG)
    # 64 MiB + 1 of whitespace: one byte past the limit.
    past = sized_file(ctx, "past-limit.svg", (64 << 20) + 1)
    text_file = ctx.write("plain.txt", "not a folder")
    return [
        # Devices and streams that never end or say no size.
        Case("dev-zero-as-file", ["render", "/dev/zero", "-o", "{out}"],
             error=r"/dev/zero:1:1: " + LIMIT),
        Case("dev-zero-on-stdin", ["render", "-", "-o", "{out}"], stdin_cmd=["cat", "/dev/zero"],
             error=r"<stdin>:1:1: " + LIMIT),
        Case("endless-comments-on-stdin", ["render", "-", "-o", "{out}"],
             stdin_cmd=["yes", "<!-- -->"], error=r"<stdin>:1:1: " + LIMIT),
        Case("200mb-whitespace-on-stdin", ["render", "-", "-o", "{out}"],
             stdin_cmd=["sh", "-c", "yes ' ' | head -c 200000000"],
             error=r"<stdin>:1:1: " + LIMIT),
        Case("dev-stdin-endless", ["render", "/dev/stdin", "-o", "{out}"],
             stdin_cmd=["cat", "/dev/zero"], error=r"/dev/stdin:1:1: " + LIMIT),
        Case("endless-fifo", ["render", fifo(ctx, "endless.fifo"), "-o", "{out}"],
             stdin_cmd=endless_writer_cmd(ctx.path("endless.fifo")),
             error=r"endless\.fifo:1:1: " + LIMIT),
        # The same limit for a file as for a stream, one byte past it.
        Case("file-one-byte-past-the-limit", ["render", past, "-o", "{out}"],
             error=r"past-limit\.svg:1:1: " + LIMIT),
        # Streams users pipe still render.
        Case("fifo-document", ["render", fifo(ctx, "doc.fifo"), "-o", "{out}"], expect="render",
             stdin_cmd=writer_cmd(ctx.path("doc.fifo"), SVG)),
        Case("dev-stdin-document", ["render", "/dev/stdin", "-o", "{out}"], expect="render",
             stdin=SVG.encode()),
        Case("stdin-document", ["render", "-", "-o", "{out}"], expect="render",
             stdin=SVG.encode()),
        # What is not a document, with the reason.
        Case("directory-as-input", ["render", ctx.dir, "-o", "{out}"],
             error=r": is a directory\n"),
        Case("missing-input", ["render", ctx.path("absent.svg"), "-o", "{out}"],
             error=r"absent\.svg: No such file or directory"),
        Case("file-as-folder", ["render", text_file + "/x.svg", "-o", "{out}"],
             error=r"plain\.txt/x\.svg: Not a directory"),
        Case("dev-null-is-empty", ["render", "/dev/null", "-o", "{out}"],
             error=r"/dev/null:1:1: "),
        # compare reads through the same reader (streams allowed, as for the document).
        Case("compare-dev-zero", ["compare", "/dev/zero", doc], backends=("cairo",),
             error=r"/dev/zero: larger than the 256 MiB limit"),
        Case("compare-endless-fifo", ["compare", fifo(ctx, "cmp.fifo"), doc], backends=("cairo",),
             stdin_cmd=endless_writer_cmd(ctx.path("cmp.fifo")),
             error=r"cmp\.fifo: larger than the 256 MiB limit"),
        Case("compare-directory", ["compare", ctx.dir, doc], backends=("cairo",),
             error=r": is a directory"),
        Case("compare-missing", ["compare", ctx.path("absent.png"), doc], backends=("cairo",),
             error=r"absent\.png: No such file or directory"),
        Case("compare-endless-stdin", ["compare", "-", doc], backends=("cairo",),
             stdin_cmd=["cat", "/dev/zero"], error=r"<stdin>: larger than the 256 MiB limit"),
    ]
