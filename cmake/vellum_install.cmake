# Install rules (issue #14): headers under include/vellum/<module>/, the libraries, the vellum
# CLI and its man page, the CMake package (find_package(Vellum 0.2 CONFIG) → Vellum::vellum and
# Vellum::<module>), vellum.pc for pkg-config, and a Debian package through CPack.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

get_property(vellum_modules GLOBAL PROPERTY VELLUM_MODULES)
set(vellum_targets vellum_all)
foreach(module IN LISTS vellum_modules)
    list(APPEND vellum_targets vellum_${module})
    install(DIRECTORY ${PROJECT_SOURCE_DIR}/${module}/include/
            DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT dev)
endforeach()
install(FILES ${PROJECT_BINARY_DIR}/generated/include/vellum/version.h
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/vellum COMPONENT dev)
install(TARGETS ${vellum_targets} EXPORT VellumTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT dev
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT runtime
                NAMELINK_COMPONENT dev
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
if(TARGET vellum)
    install(TARGETS vellum RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)
    install(FILES ${PROJECT_SOURCE_DIR}/docs/vellum.1
            DESTINATION ${CMAKE_INSTALL_MANDIR}/man1 COMPONENT runtime)
endif()
install(FILES ${PROJECT_SOURCE_DIR}/LICENSE DESTINATION ${CMAKE_INSTALL_DOCDIR})

# The CMake package. The config file finds what the exported targets name (for a static
# Vellum, the private dependencies too: they are linked into the caller's program).
set(VELLUM_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/Vellum)
install(EXPORT VellumTargets NAMESPACE Vellum:: DESTINATION ${VELLUM_CMAKE_DIR} COMPONENT dev)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/VellumConfig.cmake.in
    ${PROJECT_BINARY_DIR}/VellumConfig.cmake INSTALL_DESTINATION ${VELLUM_CMAKE_DIR})
# 0.x: a minor version may break the API, so 0.2 accepts 0.2.* only.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/VellumConfigVersion.cmake
    COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/VellumConfig.cmake
              ${PROJECT_BINARY_DIR}/VellumConfigVersion.cmake
        DESTINATION ${VELLUM_CMAKE_DIR} COMPONENT dev)

# vellum.pc: the libraries in link order (dependents first). The dependencies go to
# Requires.private / Libs.private, as pkg-config's convention has it: a shared Vellum carries
# them itself (`pkg-config --libs vellum`), a static one needs them on the caller's link line
# (`pkg-config --static --libs vellum`).
set(vellum_pc_modules svg gl_backend cairo_ref scene text fill image vector base)
set(VELLUM_PC_LIBS "")
foreach(module IN LISTS vellum_pc_modules)
    if(module IN_LIST vellum_modules)
        string(APPEND VELLUM_PC_LIBS " -lvellum_${module}")
    endif()
endforeach()
set(VELLUM_PC_REQUIRES_PRIVATE "cairo cairo-ft freetype2 harfbuzz fontconfig libpng libjpeg")
if("svg" IN_LIST vellum_modules)
    string(APPEND VELLUM_PC_REQUIRES_PRIVATE " libxml-2.0 zlib")
endif()
set(VELLUM_PC_LIBS_PRIVATE "")
if("gl_backend" IN_LIST vellum_modules)
    string(APPEND VELLUM_PC_REQUIRES_PRIVATE " egl")
    set(VELLUM_PC_LIBS_PRIVATE "-ldl -lpthread")
endif()
file(RELATIVE_PATH VELLUM_PC_TO_PREFIX /p/${CMAKE_INSTALL_LIBDIR}/pkgconfig /p)
string(REGEX REPLACE "/$" "" VELLUM_PC_TO_PREFIX "${VELLUM_PC_TO_PREFIX}")
configure_file(${PROJECT_SOURCE_DIR}/cmake/vellum.pc.in ${PROJECT_BINARY_DIR}/vellum.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/vellum.pc
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig COMPONENT dev)

# cpack -G DEB: one package with the CLI, headers, libraries and the CMake/pkg-config files.
set(CPACK_PACKAGE_NAME vellum)
set(CPACK_PACKAGE_VENDOR "The Vellum authors")
set(CPACK_PACKAGE_CONTACT "The Vellum authors <vellum@example.invalid>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_RESOURCE_FILE_LICENSE ${PROJECT_SOURCE_DIR}/LICENSE)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION graphics)
# The shared libraries' and the CLI's own needs come from dpkg-shlibdeps; the -dev packages
# are what the installed headers, static archives, vellum.pc and VellumConfig.cmake need.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(vellum_deb_depends "libcairo2-dev, libfreetype-dev, libharfbuzz-dev, libfontconfig-dev, \
libpng-dev, libjpeg62-turbo-dev, libglm-dev, pkg-config")
if("svg" IN_LIST vellum_modules)
    string(APPEND vellum_deb_depends ", libxml2-dev, zlib1g-dev")
endif()
if("gl_backend" IN_LIST vellum_modules)
    # libOSMesa is opened at run time (gl_context.cpp), so shlibdeps cannot see it.
    string(APPEND vellum_deb_depends ", libegl-dev, libosmesa6, libegl-mesa0, libgl1-mesa-dri")
endif()
set(CPACK_DEBIAN_PACKAGE_DEPENDS "${vellum_deb_depends}")
set(CPACK_GENERATOR DEB)
include(CPack)
