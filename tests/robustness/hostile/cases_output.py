"""Output paths (issue #12, "Output paths", "Messages"): devices and FIFOs are written through,
never replaced; symlinks are followed (the link stays, its target gets the PNG); a regular file
is replaced atomically and keeps its mode; a bad output is refused with the reason, before any
rendering, and a failed run touches nothing."""

import os
import stat
import sys
import time

from run_hostile import Case, SENTINEL

SVG = ('<svg xmlns="http://www.w3.org/2000/svg" width="20" height="20">'
       '<rect width="20" height="20" fill="green"/></svg>\n')
PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"

# A FIFO's reader that outlives the producer slot of the runner: it forks, the child detaches,
# copies the FIFO into DEST (renamed into place when complete) and gives up after 30 s.
READER = r"""
import os, signal, sys
fifo, dest = sys.argv[1], sys.argv[2]
if os.fork() == 0:
    os.setsid()
    null = os.open(os.devnull, os.O_RDWR)
    for fd in (0, 1, 2):
        os.dup2(null, fd)
    signal.alarm(30)
    with open(fifo, "rb") as f, open(dest + ".part", "wb") as out:
        out.write(f.read())
    os.rename(dest + ".part", dest)
    os._exit(0)
"""


def is_png(path):
    try:
        with open(path, "rb") as f:
            data = f.read()
    except OSError:
        return False
    return data.startswith(PNG_SIGNATURE) and data.endswith(b"IEND\xaeB`\x82")


def char_device(path):
    def check(r):
        st = os.lstat(path)
        if not stat.S_ISCHR(st.st_mode):
            return f"{path} is no longer a character device"
        return None
    return check


def fresh_link(target, link):
    if os.path.lexists(link):
        os.remove(link)
    os.symlink(target, link)
    return link


