# Benchmarks: each binary prints the machine, the compiler and its flags, and
# medians over repetitions. The headers refuse fast-math, which would make
# both the enclosures and the timings meaningless.
rangecast_find(benchmark)
rangecast_find(Boost 1.74) # header-only: Boost.Interval, the reference
rangecast_find(glm)
rangecast_find(CLI11)
rangecast_find(Threads)
rangecast_find(OpenImageIO)
include(${PROJECT_SOURCE_DIR}/cmake/mend-openimageio.cmake)
rangecast_catalog()

# The flags the binary was built with, printed beside its timings.
string(TOUPPER "${CMAKE_BUILD_TYPE}" rangecast_build_type)
string(STRIP "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${rangecast_build_type}}" rangecast_build_flags)
set(rangecast_build_flags "${CMAKE_BUILD_TYPE}: ${rangecast_build_flags}")

# bench/arith: one inclusion evaluation, rangecast against Boost.Interval; a
# parsed equation's tape against the compiled equation (surfaces.hpp: GLM).
add_executable(rangecast_bench_arith arith.cpp)
set_target_properties(rangecast_bench_arith PROPERTIES OUTPUT_NAME arith)
target_link_libraries(rangecast_bench_arith PRIVATE
  rangecast::raycast rangecast_warnings benchmark::benchmark Boost::headers)
target_compile_definitions(rangecast_bench_arith PRIVATE
  "RANGECAST_BUILD_FLAGS=\"${rangecast_build_flags}\"")

# bench/speed: the renderer's speed, per-ray against beams, optionally beside Fidget.
add_executable(rangecast_bench_speed speed.cpp)
set_target_properties(rangecast_bench_speed PROPERTIES OUTPUT_NAME speed)
target_link_libraries(rangecast_bench_speed PRIVATE
  rangecast_catalog rangecast_warnings CLI11::CLI11 Threads::Threads)
target_compile_definitions(rangecast_bench_speed PRIVATE
  "RANGECAST_BUILD_FLAGS=\"${rangecast_build_flags}\"")

# bench/pixels: the pixel stage, the defaults against one double evaluation
# per pixel, at image sides 256 to 2048, optionally beside Fidget.
add_executable(rangecast_bench_pixels pixels.cpp)
set_target_properties(rangecast_bench_pixels PROPERTIES OUTPUT_NAME pixels)
target_link_libraries(rangecast_bench_pixels PRIVATE
  rangecast_catalog rangecast_warnings CLI11::CLI11 Threads::Threads)
target_compile_definitions(rangecast_bench_pixels PRIVATE
  "RANGECAST_BUILD_FLAGS=\"${rangecast_build_flags}\"")

# bench/models: models of min and max (unions of balls, Fidget's colonnade and
# bear, two of ours) as .vm text, optionally beside Fidget on the same text.
# It renders as rangecast-render --equation does: that camera and those ray
# casters (examples/equation_render.cpp). Generated models are written to
# the build tree for Fidget to read.
add_executable(rangecast_bench_models models.cpp ${PROJECT_SOURCE_DIR}/examples/equation_render.cpp)
set_target_properties(rangecast_bench_models PROPERTIES OUTPUT_NAME models)
target_include_directories(rangecast_bench_models PRIVATE ${PROJECT_SOURCE_DIR}/examples)
target_link_libraries(rangecast_bench_models PRIVATE
  rangecast::raycast rangecast_warnings CLI11::CLI11 Threads::Threads)
target_compile_definitions(rangecast_bench_models PRIVATE
  "RANGECAST_BUILD_FLAGS=\"${rangecast_build_flags}\""
  "RANGECAST_MODELS_DIR=\"${PROJECT_SOURCE_DIR}/models\""
  "RANGECAST_BENCH_MODELS_WORK=\"${CMAKE_CURRENT_BINARY_DIR}/model-files\"")

