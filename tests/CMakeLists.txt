rangecast_find(Catch2)
rangecast_find(glm)
rangecast_find(Boost 1.74) # header-only: exact rationals for the narrowing's promises
rangecast_find(Threads)

# One test binary from many small files (Catch2's own layout): no file
# dominates the build, the two cores compile side by side, and each file is
# a CTest test of its own, selected by Catch's filename tag. COST is each
# file's seconds in the build that runs it in scripts/test (sanitize; tools
# for the three render tests), so that ctest -j starts the long ones first.
set(rangecast_test_files
  # file                     COST
  rounding_test              1
  interval_known_test        1
  interval_edge_test         2
  interval_random_test       4
  interval_itf1788_test      1
  empty_set_test             2
  qualified_calls_test       2
  affine_test                2
  dual_test                  2
  packet_test                4
  io_test                    1
  headers_test               1
  shared_api_interval_test   10
  shared_api_affine_test     12
  shared_api_affine_wide_test 14
  shared_api_dual_test       12
  shared_api_reduced_test    12
  roots_first_test           1
  roots_edge_test            1
  roots_narrow_test          5
  roots_promises_test        1
  roots_domain_test          1
  roots_all_test             1
  roots_termination_test     2
  roots_stats_test           1
  roots_sphere_test          2
  surfaces_test              1
  expression_parse_test      5
  expression_fuzz_test       3
  expression_eval_test       1
  expression_vm_test         1
  expression_render_test     1
  tape_test                  2
  record_test                1
  accuracy_measure_test      1
  raycast_test               4
  raycast_catalog_test       6
  raycast_beam_test          6
  raycast_beam_random_test   4
  raycast_beam_views_test    3
  raycast_shrink_test        4
  raycast_packets_test       6
  raycast_options_test       4
  stability_rays_test        1
  stability_domain_test      1
  stability_degenerate_test  1
  stability_views_test       3
  stability_cancellation_test 7)

# RANGECAST_TEST_SCOPE=numbers keeps the number types' tests only (the
# native preset runs them on code built for FMA); renders keeps those that
# render with the catalog's ray casters (the tools preset runs them on the
# renderer's own -O3 code), without-renders all others (the sanitize preset
# runs them: the same frames under AddressSanitizer would need the eighteen
# casters built again, for a fifth of its time).
set(RANGECAST_TEST_SCOPE all CACHE STRING
  "all; numbers: the number types' tests; renders: those that render with the catalog; without-renders: the others")
set_property(CACHE RANGECAST_TEST_SCOPE PROPERTY STRINGS all numbers renders without-renders)
set(rangecast_number_tests rounding_test interval_known_test interval_edge_test interval_itf1788_test
  interval_random_test empty_set_test qualified_calls_test affine_test dual_test packet_test io_test headers_test shared_api_interval_test
  shared_api_affine_test shared_api_affine_wide_test shared_api_dual_test shared_api_reduced_test
  roots_narrow_test)
set(rangecast_render_tests raycast_catalog_test raycast_beam_test expression_render_test
  raycast_packets_test)

set(rangecast_test_sources)
set(rangecast_test_names)
set(rangecast_test_costs)
list(LENGTH rangecast_test_files n)
math(EXPR last "${n} - 1")
foreach(i RANGE 0 ${last} 2)
  math(EXPR j "${i} + 1")
  list(GET rangecast_test_files ${i} name)
  list(GET rangecast_test_files ${j} cost)
  if((RANGECAST_TEST_SCOPE STREQUAL "numbers" AND NOT name IN_LIST rangecast_number_tests) OR
     (RANGECAST_TEST_SCOPE STREQUAL "renders" AND NOT name IN_LIST rangecast_render_tests) OR
     (RANGECAST_TEST_SCOPE STREQUAL "without-renders" AND name IN_LIST rangecast_render_tests))
    continue()
  endif()
  list(APPEND rangecast_test_sources ${name}.cpp)
  list(APPEND rangecast_test_names ${name})
  list(APPEND rangecast_test_costs ${cost})
endforeach()

add_executable(rangecast_tests ${rangecast_test_sources})
# headers_test checks version.hpp against the version the build read from it.
target_compile_definitions(rangecast_tests PRIVATE
  "RANGECAST_PACKAGE_VERSION=\"${PROJECT_VERSION}\"")
target_link_libraries(rangecast_tests PRIVATE rangecast::raycast rangecast_warnings Threads::Threads
  Boost::headers)
# The catalog and beam tests render with the renderer's own ray casters.
if(RANGECAST_TEST_SCOPE STREQUAL "all" OR RANGECAST_TEST_SCOPE STREQUAL "renders")
  rangecast_catalog()
  target_link_libraries(rangecast_tests PRIVATE rangecast_catalog)
endif()
# The tests check what the code computes, not how fast: -O1 builds them in
# half of -O3's time and two thirds of -O2's. Optimised code is tested all
# the same: the ray casters the catalog and beam tests render with are the
# renderer's (rangecast_catalog, -O3), and the native preset builds the
# number types' tests with Clang at -O2 for AVX2 + FMA (-ffp-contract=fast
# fuses a*b + c only in optimised code: Clang's from -O1 up, GCC's from -O2,
# so the contraction check below needs that much).
set(RANGECAST_TEST_OPTIMIZATION -O1 CACHE STRING
  "The tests' optimisation flag in Release builds with GCC or Clang (the native preset: -O2)")
