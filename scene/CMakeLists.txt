# The document model, the Canvas recording API and the Renderer interface.
vellum_module(scene
    SOURCES
        src/canvas.cpp
        src/group_transform.cpp
        src/hit_test.cpp
        src/paint_units.cpp
        src/text_run.cpp
        src/work_budget.cpp
    PUBLIC_DEPS vellum::vector vellum::fill vellum::image vellum::text)
