rangecast_find(glm)
rangecast_find(OpenImageIO)
include(${PROJECT_SOURCE_DIR}/cmake/mend-openimageio.cmake)
rangecast_find(CLI11)
rangecast_find(Threads)

# The paper's dependency example: interval arithmetic only, no other dependency.
add_executable(dependency dependency.cpp)
target_link_libraries(dependency PRIVATE rangecast::rangecast rangecast_warnings)

# The renderer: the Table 1 surfaces, or an equation given as text, into image
# files. Its ray casters are compiled one arithmetic per translation unit for
# the catalog (catalog/catalog_render.hpp) and in one of their own for equations
# (equation_render.hpp).
rangecast_catalog()
add_executable(rangecast-render render.cpp equation_render.cpp)
target_link_libraries(rangecast-render PRIVATE rangecast_catalog rangecast_warnings
  OpenImageIO::OpenImageIO CLI11::CLI11 Threads::Threads)
# OPTIONAL: installing the library must not need the renderer built first.
install(TARGETS rangecast-render OPTIONAL)

# The README's examples, run by the tests.
add_executable(quickstart quickstart.cpp)
target_link_libraries(quickstart PRIVATE rangecast::raycast rangecast_warnings Threads::Threads)
