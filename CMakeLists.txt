cmake_minimum_required(VERSION 3.20)
# The version is include/rangecast/version.hpp's, for programs and the package alike.
file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/include/rangecast/version.hpp rangecast_version_line
  REGEX "^#define RANGECAST_VERSION \"[0-9]+\\.[0-9]+\\.[0-9]+\"$")
string(REGEX MATCH "[0-9]+\\.[0-9]+\\.[0-9]+" rangecast_version "${rangecast_version_line}")
if(NOT rangecast_version)
  message(FATAL_ERROR "include/rangecast/version.hpp: no RANGECAST_VERSION \"x.y.z\" line")
endif()
project(rangecast VERSION ${rangecast_version}
  DESCRIPTION "Interval and affine arithmetic, root finders and a ray caster for implicit surfaces"
  LANGUAGES CXX)

if(CMAKE_CURRENT_SOURCE_DIR STREQUAL CMAKE_SOURCE_DIR)
  set(rangecast_is_top_level ON)
else()
  set(rangecast_is_top_level OFF)
endif()

# The parts beyond the headers. AUTO (the default when rangecast is the
# top-level project) builds a part if its dependencies are found and says
# why not otherwise; ON requires them; OFF (the default under
# add_subdirectory) skips the part. The library itself needs only CMake.
if(rangecast_is_top_level)
  set(rangecast_part_default AUTO)
else()
  set(rangecast_part_default OFF)
endif()
set(RANGECAST_BUILD_TESTS ${rangecast_part_default} CACHE STRING
  "Build the tests: AUTO, ON or OFF (needs Catch2, GLM)")
set(RANGECAST_BUILD_EXAMPLES ${rangecast_part_default} CACHE STRING
  "Build the examples, rangecast-render among them: AUTO, ON or OFF (needs GLM, OpenImageIO, CLI11)")
set(RANGECAST_BUILD_BENCHMARKS ${rangecast_part_default} CACHE STRING
  "Build the benchmarks: AUTO, ON or OFF (needs GLM, OpenImageIO, CLI11, Google Benchmark, Boost)")
option(RANGECAST_INSTALL "Generate the install target" ${rangecast_is_top_level})
foreach(part TESTS EXAMPLES BENCHMARKS)
  set_property(CACHE RANGECAST_BUILD_${part} PROPERTY STRINGS AUTO ON OFF)
endforeach()

include(GNUInstallDirs)
include(cmake/parts.cmake)

# ---- the library: header-only ----
# rangecast::rangecast: number types, dual numbers, root finders (standard
# library only). rangecast::raycast adds GLM for scene.hpp, raycast.hpp and
# surfaces.hpp.
add_library(rangecast INTERFACE)
add_library(rangecast::rangecast ALIAS rangecast)
target_compile_features(rangecast INTERFACE cxx_std_20)
target_include_directories(rangecast INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)

# The installed package always has rangecast::raycast (headers only; its
# config finds GLM where it is used). In this build tree the target exists
# only when GLM is found: without GLM, a target that links it is refused at
# configure time, after the message below says why.
find_package(glm QUIET)
add_library(rangecast_raycast INTERFACE)
set_target_properties(rangecast_raycast PROPERTIES EXPORT_NAME raycast)
if(TARGET glm::glm)
  add_library(rangecast::raycast ALIAS rangecast_raycast)
  target_link_libraries(rangecast_raycast INTERFACE rangecast glm::glm)
else()
  target_link_libraries(rangecast_raycast INTERFACE rangecast $<INSTALL_INTERFACE:glm::glm>)
  message(STATUS "rangecast: GLM not found: rangecast::raycast (scene.hpp, raycast.hpp, "
    "surfaces.hpp) is not defined in this build; it is installed all the same (Debian: libglm-dev)")
endif()

# Warnings for our own targets only; users choose their own.
add_library(rangecast_warnings INTERFACE)
target_compile_options(rangecast_warnings INTERFACE
  "$<$<CXX_COMPILER_ID:GNU,Clang,AppleClang>:-Wall;-Wextra;-Wpedantic>"
  $<$<CXX_COMPILER_ID:MSVC>:/W4>)

# The API reference, an optional target `docs` (Doxygen: scripts/setup
# installs it): docs/reference/Doxyfile.in says what it takes in and that an
# undocumented public name fails it.
if(rangecast_is_top_level)
  find_program(RANGECAST_DOXYGEN doxygen)
  if(RANGECAST_DOXYGEN)
    set(RANGECAST_DOCS_OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/docs)
    configure_file(docs/reference/Doxyfile.in ${CMAKE_CURRENT_BINARY_DIR}/Doxyfile @ONLY)
    add_custom_target(docs
      COMMAND ${RANGECAST_DOXYGEN} ${CMAKE_CURRENT_BINARY_DIR}/Doxyfile
      COMMAND ${CMAKE_COMMAND} -E echo "API reference: ${RANGECAST_DOCS_OUTPUT}/html/index.html"
      WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
      COMMENT "Doxygen: the API reference from the headers"
      VERBATIM)
  else()
    add_custom_target(docs
      COMMAND ${CMAKE_COMMAND} -E echo "docs: Doxygen not found (Debian: doxygen; scripts/setup installs it)"
      COMMAND ${CMAKE_COMMAND} -E false
      VERBATIM)
  endif()
endif()

if(rangecast_is_top_level AND NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Examples before tests: tests/ checks rangecast-render's command line if it
# is built; benchmarks after tests: their smoke runs are tests.
if(rangecast_is_top_level)
  enable_testing()
endif()
rangecast_part(EXAMPLES examples)
rangecast_part(TESTS tests)
rangecast_part(BENCHMARKS bench)

# ---- install: find_package(rangecast) after cmake --install ----
if(RANGECAST_INSTALL)
  include(CMakePackageConfigHelpers)
  set(rangecast_cmake_dir ${CMAKE_INSTALL_DATADIR}/cmake/rangecast)
  install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(TARGETS rangecast rangecast_raycast EXPORT rangecast-targets)
  install(EXPORT rangecast-targets NAMESPACE rangecast:: DESTINATION ${rangecast_cmake_dir})
  configure_package_config_file(cmake/rangecast-config.cmake.in
    ${CMAKE_CURRENT_BINARY_DIR}/rangecast-config.cmake
    INSTALL_DESTINATION ${rangecast_cmake_dir})
  # Header-only: one package serves every architecture.
  write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/rangecast-config-version.cmake
    COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
  install(FILES
    ${CMAKE_CURRENT_BINARY_DIR}/rangecast-config.cmake
    ${CMAKE_CURRENT_BINARY_DIR}/rangecast-config-version.cmake
    DESTINATION ${rangecast_cmake_dir})
endif()
