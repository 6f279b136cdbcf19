# rangecast_catalog: the Table 1 ray casters (every surface, arithmetic and
# rounding; catalog_render.hpp), compiled once, one arithmetic per
# translation unit, for whichever of the renderer, the benchmarks and the
# tests is built: each would otherwise compile the same casters again.
# Added by rangecast_catalog() (cmake/parts.cmake) from the part that needs
# it first, once that part has found GLM.
add_library(rangecast_catalog STATIC
  catalog_render_ia.cpp
  catalog_render_aa.cpp
  catalog_render_raa.cpp)
target_include_directories(rangecast_catalog PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rangecast_catalog PUBLIC rangecast::raycast PRIVATE rangecast_warnings)
# The tools preset builds everything else at -O1, the casters as release does.
if(RANGECAST_CATALOG_COMPILE_OPTIONS)
  target_compile_options(rangecast_catalog PRIVATE ${RANGECAST_CATALOG_COMPILE_OPTIONS})
endif()
