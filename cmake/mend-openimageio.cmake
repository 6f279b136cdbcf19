# Mends OpenImageIO::OpenImageIO for Debian 12, after rangecast_find(OpenImageIO):
# its package config lists /usr/include/opencv4 among the include directories
# even when OpenCV's headers are not installed, and CMake refuses a target
# with a missing path.
if(TARGET OpenImageIO::OpenImageIO)
  get_target_property(_oiio_includes OpenImageIO::OpenImageIO INTERFACE_INCLUDE_DIRECTORIES)
  set(_oiio_existing)
  foreach(_dir IN LISTS _oiio_includes)
    if(EXISTS "${_dir}" OR _dir MATCHES "^\\$<")
      list(APPEND _oiio_existing "${_dir}")
    endif()
  endforeach()
  set_target_properties(OpenImageIO::OpenImageIO PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES "${_oiio_existing}")
endif()