def cases(ctx):
    doc = ctx.write("ok.svg", SVG)
    bad = ctx.write("bad.svg", '<svg xmlns="http://www.w3.org/2000/svg">\n  <rect\n')
    plain = ctx.write("plain.txt", "a file")

    # A symlink to an existing file: the file gets the PNG, the link stays a link.
    target = ctx.path("target.png")
    link = ctx.path("link.png")

    def setup_link():
        with open(target, "wb") as f:
            f.write(SENTINEL)
        fresh_link("target.png", link)  # relative, resolved in the link's folder

    def link_followed(r):
        if not os.path.islink(link):
            return "the symlink was replaced"
        if not is_png(target):
            return "the symlink's target did not get the PNG"
        return None

    def link_untouched(r):
        if not os.path.islink(link):
            return "the symlink was replaced"
        with open(target, "rb") as f:
            if f.read() != SENTINEL:
                return "the symlink's target was touched although the run failed"
        return None

    setup_link()
    # A dangling link: its target is made where it points.
    dangling = fresh_link("made-by-link.png", ctx.path("dangling.png"))
    made = ctx.path("made-by-link.png")
    if os.path.exists(made):
        os.remove(made)

    def dangling_followed(r):
        if not os.path.islink(dangling):
            return "the dangling symlink was replaced"
        if not is_png(made):
            return "the dangling symlink's target was not made"
        return None

    # A chain of two links.
    chain_target = ctx.path("chain-target.png")
    with open(chain_target, "wb") as f:
        f.write(SENTINEL)
    fresh_link("chain-target.png", ctx.path("chain2.png"))
    chain = fresh_link("chain2.png", ctx.path("chain1.png"))

    def chain_followed(r):
        if not (os.path.islink(chain) and os.path.islink(ctx.path("chain2.png"))):
            return "a link of the chain was replaced"
        return None if is_png(chain_target) else "the chain's target did not get the PNG"

    # A link to /dev/null: the link stays, /dev/null stays a device.
    null_link = fresh_link("/dev/null", ctx.path("null-link.png"))

    def null_link_kept(r):
        if not os.path.islink(null_link):
            return "the link to /dev/null was replaced"
        return char_device("/dev/null")(r)

    # A FIFO with a reader: written through.
    fifo = ctx.path("out.fifo")
    if not os.path.exists(fifo):
        os.mkfifo(fifo)
    fifo_dest = ctx.path("from-fifo.png")
    if os.path.exists(fifo_dest):
        os.remove(fifo_dest)

    def fifo_written(r):
        if not stat.S_ISFIFO(os.lstat(fifo).st_mode):
            return "the FIFO was replaced"
        for _ in range(100):  # the reader copies once vellum closes its end
            if is_png(fifo_dest):
                return None
            time.sleep(0.05)
        return "the FIFO's reader got no complete PNG"

    def fifo_kept(r):
        return None if stat.S_ISFIFO(os.lstat(fifo).st_mode) else "the FIFO was replaced"

    # An existing file keeps its permission bits when it is replaced.
    moded = ctx.path("moded.png")
    with open(moded, "wb") as f:
        f.write(SENTINEL)
    os.chmod(moded, 0o640)

    def mode_kept(r):
        mode = stat.S_IMODE(os.stat(moded).st_mode)
        if mode != 0o640:
            return f"the replaced file's mode became {oct(mode)}"
        return None if is_png(moded) else "the file did not get the PNG"

    loop = fresh_link("loop-b.png", ctx.path("loop-a.png"))
    fresh_link("loop-a.png", ctx.path("loop-b.png"))
    reader = [sys.executable, "-c", READER, fifo, fifo_dest]

    def png_inside(folder, name):
        os.makedirs(folder, exist_ok=True)
        if os.path.exists(os.path.join(folder, name)):
            os.remove(os.path.join(folder, name))  # each run must write its own

        def check(r):
            if not os.path.isdir(folder):
                return f"{folder} is no longer a directory"
            with open(os.path.join(folder, name), "rb") as f:
                if f.read(8) != b"\x89PNG\r\n\x1a\n":
                    return f"no PNG at {folder}/{name}"
            return None
        return check

    def out(name, path, **kw):
        return Case(name, ["render", doc, "-o", path], output_is_file=False, **kw)

    return [
        # Devices and FIFOs: written through, never replaced.
        out("dev-null", "/dev/null", expect="render", check=char_device("/dev/null")),
        out("dev-full", "/dev/full", error=r"/dev/full: .*No space left on device",
            check=char_device("/dev/full")),
        out("fifo-with-reader", fifo, expect="render", stdin_cmd=reader, check=fifo_written),
        Case("fifo-untouched-on-failure", ["render", bad, "-o", fifo], output_is_file=False,
             error=r"bad\.svg:\d+:\d+: ", check=fifo_kept),
        # Symlinks: followed.
        out("symlink-to-file", link, expect="render", check=link_followed),
        Case("symlink-untouched-on-failure", ["render", bad, "-o", link], output_is_file=False,
             error=r"bad\.svg:\d+:\d+: ", check=link_untouched),
        out("dangling-symlink", dangling, expect="render", check=dangling_followed),
        out("symlink-chain", chain, expect="render", check=chain_followed),
        out("symlink-to-dev-null", null_link, expect="render", check=null_link_kept),
        out("symlink-loop", loop, error=r"loop-a\.png: Too many levels of symbolic links"),
        # Regular files: replaced atomically, mode kept.
        out("existing-file-keeps-its-mode", moded, expect="render", check=mode_kept),
        out("stdout", "-", expect="render"),
        # /dev/stdout → /proc/self/fd/1 → the runner's /dev/null: through the magic links.
        out("dev-stdout", "/dev/stdout", expect="render", check=char_device("/dev/null")),
        # Bad outputs: refused with the reason, before rendering.
        out("missing-folder", ctx.path("no/such/dir/x.png"),
            error=r"x\.png: cannot create a file in '[^']*no/such/dir': No such file or "
                  r"directory"),
        # A directory is never replaced: the PNG goes inside it (a batch of one).
        out("directory-as-output", ctx.path("outdir"), expect="render",
            check=png_inside(ctx.path("outdir"), "ok.png")),
        out("file-as-folder", plain + "/x.png", error=r"plain\.txt/x\.png: Not a directory"),
        out("read-only-file-system", "/proc/vellum-hostile.png",
            error=r"/proc/vellum-hostile\.png: cannot create a file in '/proc': "),
        out("empty-output-path", "", error=r"empty output path"),
    ]
