# The resvg conformance corpus (../shared/conformance), scored by its compare.py rule. Each test
# skips (exit 77) when the shared folder is absent.
find_package(Python3 COMPONENTS Interpreter)

# vellum_conformance_test(NAME SET set BACKEND backend MIN_MATCHES n): passes when at least n
# tests of sets/<set>.txt match when rendered with --backend <backend>.
function(vellum_conformance_test name)
    cmake_parse_arguments(ARG "" "SET;BACKEND;MIN_MATCHES" "" ${ARGN})
    if(NOT Python3_Interpreter_FOUND)
        return()
    endif()
    add_test(NAME ${name}
        COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/run_conformance.py
            --shared ${VELLUM_SHARED_DIR}
            --vellum $<TARGET_FILE:vellum>
            --backend ${ARG_BACKEND}
            --set ${ARG_SET}
            --min-matches ${ARG_MIN_MATCHES}
            --workdir ${CMAKE_BINARY_DIR}/test-out/${name}
            --jobs 2)
    set_tests_properties(${name} PROPERTIES
        LABELS conformance
        SKIP_RETURN_CODE 77
        TIMEOUT 900)
endfunction()

# 198 tests; rsvg-convert matches 189. What still fails and why is in the svg helper's notes:
# Cairo's curve stroker (2), dashes with zero gaps (1), and three where we follow the SVG 2
# specification over resvg (Q/vw/vh/vi/vb units, negative stroke-width).
vellum_conformance_test(conformance_geom_cairo SET geom BACKEND cairo MIN_MATCHES 190)

# 130 tests; rsvg-convert matches 92. 47 with the SVG-reader structure work (use, nested svg,
# symbol, switch, <style>); 109 with clipPath, mask, image and the nested-viewport clip (#6);
# 120 since SVG gradients interpolate straight colour as resvg and browsers do
# (ColorInterpolation::kStraight: the 11 masks whose content is a transparent-white → black
# gradient, e.g. masking/mask/simple-case, now match). The 10 left: only the 1-unit image frame
# differs, drawn at 3.75 px a unit (viewBox 80 at width 300: the 8 structure/image/embedded-*
# and external-svg-with-transform) or non-uniformly scaled (svg/preserveAspectRatio=none):
# resvg quantises edge coverage to quarters (0 and 192 where the exact areas are 32 and 160),
# past the 10 % rule.
vellum_conformance_test(conformance_structure_cairo SET structure BACKEND cairo MIN_MATCHES 118)

# The same set through GL (layers for clips and masks, gl_plan.cpp add_mask): 120 too, the same
# 10 misses.
vellum_conformance_test(conformance_structure_gl SET structure BACKEND gl MIN_MATCHES 118)

# 125 tests; rsvg-convert matches 100. 119 with the paint servers of issue #4; 122 since SVG
# gradients interpolate straight colour as resvg and browsers do (ColorInterpolation::kStraight:
# stop/hsla-color, radialGradient/hsla-color, stop-opacity/50percent). The three left: patterns
# whose tile is a fractional number of device pixels (resvg rounds the tile raster and repeats
# at the rounded period, 38 px for 37.5: pattern-on-child, recursive-on-child,
# self-recursive-on-child).
vellum_conformance_test(conformance_paint_cairo SET paint BACKEND cairo MIN_MATCHES 120)

# The same set through GL (issue #4: paints in the cover shader): 122 of 125 too, the same
# three fractional-tile pattern misses. Patterns that land on the output pixel for pixel are
# sampled nearest, as resvg does (gl_paint.cpp).
vellum_conformance_test(conformance_paint_gl SET paint BACKEND gl MIN_MATCHES 120)

# The GL backend must match at least as many as the Cairo reference (issue #3). 192 at the time
# of writing: the four SVG 2 choices above, no-size's quarter-pixel grid, and
# control-points-clamping-1 (0.53 % against the 0.5 % rule).
vellum_conformance_test(conformance_geom_gl SET geom BACKEND gl MIN_MATCHES 190)

# 68 tests; rsvg-convert matches 47. 58 with text as glyph outlines; 67 with TextRun, resvg's
# font sizes (medium = 12 px, 1.2 steps, a 12 px root), the line box as text's bounding box
# (real-text-height) and the paint/masking work of the same round. The one left: an SVG inside
# <image> (structure/image/embedded-svg-with-text).
vellum_conformance_test(conformance_text_cairo SET text BACKEND cairo MIN_MATCHES 66)

# The same set through GL, whose default text mode draws text up to 32 device px from the glyph
# atlas (gl_text.h): 67 of 68 too, the same miss.
vellum_conformance_test(conformance_text_gl SET text BACKEND gl MIN_MATCHES 66)
