# Geometry: no dependency on pixels, GL, Cairo, fonts or XML (DESIGN.md §1).
vellum_module(vector
    SOURCES
        src/transform.cpp
        src/path.cpp
        src/path_builder.cpp
        src/flatten.cpp
        src/winding.cpp
        src/contains.cpp
        src/stroke.cpp
        src/dash.cpp
    PUBLIC_DEPS glm::glm vellum::base)
