"""Super-linear parsing: documents whose parse time grows faster than their size (quadratic
paths in libxml2 2.9, the style-sheet matcher, href chains, position searches). Each must be a
clean error naming its position or a render, both within the suite's bounds. All documents are
generated here; `python3 cases_parsing.py DIR` writes them to DIR for timing by hand."""

import os
import sys

from run_hostile import Case

SVG = '<svg xmlns="http://www.w3.org/2000/svg" xmlns:xlink="http://www.w3.org/1999/xlink"'


def many_attributes(n=200_000):
    """One element with n attributes (libxml2's duplicate check is quadratic)."""
    attrs = " ".join(f'a{i}="{i}"' for i in range(n))
    return f'{SVG} width="10" height="10">\n  <rect width="5" height="5" {attrs}/>\n</svg>\n'


def many_attributes_hidden(n=200_000):
    """The same, behind what a naive scanner miscounts: a comment holding a quote and '>', a
    CDATA section holding a start tag, a PI, quoted values holding '>', '/>' and quotes, and
    entity references in values."""
    attrs = " ".join(f"a{i}='&lt;&amp;/>\">{i}'" for i in range(n))
    return (f'<?xml version="1.0"?>\n<?pi "> <rect ?>\n{SVG} width="10" height="10">\n'
            '  <!-- a quote " and > and <rect a="x"/> -->\n'
            '  <style><![CDATA[ <rect a="> ]]></style>\n'
            f'  <rect\n    width="5" height="5" {attrs}/>\n</svg>\n')


def many_namespaces(n=100_000):
    """One element declaring n namespaces (each checked against the others)."""
    decls = " ".join(f'xmlns:p{i}="urn:{i}"' for i in range(n))
    return f'{SVG} width="10" height="10">\n  <g {decls}><rect width="5" height="5"/></g>\n</svg>\n'


def attlist_defaults(n=100_000, elements=2000):
    """A DTD giving <rect> n default attributes, then many rects: each gets all n."""
    defs = " ".join(f'd{i} CDATA "{i}"' for i in range(n))
    rects = "".join('<rect width="1" height="1"/>' for _ in range(elements))
    return (f'<?xml version="1.0"?>\n<!DOCTYPE svg [\n<!ATTLIST rect {defs}>\n]>\n'
            f'{SVG} width="10" height="10">\n{rects}\n</svg>\n')


def attlist_through_entity(refs=20_000, defs=50):
    """The defaults through a parameter entity referenced many times (each reference re-reads
    the declarations)."""
    body = " ".join(f"d{i} CDATA 'v'" for i in range(defs))
    return (f'<?xml version="1.0"?>\n<!DOCTYPE svg [\n<!ENTITY % d "<!ATTLIST rect {body}>">\n'
            + "%d;" * refs + f'\n]>\n{SVG} width="10" height="10">\n'
            + '<rect width="1" height="1"/>' * 2000 + "\n</svg>\n")


def many_elements(n=2_000_000):
    """More elements than the reader accepts, tiny ones (libxml2 would build them all)."""
    return f'{SVG} width="10" height="10">' + "<g/>" * n + "</svg>\n"


def minified_unknown_elements(n=60_000):
    """A one-line document of distinct unknown elements, each warned about with a position
    (a per-element search of the one long line)."""
    return f'{SVG} width="10" height="10">' + "".join(f"<x{i}/>" for i in range(n)) + "</svg>"


