"""Memory before refusal: documents whose tree, scene or expansion would take gigabytes before
a limit looked. Each must be refused from an estimate made before building (the parse-cost
estimate from the text, the expansion count through use, clip-path and mask references) or
render within the bounds. The documents are generated here, never committed."""

from run_hostile import Case


def document(body: str, size: str = 'width="100" height="100"') -> str:
    return f'<svg xmlns="http://www.w3.org/2000/svg" {size}>\n{body}\n</svg>\n'


def reference_tree(element: str, prop: str, levels: int = 12, fanout: int = 4,
                   sheet: bool = False) -> str:
    """`levels` resources (mask, clipPath), each of `fanout` rects referencing the next."""
    def link(i):
        return f' class="c{i}"' if sheet else f' {prop}="url(#r{i})"'
    parts = []
    if sheet:
        parts.append("<style>" + "".join(f".c{i}{{{prop}:url(#r{i})}}" for i in range(levels)) +
                     "</style>")
    parts.append("<defs>")
    for i in range(levels):
        inner = "".join(f'<rect x="{k}" width="50" height="50" fill="white"'
                        f'{link(i + 1) if i + 1 < levels else ""}/>' for k in range(fanout))
        parts.append(f'<{element} id="r{i}">{inner}</{element}>')
    parts.append(f'</defs><rect width="100" height="100"{link(0)}/>')
    return document("\n".join(parts))


def cases(ctx):
    out = []

    def refused(name: str, text: str, error: str, *args: str):
        path = ctx.write(name + ".svg", text)
        out.append(Case(name, ["render", path, "-o", "{out}", *args],
                        error=rf"{name}\.svg:\d+:\d+: .*{error}"))

    expands = "expands to more than"
    # The attacker's 12 levels of masks each referencing the next four times (2.07 GB).
    refused("masks-4x12", reference_tree("mask", "mask"), expands)
    refused("clip-paths-4x12", reference_tree("clipPath", "clip-path"), expands)
    # The same references made by a style sheet.
    refused("masks-4x12-style-sheet", reference_tree("mask", "mask", sheet=True), expands)
    # Wide instead of deep: 3 levels of 1000.
    refused("masks-1000x3", reference_tree("mask", "mask", levels=3, fanout=1000), expands)
    # Masks and use together: each mask's children are uses of a group of masked rects.
    parts = ['<defs><rect id="leaf" width="9" height="9" fill="white"/>']
    for i in range(8):
        ref = "leaf" if i == 0 else f"g{i - 1}"
        parts.append(f'<mask id="m{i}"><use href="#{ref}"/><use href="#{ref}"/></mask>'
                     f'<g id="g{i}">' + "".join(f'<rect x="{k}" width="9" height="9" '
                                                 f'mask="url(#m{i})"/>' for k in range(4)) +
                     "</g>")
    parts.append('</defs><use href="#g7"/>')
    refused("masks-and-uses", document("\n".join(parts)), expands)

    # 950,000 translucent rects (57 MB): 1.36 GB as a libxml2 tree alone, 2.9 GB with the
    # scene; refused from the text, at the element where the estimate passes its limit.
    rects = "\n".join(f'<rect x="{i % 997}" y="{i % 991}" width="20" height="20" opacity=".5"/>'
                      for i in range(950_000))
    refused("rects-950k-translucent", document(rects, 'width="1000" height="1000"'),
            "to parse and build")
    # Few elements, many attributes each (the tree's cost is per attribute too).
    attrs = " ".join(f'data-a{k}="{k}"' for k in range(400))
    many = "\n".join(f"<rect width='1' height='1' {attrs}/>" for i in range(10_000))
    refused("rects-10k-with-400-attributes", document(many), "to parse and build")
    # Within the estimate: 100,000 translucent rects render, well under the memory bound.
    small = "\n".join(f'<rect x="{i % 97}" y="{i % 89}" width="5" height="5" opacity=".5"/>'
                      for i in range(100_000))
    path = ctx.write("rects-100k-translucent.svg", document(small))
    out.append(Case("rects-100k-translucent", ["render", path, "-o", "{out}"], expect="any"))
    return out
