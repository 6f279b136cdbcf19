# The package as users get it. Run by CTest with BUILD_DIR (a configured
# rangecast build), SOURCE_DIR and CXX (the compiler):
# 1. rangecast configured with none of its optional dependencies (they turn
#    their parts off) installs with CMake alone;
# 2. from that prefix and from BUILD_DIR's install, and through
#    add_subdirectory, consumers build and run: one that uses only the number
#    types on a machine without GLM, one that renders; add_subdirectory
#    without GLM refuses the one that renders, saying why;
# 3. the headers refuse -ffast-math and -ffinite-math-only, with the reason,
#    and RANGECAST_NO_DISPATCH leaves no AVX2 copy;
# 4. a callable of the wrong shape is refused at the call, in one error.
set(work ${BUILD_DIR}/package-check)
file(REMOVE_RECURSE ${work})
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
  set(run_output "${out}${err}" PARENT_SCOPE)
endfunction()

# 1. Nothing but CMake: every optional dependency hidden.
set(hidden)
foreach(package Catch2 glm OpenImageIO CLI11 benchmark Boost Threads)
  list(APPEND hidden -DCMAKE_DISABLE_FIND_PACKAGE_${package}=ON)
endforeach()
run(${CMAKE_COMMAND} -S ${SOURCE_DIR} -B ${work}/bare -G Ninja ${hidden})
foreach(part tests examples benchmarks)
  if(NOT run_output MATCHES "not building the ${part}")
    message(FATAL_ERROR "configuring without dependencies did not say the ${part} are off:\n${run_output}")
  endif()
endforeach()
run(${CMAKE_COMMAND} --install ${work}/bare --prefix ${work}/bare-prefix)
message(STATUS "configured and installed with CMake alone: ok")

# 2. Consumers.
run(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${work}/prefix)
foreach(mode bare-prefix prefix add_subdirectory no-glm)
  set(how -DCONSUMER_RENDERS=ON)
  if(mode STREQUAL add_subdirectory)
    list(APPEND how -DRANGECAST_SOURCE_DIR=${SOURCE_DIR})
  elseif(mode STREQUAL no-glm)
    set(how -DCMAKE_PREFIX_PATH=${work}/bare-prefix -DCONSUMER_RENDERS=OFF
      -DCMAKE_DISABLE_FIND_PACKAGE_glm=ON)
  else()
    list(APPEND how -DCMAKE_PREFIX_PATH=${work}/${mode})
  endif()
  run(${CMAKE_COMMAND} -S ${SOURCE_DIR}/tests/package -B ${work}/${mode} -G Ninja ${how})
  run(${CMAKE_COMMAND} --build ${work}/${mode})
  run(${work}/${mode}/numbers)
  if(NOT mode STREQUAL no-glm)
    run(${work}/${mode}/renders)
  endif()
  message(STATUS "consumer via ${mode}: ok")
endforeach()
# Without GLM, add_subdirectory defines no rangecast::raycast: a consumer
# that renders is refused when configured, after rangecast said why.
execute_process(COMMAND ${CMAKE_COMMAND} -S ${SOURCE_DIR}/tests/package -B ${work}/no-glm-subdirectory
  -G Ninja -DRANGECAST_SOURCE_DIR=${SOURCE_DIR} -DCMAKE_DISABLE_FIND_PACKAGE_glm=ON
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc EQUAL 0 OR NOT out MATCHES "GLM not found: rangecast::raycast [^\n]* is not defined"
   OR NOT err MATCHES "rangecast::raycast[ \n]+but the target was not found")
  message(FATAL_ERROR "add_subdirectory without GLM: expected rangecast::raycast undefined, and why:\n${out}\n${err}")
endif()
message(STATUS "add_subdirectory without GLM refuses rangecast::raycast: ok")

# 3. Flags that break enclosures are refused at compile time, with the reason.
file(WRITE ${work}/fast.cpp "#include <rangecast/interval.hpp>\nint main() {}\n")
foreach(flag -ffast-math -Ofast -ffinite-math-only -freciprocal-math -fno-signed-zeros)
  execute_process(COMMAND ${CXX} -std=c++20 ${flag} -I${SOURCE_DIR}/include
    -c ${work}/fast.cpp -o ${work}/fast.o RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(rc EQUAL 0 OR NOT err MATCHES "rangecast: built with")
    message(FATAL_ERROR "the headers compiled with ${flag}, or refused it without saying why:\n${err}")
  endif()
endforeach()
message(STATUS "fast-math refused: ok")

# RANGECAST_NO_DISPATCH leaves no AVX2 copy to run.
file(WRITE ${work}/dispatch.cpp [=[
#include <rangecast/interval.hpp>
static_assert(!RANGECAST_AVX2_DISPATCH, "RANGECAST_NO_DISPATCH left the AVX2 copies in");
int main() { return rangecast::detail::avx2_dispatch() ? 1 : 0; }
]=])
run(${CXX} -std=c++20 -DRANGECAST_NO_DISPATCH -I${SOURCE_DIR}/include ${work}/dispatch.cpp
  -o ${work}/dispatch)
run(${work}/dispatch)
message(STATUS "RANGECAST_NO_DISPATCH: ok")

# 4. A callable of the wrong shape: one error, the library's sentence.
file(WRITE ${work}/shape.cpp [=[
#include <rangecast/raycast.hpp>
int main() {
  using namespace rangecast;
  const auto two = [](auto x, auto y) { return x * y; };
#if defined(FIRST_ROOT)
  first_root(two, 0.0, 1.0);
#elif defined(ALL_ROOTS)
  all_roots<interval<>>(two, 0.0, 1.0);
#elif defined(RENDER_X)
  render<affine<double, 1>>(two, scene{});
#elif defined(RENDER_ROUNDING)
  render<rounding::outward>(two, scene{});
#else
  render(two, scene{});
#endif
}
]=])
foreach(call FIRST_ROOT ALL_ROOTS RENDER_X RENDER_ROUNDING RENDER)
  execute_process(COMMAND ${CXX} -std=c++20 -D${call} -I${SOURCE_DIR}/include -fsyntax-only
    ${work}/shape.cpp RESULT_VARIABLE rc ERROR_VARIABLE err)
  string(REGEX MATCHALL "error:" errors "${err}")
  list(LENGTH errors count)
  # GCC: "static assertion failed: rangecast::..."; Clang 14 quotes the
  # message after the requirement, later Clangs put it after a colon.
  if(rc EQUAL 0 OR NOT count EQUAL 1
     OR NOT err MATCHES "static(_assert| assertion) failed[^\n]*(: |\")rangecast::[a-z_]+(<X>)?: ")
    message(FATAL_ERROR "${call} with a two-argument callable: expected one error from rangecast, got ${count}:\n${err}")
  endif()
endforeach()
message(STATUS "callables of the wrong shape refused in one error: ok")
