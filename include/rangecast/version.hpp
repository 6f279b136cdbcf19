// rangecast/version.hpp: the library's version, for programs to test. The
// build (CMakeLists.txt) reads it from here, so that the package's version
// (rangecast-config-version.cmake, find_package(rangecast 0.1)) is this one.
#pragma once

#define RANGECAST_VERSION_MAJOR 0
#define RANGECAST_VERSION_MINOR 1
#define RANGECAST_VERSION_PATCH 0
/// "major.minor.patch"
#define RANGECAST_VERSION "0.1.0"
