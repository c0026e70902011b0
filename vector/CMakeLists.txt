# Geometry: no dependency on pixels, GL, Cairo, fonts or XML (docs/architecture.md §1).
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
    PUBLIC_DEPS vellum::base
    # GLM stays private: no public header includes it.
    PRIVATE_DEPS glm::glm)
