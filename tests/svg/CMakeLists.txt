vellum_test(svg_tests
    SOURCES
        css_match_test.cpp
        image_policy_test.cpp
        markup_scan_test.cpp
        path_data_test.cpp
        structure_test.cpp
        svg_test.cpp
        text_test.cpp
    DEPS vellum::svg_internal
    LABEL svg)

# clipPath, mask, viewport clipping and image (issue #6), with Cairo probes.
vellum_test(svg_masking_tests
    SOURCES
        masking_test.cpp
    # masking.h and image.h name libxml2's node type.
    DEPS vellum::svg_internal vellum::cairo_ref vellum::image PkgConfig::LIBXML2
    LABEL svg)

# Paint servers: gradients, patterns, href chains, fallbacks (issue #4).
vellum_test(svg_paint_tests
    SOURCES
        href_chain_test.cpp
        paint_server_test.cpp
    # paint_server.h names libxml2's node type.
    DEPS vellum::svg_internal vellum::cairo_ref vellum::image PkgConfig::LIBXML2
    LABEL svg)

# The SVG 2 draft <hatch> (issue #4 item 4): HatchPaint fields, pattern tiles, Cairo probes.
vellum_test(svg_hatch_tests
    SOURCES
        hatch_svg_test.cpp
    DEPS vellum::svg vellum::cairo_ref vellum::image
    LABEL svg)
