# A consumer of an installed Vellum: cmake -S examples/consumer -B B -DCMAKE_PREFIX_PATH=PREFIX
cmake_minimum_required(VERSION 3.22)
project(vellum_consumer LANGUAGES CXX)

find_package(Vellum 0.2 CONFIG REQUIRED)
add_executable(vellum_consumer consumer.cpp)
target_link_libraries(vellum_consumer PRIVATE Vellum::vellum)
if(TARGET Vellum::gl_backend)
    target_compile_definitions(vellum_consumer PRIVATE VELLUM_CONSUMER_WITH_GL)
endif()
