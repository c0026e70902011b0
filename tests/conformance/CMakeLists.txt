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

# 130 tests; rsvg-convert matches 92. Reached 47 with the SVG-reader structure work (use,
# nested svg, symbol, switch, <style>); clipPath, mask, image and the nested-viewport clip
# need scene and renderer support (issue #6, later rounds).
vellum_conformance_test(conformance_structure_cairo SET structure BACKEND cairo MIN_MATCHES 45)

# The GL backend must match at least as many as the Cairo reference (issue #3). 192 at the time
# of writing: the four SVG 2 choices above, no-size's quarter-pixel grid, and
# control-points-clamping-1 (0.53 % against the 0.5 % rule).
vellum_conformance_test(conformance_geom_gl SET geom BACKEND gl MIN_MATCHES 190)

# 68 tests; reached 58 with text as glyph outlines (issue #5, the svgtext helper). The rest:
# clipPath with text (4) and gradients on text (2) need #4/#6; an SVG in <image> (1); and the
# root-element em/ex and named font-size keywords (3), where resvg's sizes differ from ours.
vellum_conformance_test(conformance_text_cairo SET text BACKEND cairo MIN_MATCHES 56)