# The same arithmetic and render benchmarks built for AVX2 + FMA (x86-64-v3),
# where the compiler contracts a*b + c into one fused operation: arith-native
# and speed-native, run beside arith and speed by scripts/readme-results,
# which names them. Not part of `all`: no test runs them, and their own ray
# casters (the catalog's are built for the default target) are a tenth of
# the build.
include(CheckCXXCompilerFlag)
check_cxx_compiler_flag(-march=x86-64-v3 RANGECAST_HAVE_X86_64_V3)
if(RANGECAST_HAVE_X86_64_V3)
  add_executable(rangecast_bench_arith_native EXCLUDE_FROM_ALL arith.cpp)
  target_link_libraries(rangecast_bench_arith_native PRIVATE
    rangecast::raycast rangecast_warnings benchmark::benchmark Boost::headers)
  add_executable(rangecast_bench_speed_native EXCLUDE_FROM_ALL speed.cpp)
  target_link_libraries(rangecast_bench_speed_native PRIVATE
    rangecast::raycast rangecast_warnings CLI11::CLI11 Threads::Threads)
  foreach(bench arith speed)
    set_target_properties(rangecast_bench_${bench}_native PROPERTIES OUTPUT_NAME ${bench}-native)
    target_compile_options(rangecast_bench_${bench}_native PRIVATE -march=x86-64-v3)
    target_compile_definitions(rangecast_bench_${bench}_native PRIVATE RANGECAST_BENCH_NATIVE)
    target_compile_definitions(rangecast_bench_${bench}_native PRIVATE
      "RANGECAST_BUILD_FLAGS=\"${rangecast_build_flags} -march=x86-64-v3\"")
  endforeach()
endif()

# bench/tables: the paper's Tables 2 and 3 beside ours, with computed verdicts.
add_executable(rangecast_bench_tables tables.cpp)
set_target_properties(rangecast_bench_tables PROPERTIES OUTPUT_NAME tables)
target_link_libraries(rangecast_bench_tables PRIVATE
  rangecast_catalog rangecast_warnings CLI11::CLI11 Threads::Threads)
target_compile_definitions(rangecast_bench_tables PRIVATE
  "RANGECAST_BUILD_FLAGS=\"${rangecast_build_flags}\"")

# bench/accuracy: time against depth error while the tolerance sweeps; plot.py charts it.
add_executable(rangecast_bench_accuracy accuracy.cpp)
set_target_properties(rangecast_bench_accuracy PROPERTIES OUTPUT_NAME accuracy)
target_link_libraries(rangecast_bench_accuracy PRIVATE
  rangecast_catalog rangecast_warnings CLI11::CLI11 Threads::Threads)
target_compile_definitions(rangecast_bench_accuracy PRIVATE
  "RANGECAST_BUILD_FLAGS=\"${rangecast_build_flags}\"")

# bench/false_hits: hits before the surface, with and without refining unproven candidates.
add_executable(rangecast_bench_false_hits false_hits.cpp)
set_target_properties(rangecast_bench_false_hits PROPERTIES OUTPUT_NAME false_hits)
target_link_libraries(rangecast_bench_false_hits PRIVATE
  rangecast_catalog rangecast_warnings CLI11::CLI11 Threads::Threads)
target_compile_definitions(rangecast_bench_false_hits PRIVATE
  "RANGECAST_BUILD_FLAGS=\"${rangecast_build_flags}\"")

# bench/stability: where point methods and ours fail; writes docs/stability.md and its pictures.
# One file per concern (stability/*.hpp say which); the cases are the table the stability tests
# assert.
add_executable(rangecast_bench_stability stability/report.cpp stability/rows.cpp
  stability/pictures.cpp stability/roundings.cpp stability/marks.cpp)
set_target_properties(rangecast_bench_stability PROPERTIES OUTPUT_NAME stability)
target_include_directories(rangecast_bench_stability PRIVATE ${PROJECT_SOURCE_DIR}/examples)
target_link_libraries(rangecast_bench_stability PRIVATE
  rangecast::raycast rangecast_warnings CLI11::CLI11 Threads::Threads
  OpenImageIO::OpenImageIO)
target_compile_definitions(rangecast_bench_stability PRIVATE
  "RANGECAST_BUILD_FLAGS=\"${rangecast_build_flags}\"")

# Smoke runs (tiny images, one repetition): every cell present and finite, no timing checks.
if(TARGET rangecast_tests)
  # Debian's python3 has matplotlib (scripts/setup); a pyenv python3 first on PATH may not.
  find_program(RANGECAST_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
  find_program(RANGECAST_PYTHON python3)
  foreach(bench tables accuracy stability speed models pixels)
    add_test(NAME bench_${bench} COMMAND ${CMAKE_COMMAND}
      -DBENCH=$<TARGET_FILE:rangecast_bench_${bench}> -DNAME=${bench}
      -DWORK=${CMAKE_CURRENT_BINARY_DIR}/smoke/${bench} -DPYTHON=${RANGECAST_PYTHON}
      -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/smoke.cmake)
  endforeach()
endif()
