# A user's project: rangecast through find_package (after cmake --install) or
# add_subdirectory, chosen by RANGECAST_SOURCE_DIR. `numbers` uses only the
# number types and root finders (no GLM); `renders` renders with the ray
# caster (rangecast::raycast, which brings GLM), unless CONSUMER_RENDERS is off.
cmake_minimum_required(VERSION 3.20)
project(rangecast_consumer LANGUAGES CXX)
option(CONSUMER_RENDERS "Build the consumer that renders (needs GLM)" ON)
if(RANGECAST_SOURCE_DIR)
  add_subdirectory(${RANGECAST_SOURCE_DIR} rangecast)
elseif(CONSUMER_RENDERS)
  find_package(rangecast 0.1 REQUIRED CONFIG COMPONENTS raycast)
else()
  find_package(rangecast 0.1 REQUIRED CONFIG)
endif()
add_executable(numbers numbers.cpp)
target_link_libraries(numbers PRIVATE rangecast::rangecast)
# Installed: the version find_package found must be the headers' RANGECAST_VERSION.
if(rangecast_VERSION)
  target_compile_definitions(numbers PRIVATE "CONSUMER_FOUND_VERSION=\"${rangecast_VERSION}\"")
endif()
if(CONSUMER_RENDERS)
  find_package(Threads REQUIRED)
  add_executable(renders renders.cpp)
  target_link_libraries(renders PRIVATE rangecast::raycast Threads::Threads)
endif()
