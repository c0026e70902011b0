"""External files (issue #12, "External files"): `<image>` reads only regular files in the
document's folder and below (librsvg's policy), --resources-dir widens it, --no-external and a
document on stdin (no folder) read none; a FIFO or device is never opened for reading, and a
referenced file's text never reaches stderr, even with --verbose."""

import os

from run_hostile import Case

MARKER = "VELLUMSECRETMARKER"
INNER = ('<svg xmlns="http://www.w3.org/2000/svg" width="10" height="10">'
         '<title>' + MARKER + '</title><rect width="10" height="10" fill="red"/></svg>\n')


def document(href):
    return ('<svg xmlns="http://www.w3.org/2000/svg" width="20" height="20">\n'
            '  <rect width="20" height="20" fill="green"/>\n'
            f'  <image width="20" height="20" href="{href}"/>\n</svg>\n')


def says(*parts):
    """A check: stderr names every part and never the marker of a planted file."""
    def check(r):
        if MARKER in r.stderr:
            return f"a referenced file's content reached stderr: {r.stderr[-600:]!r}"
        for p in parts:
            if p not in r.stderr:
                return f"stderr lacks {p!r}: {r.stderr[-600:]!r}"
        return None
    return check


def loads(r):
    """A check: the image loaded (no diagnostic about it)."""
    if "image not rendered" in r.stderr:
        return f"the image was refused: {r.stderr[-600:]!r}"
    return None


def symlink(target, link):
    if not os.path.lexists(link):
        os.symlink(target, link)
    return link


def cases(ctx):
    outside = os.path.dirname(ctx.write("outside/secret.svg", INNER))
    secret = os.path.join(outside, "secret.svg")
    docs = os.path.dirname(ctx.write("docs/inner.svg", INNER))
    os.makedirs(os.path.join(docs, "sub"), exist_ok=True)
    symlink(secret, os.path.join(docs, "link.svg"))
    symlink(outside, os.path.join(docs, "linked-dir"))
    pipe = os.path.join(docs, "pipe.svg")
    if not os.path.exists(pipe):
        os.mkfifo(pipe)
    # Local files that are no SVG, read as SVG images: libxml2 would quote the tag name, the
    # PNG checks a chunk type.
    ctx.write("docs/notes.html", f"<html>\n<{MARKER}></html>\n")
    ctx.write("docs/notes.svg", f"<{MARKER} xmlns='urn:x'/>\n")
    ctx.write("docs/chunk.png", b"\x89PNG\r\n\x1a\n\x7f\xff\xff\xffQZXW")

    def doc(name, href):
        return ctx.write(f"docs/{name}.svg", document(href))

    def refused(name, href, *parts, extra=()):
        return Case(name, ["render", doc(name, href), "-o", "{out}", "--verbose", *extra],
                    expect="render", check=says("image not rendered", *parts))

    outside_note = "is outside the document's folder"
    stdin_doc = document(secret).encode()
    return [
        # Out of the folder, however it is spelt.
        refused("absolute-outside", secret, outside_note),
        refused("dotdot-outside", "../outside/secret.svg", outside_note),
        refused("dotdot-through-sub", "sub/../../outside/secret.svg", outside_note),
        refused("file-uri-outside", "file://" + secret, outside_note),
        refused("symlink-out", "link.svg", outside_note),
        refused("symlinked-dir-out", "linked-dir/secret.svg", outside_note),
        refused("etc-passwd", "/etc/passwd", outside_note),
        refused("etc-shadow", "/etc/shadow", outside_note),
        # Never a non-regular file, even where the policy allows the folder.
        refused("fifo-image", "pipe.svg", "pipe.svg': is not a regular file"),
        refused("dev-zero-image", "/dev/zero", "/dev/zero': is not a regular file",
                extra=("--resources-dir", "/dev")),
        refused("directory-image", "sub", "is a directory"),
        refused("missing-image", "absent.png", "No such file or directory"),
        # A local non-SVG file: the file and the position, never its text.
        refused("html-read-as-svg", "notes.html", "notes.html:2:"),
        refused("xml-read-as-svg", "notes.svg", "notes.svg:1:"),
        refused("png-chunk-name", "chunk.png", "chunk.png: not a valid PNG image"),
        # --no-external reads nothing; a document on stdin has no folder.
        refused("no-external", "inner.svg", "--no-external", extra=("--no-external",)),
        Case("stdin-has-no-folder", ["render", "-", "-o", "{out}", "--verbose"],
             stdin=stdin_doc, expect="render", check=says("has no folder")),
        # --resources-dir widens the policy (and the inside still loads).
        Case("inside-loads", ["render", doc("inside", "sub/../inner.svg"), "-o", "{out}",
                              "--verbose"], expect="render", check=loads),
        Case("resources-dir-widens", ["render", doc("widened", "../outside/secret.svg"), "-o",
                                      "{out}", "--verbose", "--resources-dir", outside],
             expect="render", check=loads),
        Case("stdin-with-resources-dir", ["render", "-", "-o", "{out}", "--verbose",
                                          "--resources-dir", outside],
             stdin=stdin_doc, expect="render", check=loads),
    ]