target_compile_options(rangecast_tests PRIVATE
  $<$<AND:$<CONFIG:Release>,$<CXX_COMPILER_ID:GNU,Clang,AppleClang>>:${RANGECAST_TEST_OPTIMIZATION}>)
# The native preset says the compiler fuses a*b + c there; rounding_test
# checks that it did, so that preset cannot quietly stop testing contraction.
option(RANGECAST_TEST_EXPECT_CONTRACTION "The tests assert that a*b + c compiles to a fused multiply-add" OFF)
if(RANGECAST_TEST_EXPECT_CONTRACTION)
  set_property(SOURCE rounding_test.cpp APPEND PROPERTY COMPILE_DEFINITIONS
    RANGECAST_TEST_EXPECT_CONTRACTION=1)
endif()
# Tests that share a definition with a benchmark find it in bench/: the
# stability tests assert the cases of bench/stability/cases.hpp, which the
# report shows; the beam, shrink, options and record tests judge frames by
# bench/agreement.hpp, as bench/speed does; the accuracy test checks
# bench/accuracy.hpp, bench/accuracy's error measure.
set(rangecast_bench_sharing_sources ${rangecast_test_sources})
list(FILTER rangecast_bench_sharing_sources INCLUDE REGEX "^(stability_|raycast_beam_|raycast_shrink_|raycast_options_|record_|accuracy_)")
if(rangecast_bench_sharing_sources)
  set_source_files_properties(${rangecast_bench_sharing_sources} PROPERTIES
    INCLUDE_DIRECTORIES ${PROJECT_SOURCE_DIR}/bench)
endif()
# The IEEE 1788 test vectors (ITF1788) are read at run time from the source tree.
set_source_files_properties(interval_itf1788_test.cpp PROPERTIES
  COMPILE_DEFINITIONS "RANGECAST_ITF1788_DIR=\"${CMAKE_CURRENT_SOURCE_DIR}/data/itf1788\"")
# Fidget's models, kept in models/, are read at run time from the source tree.
set_source_files_properties(expression_vm_test.cpp PROPERTIES
  COMPILE_DEFINITIONS "RANGECAST_MODELS_DIR=\"${PROJECT_SOURCE_DIR}/models\"")
# Catch2 v3 brings its own main; v2 (Debian 12) gets ours. The test
# framework itself needs no sanitizer, and is the dearest file to compile
# with one.
if(Catch2_VERSION VERSION_GREATER_EQUAL 3)
  target_link_libraries(rangecast_tests PRIVATE Catch2::Catch2WithMain)
else()
  target_sources(rangecast_tests PRIVATE catch_main.cpp)
  target_link_libraries(rangecast_tests PRIVATE Catch2::Catch2)
  set_source_files_properties(catch_main.cpp PROPERTIES
    COMPILE_OPTIONS $<$<CXX_COMPILER_ID:GNU,Clang,AppleClang>:-fno-sanitize=all>)
endif()

foreach(name cost IN ZIP_LISTS rangecast_test_names rangecast_test_costs)
  add_test(NAME ${name} COMMAND rangecast_tests --filenames-as-tags "[#${name}]")
  set_tests_properties(${name} PROPERTIES COST ${cost})
endforeach()

# rangecast-render's command line: bad inputs, a good run, --list, --help.
# examples/ comes first in the top-level CMakeLists, so the target is known here.
if(TARGET rangecast-render)
  find_program(RANGECAST_OIIOTOOL oiiotool)
  add_test(NAME cli COMMAND ${CMAKE_COMMAND} -DRENDER=$<TARGET_FILE:rangecast-render>
    -DOIIOTOOL=${RANGECAST_OIIOTOOL} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli_test
    -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.cmake)
  set_tests_properties(cli PROPERTIES COST 28)
endif()

if(RANGECAST_TEST_SCOPE STREQUAL "numbers")
  return()
endif()

# The package as a user gets it: install + find_package, and add_subdirectory;
# the number types on a machine without GLM; the headers under -ffast-math.
# (The sanitize preset turns it off: it checks the packaging, which the
# tools preset does.)
option(RANGECAST_PACKAGE_TEST "Test the installed package and add_subdirectory" ON)
if(RANGECAST_PACKAGE_TEST)
  add_test(NAME package COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR}
    -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DCXX=${CMAKE_CXX_COMPILER}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/package/check.cmake)
  set_tests_properties(package PROPERTIES COST 10)
endif()

# The API reference builds without a warning (the tools preset, where the
# package test runs too).
if(RANGECAST_PACKAGE_TEST AND RANGECAST_DOXYGEN)
  add_test(NAME docs COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/docs_check.cmake)
  set_tests_properties(docs PROPERTIES COST 8)
elseif(RANGECAST_PACKAGE_TEST)
  message(STATUS "docs test: skipped (no doxygen; scripts/setup installs it)")
endif()

# The README's examples still compile and give their answers.
if(TARGET quickstart)
  add_test(NAME quickstart COMMAND quickstart)
endif()
