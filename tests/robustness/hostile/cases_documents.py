"""Malformed documents: each a clean error with the position of the fault."""

from run_hostile import Case


def cases(ctx):
    unclosed = ctx.write("unclosed.svg", '<svg xmlns="http://www.w3.org/2000/svg">\n  <rect\n')
    not_svg = ctx.write("not-svg.svg", "<html><body/></html>\n")
    return [
        Case("unclosed-tag", ["render", unclosed, "-o", "{out}"],
             error=r"unclosed\.svg:\d+:\d+: "),
        Case("root-not-svg", ["render", not_svg, "-o", "{out}"], error=r"not-svg\.svg:1:1: "),
    ]
