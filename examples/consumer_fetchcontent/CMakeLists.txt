# A consumer that builds Vellum as a subproject through FetchContent (here from a local
# source tree: -DVELLUM_SOURCE_DIR=...; a real project would give GIT_REPOSITORY and GIT_TAG).
# Vellum's tests, benchmarks and examples stay off, and it leaves this project's cache alone.
cmake_minimum_required(VERSION 3.22)
project(vellum_fetch_consumer LANGUAGES CXX)

include(FetchContent)
FetchContent_Declare(vellum SOURCE_DIR ${VELLUM_SOURCE_DIR})
FetchContent_MakeAvailable(vellum)

add_executable(vellum_consumer ${CMAKE_CURRENT_SOURCE_DIR}/../consumer/consumer.cpp)
target_link_libraries(vellum_consumer PRIVATE vellum::vellum)
if(TARGET vellum::gl_backend)
    target_compile_definitions(vellum_consumer PRIVATE VELLUM_CONSUMER_WITH_GL)
endif()
