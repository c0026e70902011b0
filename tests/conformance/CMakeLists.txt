# The resvg conformance corpus (../shared/conformance), scored by its compare.py rule. Each test
# skips (exit 77) when the shared folder is absent.
find_package(Python3 COMPONENTS Interpreter)

# vellum_conformance_test(NAME SET set BACKEND backend MIN_MATCHES n [SET_MINIMUMS s=n ...]):
# passes when at least n tests of sets/<set>.txt (SET in-scope: every in_scope=yes test of the
# manifest) match when rendered with --backend <backend>, and each named set within the run
# reaches its own minimum.
function(vellum_conformance_test name)
    cmake_parse_arguments(ARG "" "SET;BACKEND;MIN_MATCHES" "SET_MINIMUMS" ${ARGN})
    set(minimums)
    foreach(m IN LISTS ARG_SET_MINIMUMS)
        list(APPEND minimums --set-minimum ${m})
    endforeach()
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
            ${minimums}
            --workdir ${PROJECT_BINARY_DIR}/test-out/${name}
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

# 125 tests; rsvg-convert matches 100. 119 with the paint servers of issue #4; 122 since SVG
# gradients interpolate straight colour as resvg and browsers do (ColorInterpolation::kStraight:
# stop/hsla-color, radialGradient/hsla-color, stop-opacity/50percent). The three left: patterns
# whose tile is a fractional number of device pixels (resvg rounds the tile raster and repeats
# at the rounded period, 38 px for 37.5: pattern-on-child, recursive-on-child,
# self-recursive-on-child).
vellum_conformance_test(conformance_paint_cairo SET paint BACKEND cairo MIN_MATCHES 120)

# 68 tests; rsvg-convert matches 47. 58 with text as glyph outlines; 67 with TextRun, resvg's
# font sizes (medium = 12 px, 1.2 steps, a 12 px root), the line box as text's bounding box
# (real-text-height) and the paint/masking work of the same round. The one left: an SVG inside
# <image> (structure/image/embedded-svg-with-text).
vellum_conformance_test(conformance_text_cairo SET text BACKEND cairo MIN_MATCHES 66)

# The GL backend over every in-scope test at once (the four sets partition the 521), with
# each set's own minimum. Issue #6 asks for at least 495 of 521 with GL (rsvg-convert: 428);
# 501 at the time of writing. Per set:
# - geom 192 (issue #3: at least the Cairo reference's count): the four SVG 2 choices above,
#   no-size's quarter-pixel grid, control-points-clamping-1 (0.53 % against the 0.5 % rule).
# - paint 122: the same three fractional-tile pattern misses as Cairo. Patterns that land on
#   the output pixel for pixel are sampled nearest, as resvg does (gl_paint.cpp).
# - structure 120 (layers for clips and masks, gl_plan.cpp add_mask): the same 10 misses.
# - text 67 (text up to 32 device px from the glyph atlas, gl_text.h): the same miss.
vellum_conformance_test(conformance_in_scope_gl SET in-scope BACKEND gl MIN_MATCHES 499
    SET_MINIMUMS geom=190 paint=120 structure=118 text=66)
