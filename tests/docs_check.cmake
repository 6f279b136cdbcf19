# The API reference as a user builds it: `cmake --build <dir> --target docs`
# fails on any Doxygen warning (an undocumented public name among them), and
# must leave the reference's front page and the number types' pages.
execute_process(COMMAND ${CMAKE_COMMAND} --build ${BUILD_DIR} --target docs
  RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE out)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "docs target failed (${status}):\n${out}")
endif()
foreach(page index classrangecast_1_1interval classrangecast_1_1affine
             classrangecast_1_1reduced__affine)
  if(NOT EXISTS ${BUILD_DIR}/docs/html/${page}.html)
    message(FATAL_ERROR "docs: ${page}.html was not generated")
  endif()
endforeach()
