# The optional parts of the build (tests, examples, benchmarks) and how they
# find what they need.
#
# rangecast_part(PART dir) adds dir when RANGECAST_BUILD_<PART> is ON or AUTO.
# Inside it, rangecast_find(<package> [find_package arguments]) finds one
# dependency: under ON a missing one is an error; under AUTO it says what is
# missing and leaves the directory, so the part is simply not built.

function(rangecast_part part dir)
  set(value "${RANGECAST_BUILD_${part}}")
  string(TOUPPER "${value}" value)
  if(NOT value MATCHES "^(AUTO|ON|OFF|TRUE|FALSE|YES|NO|1|0)$")
    message(FATAL_ERROR "RANGECAST_BUILD_${part} must be AUTO, ON or OFF, got '${value}'")
  endif()
  if(value MATCHES "^(OFF|FALSE|NO|0)$")
    return()
  endif()
  set(rangecast_part ${part})
  set(rangecast_part_required OFF)
  if(NOT value STREQUAL AUTO)
    set(rangecast_part_required ON)
  endif()
  add_subdirectory(${dir})
endfunction()

macro(rangecast_find package)
  if(rangecast_part_required)
    find_package(${package} ${ARGN} REQUIRED)
  else()
    find_package(${package} ${ARGN} QUIET)
    if(NOT ${package}_FOUND)
      string(TOLOWER "${rangecast_part}" _rangecast_part_name)
      message(STATUS "rangecast: not building the ${_rangecast_part_name}: ${package} not found "
        "(scripts/setup installs it; RANGECAST_BUILD_${rangecast_part}=OFF silences this)")
      return()
    endif()
  endif()
endmacro()

# rangecast_catalog(): the library of the Table 1 ray casters (catalog/),
# for whichever of the renderer, the benchmarks and the tests is built;
# each part that links it calls this, and the first call adds it.
function(rangecast_catalog)
  if(NOT TARGET rangecast_catalog)
    add_subdirectory(${PROJECT_SOURCE_DIR}/catalog ${PROJECT_BINARY_DIR}/catalog)
  endif()
endfunction()