def minified_invalid_attributes(n=60_000, pad=2_000_000):
    """A one-line document whose elements each have an invalid attribute, behind a long run
    that looks like the attribute's name (a per-warning search of the line)."""
    return (f'{SVG} width="10" height="10"><desc>' + "width" * (pad // 5) + "</desc>"
            + '<rect width="bad" height="1"/>' * n + "</svg>")


def deep_tree(depth=250, branches=16, leaf='<rect width="1" height="1"/>'):
    """branches × depth nested groups (4,000 elements 250 deep by default)."""
    return ("<g>" * depth + leaf + "</g>" * depth) * branches


def css_rules(selector, n=10_000, body="fill:red"):
    rules = "\n".join(selector.format(i=i) + " {" + body + "}" for i in range(n))
    return (f'{SVG} width="10" height="10" id="root">\n<style>\n{rules}\n</style>\n'
            + deep_tree() + "\n</svg>\n")


def css_many_styles(n=10_000):
    """The same rules, one <style> element each."""
    styles = "".join(f"<style>[id=x{i}] * {{fill:red}}</style>" for i in range(n))
    return f'{SVG} width="10" height="10">\n{styles}\n' + deep_tree() + "\n</svg>\n"


def css_class_list(n=10_000, elements=4000):
    """Rules for n classes, every element in all of them."""
    rules = "\n".join(f".c{i} {{fill:red}}" for i in range(n))
    classes = " ".join(f"c{i}" for i in range(n))
    rects = f'<rect class="{classes}" width="1" height="1"/>\n' * (elements // 100)
    return (f'{SVG} width="10" height="10">\n<style>\n{rules}\n</style>\n'
            + ("<g>" * 100 + rects + "</g>" * 100) + "\n</svg>\n")


def gradient_chain(length=50_000, uses=5_000, kind="linearGradient", server_attrs=""):
    """A `length`-long href chain (each inherits from the next), painted `uses` times."""
    stops = '<stop offset="0" stop-color="red"/><stop offset="1" stop-color="blue"/>'
    chain = "".join(f'<{kind} id="g{i}" xlink:href="#g{i + 1}"/>' for i in range(length - 1))
    last = f'<{kind} id="g{length - 1}" {server_attrs}>{stops}</{kind}>'
    uses_ = '<rect width="1" height="1" fill="url(#g0)"/>\n' * uses
    return f'{SVG} width="10" height="10">\n<defs>\n{chain}\n{last}\n</defs>\n{uses_}</svg>\n'


def gradient_chain_each_used(length=50_000):
    """A long chain where every member is painted once (memoising only the first is not
    enough)."""
    stops = '<stop offset="0" stop-color="red"/><stop offset="1" stop-color="blue"/>'
    chain = "".join(f'<linearGradient id="g{i}" xlink:href="#g{i + 1}"/>'
                    for i in range(length - 1))
    last = f'<linearGradient id="g{length - 1}">{stops}</linearGradient>'
    uses = "".join(f'<rect width="1" height="1" fill="url(#g{i})"/>\n' for i in range(length))
    return f'{SVG} width="10" height="10">\n<defs>\n{chain}\n{last}\n</defs>\n{uses}</svg>\n'


def gradient_cycle(length=50_000):
    """A cycle of `length` gradients, each painted once."""
    chain = "".join(f'<linearGradient id="g{i}" xlink:href="#g{(i + 1) % length}"/>'
                    for i in range(length))
    uses = "".join(f'<rect width="1" height="1" fill="url(#g{i})"/>\n' for i in range(length))
    return f'{SVG} width="10" height="10">\n<defs>\n{chain}\n</defs>\n{uses}</svg>\n'


def short_chains_many_uses(servers=200, uses=20_000):
    """Chains within the bound (100 long), each painted 100 times: the memo's job."""
    out = []
    for s in range(servers):
        for i in range(99):
            out.append(f'<linearGradient id="s{s}g{i}" xlink:href="#s{s}g{i + 1}"/>')
        out.append(f'<linearGradient id="s{s}g99"><stop offset="0" stop-color="red"/>'
                   '<stop offset="1" stop-color="blue"/></linearGradient>')
    rects = "".join(f'<rect width="1" height="1" fill="url(#s{i % servers}g0)"/>\n'
                    for i in range(uses))
    return f'{SVG} width="10" height="10">\n<defs>\n' + "".join(out) + f"\n</defs>\n{rects}</svg>\n"


def styled_stops(stops=1_000, rules=1_000, uses=2_000):
    """A gradient of many stops styled by many rules, painted many times (each use cascaded
    every stop through the sheet)."""
    css = "\n".join(f"stop.s{i} {{stop-color:#{i % 256:02x}0000}}" for i in range(rules))
    st = "".join(f'<stop class="s{i % rules}" offset="{i / stops:.4f}"/>' for i in range(stops))
    rects = '<rect width="1" height="1" fill="url(#g)"/>\n' * uses
    return (f'{SVG} width="10" height="10">\n<style>{css}</style>\n'
            f'<linearGradient id="g">{st}</linearGradient>\n{rects}</svg>\n')


def long_invalid_value_uses(size=1_000_000, uses=2_000):
    """One element with a megabyte-long invalid fill, instanced by `use` many times (each
    instance parsed the value and quoted it in a warning)."""
    return (f'{SVG} width="10" height="10"><defs><rect id="r" width="1" height="1" '
            f'fill="{"x" * size}"/></defs>' + '<use xlink:href="#r"/>' * uses + "</svg>")


def style_attribute_uses(decls=100_000, uses=10_000):
    """A style attribute of many declarations, instanced many times."""
    style = "fill:red;" * decls
    return (f'{SVG} width="10" height="10"><defs><rect id="r" width="1" height="1" '
            f'style="{style}"/></defs>' + '<use xlink:href="#r"/>' * uses + "</svg>")


def attributes_uses(uses=100_000):
    """An element at the attribute limit, instanced many times."""
    attrs = " ".join(f'data-a{i}="{i}"' for i in range(990))
    return (f'{SVG} width="10" height="10"><defs><rect id="r" width="1" height="1" {attrs}/>'
            "</defs>" + '<use xlink:href="#r"/>' * uses + "</svg>")


def selector_list_copies(selectors=10_000, decls=10_000):
    """A selector list repeats its declarations in one rule per selector."""
    sel = ",".join(f"#i{i}" for i in range(selectors))
    return (f'{SVG} width="10" height="10"><style>{sel} {{{"fill:red;" * decls}}}</style>'
            '<rect width="1" height="1"/></svg>')


def text_references(n=1_000_000):
    """Text and an attribute made of a million entity and character references."""
    return (f'<!DOCTYPE svg [<!ENTITY e "x">]>\n{SVG} width="10" height="10">'
            f'<desc>{"&e;&amp;&#65;" * n}</desc><rect width="1" height="1" id="{"&e;" * n}"/>'
            "</svg>")


def documents():
    """Every generated document: name → (text, what must come of it, error pattern)."""
    pos = r":\d+:\d+: "
    return {
        "attributes-200k": (many_attributes(), "error", pos + ".*attributes"),
        "attributes-hidden": (many_attributes_hidden(), "error", pos + ".*attributes"),
        "namespaces-100k": (many_namespaces(), "error", pos + ".*(namespace|attributes)"),
        "attlist-defaults": (attlist_defaults(), "error", pos),
        "attlist-entity": (attlist_through_entity(), "error", pos),
        "elements-2m": (many_elements(), "error", pos + ".*elements"),
        "minified-unknown": (minified_unknown_elements(), "render", None),
        "minified-invalid-attr": (minified_invalid_attributes(), "render", None),
        "css-id-descendant": (css_rules("[id=x{i}] *"), "any", pos),
        "css-id-matching": (css_rules("[id=root] *"), "any", pos),
        "css-universal-chain": (css_rules("* " * 31 + "*"), "any", pos),
        "css-attr-descendant": (css_rules("[a{i}] * rect"), "any", pos),
        "css-first-child": (css_rules(":first-child " * 16 + "rect"), "any", pos),
        "css-many-styles": (css_many_styles(), "any", pos),
        "css-class-list": (css_class_list(), "any", pos),
        "href-chain-50k": (gradient_chain(), "error", pos + ".*href"),
        "href-chain-radial": (gradient_chain(kind="radialGradient"), "error", pos + ".*href"),
        "href-chain-pattern": (gradient_chain(kind="pattern",
                                              server_attrs='width="1" height="1"'),
                               "error", pos + ".*href"),
        "href-chain-hatch": (gradient_chain(kind="hatch", server_attrs='pitch="1"'),
                             "error", pos + ".*href"),
        "href-chain-each-used": (gradient_chain_each_used(), "error", pos + ".*href"),
        "href-cycle-50k": (gradient_cycle(), "error", pos + ".*href"),
        "href-short-chains": (short_chains_many_uses(), "any", pos),
        "styled-stops": (styled_stops(), "any", pos),
        "long-invalid-value-uses": (long_invalid_value_uses(), "any", pos),
        "style-attribute-uses": (style_attribute_uses(), "any", pos),
        "attributes-uses": (attributes_uses(), "any", pos),
        "selector-list-copies": (selector_list_copies(), "any", pos),
        "text-references": (text_references(), "any", pos),
    }


def cases(ctx):
    out = []
    for name, (text, expect, error) in documents().items():
        path = ctx.write(name + ".svg", text)
        out.append(Case(name, ["render", path, "-o", "{out}"], expect=expect,
                        error=None if error is None else os.path.basename(path).replace(
                            ".", r"\.") + error))
    return out


if __name__ == "__main__":
    os.makedirs(sys.argv[1], exist_ok=True)
    for name, (text, _, _) in documents().items():
        with open(os.path.join(sys.argv[1], name + ".svg"), "w") as f:
            f.write(text)
