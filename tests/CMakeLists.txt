find_package(Catch2 REQUIRED)
find_package(glm REQUIRED)
find_package(Threads REQUIRED)

# Catch2 v3 brings its own main; v2 (Debian 12) gets ours, built once.
if(Catch2_VERSION VERSION_GREATER_EQUAL 3)
  add_library(rangecast_test_main INTERFACE)
  target_link_libraries(rangecast_test_main INTERFACE Catch2::Catch2WithMain)
else()
  add_library(rangecast_test_main STATIC catch_main.cpp)
  target_link_libraries(rangecast_test_main PUBLIC Catch2::Catch2)
endif()

# One executable per header it mirrors, one CTest test per executable.
function(rangecast_add_test name)
  add_executable(${name} ${name}.cpp ${ARGN})
  target_link_libraries(${name} PRIVATE rangecast::rangecast rangecast_warnings rangecast_test_main)
  add_test(NAME ${name} COMMAND ${name})
endfunction()

rangecast_add_test(rounding_test)
rangecast_add_test(interval_test)
rangecast_add_test(affine_test)
rangecast_add_test(dual_test)
rangecast_add_test(roots_test)
rangecast_add_test(shared_api_test)
rangecast_add_test(surfaces_test)
target_link_libraries(surfaces_test PRIVATE glm::glm)
rangecast_add_test(raycast_test)
target_link_libraries(raycast_test PRIVATE glm::glm Threads::Threads)

# rangecast-render's command line: bad inputs, a good run, --list, --help.
# examples/ comes first in the top-level CMakeLists, so the target is known here.
if(TARGET rangecast-render)
  find_program(RANGECAST_OIIOTOOL oiiotool)
  add_test(NAME cli COMMAND ${CMAKE_COMMAND} -DRENDER=$<TARGET_FILE:rangecast-render>
    -DOIIOTOOL=${RANGECAST_OIIOTOOL} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli_test
    -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.cmake)
endif()

# The package as a user gets it: install + find_package, and add_subdirectory.
add_test(NAME package COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR}
  -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/package/check.cmake)

# The README's examples still compile and give their answers.
if(TARGET quickstart)
  add_test(NAME quickstart COMMAND quickstart)
endif()

# Where methods fail (issue 7): each case of docs/stability.md, asserted.
rangecast_add_test(stability_test)
target_link_libraries(stability_test PRIVATE glm::glm Threads::Threads)
