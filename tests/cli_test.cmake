# tests/cli_test.cmake: rangecast-render's command line, run by CTest as
#   cmake -DRENDER=<rangecast-render> -DOIIOTOOL=<oiiotool or empty> -DWORK=<dir> -P cli_test.cmake
# Every bad input: exit status 2, one line on stderr naming the problem (and
# the valid choices where there are choices), nothing on stdout, no file
# written. A good run: exit 0, readable images of the right size, no
# ".partial" files left. --list: nine lines with equations. --help: exit 0.
cmake_minimum_required(VERSION 3.20)

foreach(var RENDER WORK)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "cli_test.cmake: -D${var}=... is required")
  endif()
endforeach()

# Failures are collected in a global property: fail() is called from functions.
function(fail what)
  message("FAIL: ${what}")
  set_property(GLOBAL APPEND PROPERTY cli_failures "${what}")
endfunction()

# A fresh, empty working directory.
function(fresh_work)
  if(EXISTS "${WORK}")
    file(CHMOD_RECURSE "${WORK}" DIRECTORY_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE
      FILE_PERMISSIONS OWNER_READ OWNER_WRITE)
    file(REMOVE_RECURSE "${WORK}")
  endif()
  file(MAKE_DIRECTORY "${WORK}")
endfunction()

function(make_readonly_dir)
  file(MAKE_DIRECTORY "${WORK}/ro")
  file(CHMOD "${WORK}/ro" PERMISSIONS OWNER_READ OWNER_EXECUTE GROUP_READ GROUP_EXECUTE)
endfunction()

# Everything under WORK, dot files included, but for the names in ARGN.
function(files_in_work out)
  file(GLOB_RECURSE found LIST_DIRECTORIES true "${WORK}/*")
  foreach(keep IN LISTS ARGN)
    list(REMOVE_ITEM found "${WORK}/${keep}")
  endforeach()
  set(${out} "${found}" PARENT_SCOPE)
endfunction()

# expect_usage_error(<label> <stderr regex> <arguments>...): run with -q in
# a fresh WORK holding two directories, "existing" and "existing.png". The
# arguments name one surface, so that if the bad input were taken a render
# would leave an image behind.
function(expect_usage_error label regex)
  fresh_work()
  file(MAKE_DIRECTORY "${WORK}/existing" "${WORK}/existing.png")
  if(readonly_dir)
    make_readonly_dir()
  endif()
  get_property(failed_before GLOBAL PROPERTY cli_failures)
  execute_process(COMMAND "${RENDER}" -q ${ARGN}
    WORKING_DIRECTORY "${WORK}" RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  string(REGEX REPLACE "\n$" "" line "${err}")
  if(NOT rc EQUAL 2)
    fail("${label}: exit status ${rc}, expected 2 (stderr: ${err})")
  endif()
  if(line STREQUAL "" OR line MATCHES "\n" OR NOT err MATCHES "\n$")
    fail("${label}: stderr is not one line: [${err}]")
  endif()
  if(NOT line MATCHES "^rangecast-render: error: ")
    fail("${label}: stderr does not start with 'rangecast-render: error: ': [${line}]")
  endif()
  if(NOT line MATCHES "${regex}")
    fail("${label}: stderr [${line}] does not match [${regex}]")
  endif()
  if(NOT out STREQUAL "")
    fail("${label}: wrote to stdout: [${out}]")
  endif()
  files_in_work(left existing existing.png ro)
  if(left)
    fail("${label}: left files behind: ${left}")
  endif()
  get_property(failed_after GLOBAL PROPERTY cli_failures)
  if("${failed_before}" STREQUAL "${failed_after}")
    message(STATUS "ok   ${label}: ${line}")
  endif()
endfunction()

set(names sphere drop drop-plus torus double-torus double-torus-plus mitchell six-peak steiner)
list(JOIN names "," name_list)

# ---- bad inputs ----
set(one -s sphere --size 8) # a valid run but for the one bad input
expect_usage_error("unknown surface" "nope.*\\{${name_list},all\\}" -s nope --size 8)
expect_usage_error("unknown arithmetic" "--arithmetic.*xx.*\\{aa,ia,raa\\}" ${one} -a xx)
expect_usage_error("unknown method" "--method.*xx.*\\{hybrid-bisection,hybrid-brent,hybrid-newton,pure\\}" ${one} -m xx)
expect_usage_error("unknown rounding" "--rounding.*up.*\\{none,outward\\}" ${one} --rounding up)
expect_usage_error("levels without beams" "--levels.*--no-beams" ${one} --no-beams --levels l.png)
expect_usage_error("unknown domain" "--domain.*sky.*\\{box,far\\}" ${one} --domain sky)
foreach(size 0 -5 abc 1048577 99999999 0x5 5x x 3.5)
  expect_usage_error("size '${size}'" "--size.*'${size}'" -s sphere --size ${size})
endforeach()
expect_usage_error("size beyond memory" "--size 500000x500000 needs about .* GiB" -s sphere
  --size 500000x500000)
foreach(tolerance 0 -1 1 nan abc)
  expect_usage_error("tolerance '${tolerance}'" "--tolerance" ${one} --tolerance ${tolerance})
endforeach()
expect_usage_error("unknown output extension" "--output 'x\\.xyz'.*unknown image format.*\\.png"
  ${one} -o x.xyz)
expect_usage_error("unknown depth extension" "--depth 'd\\.xyz'.*unknown image format.*\\.png"
  ${one} -o x.png --depth d.xyz)
expect_usage_error("unknown heatmap extension" "--heatmap 'h'.*unknown image format.*\\.png"
  ${one} -o x.png --heatmap h)
expect_usage_error("output directory missing" "'missing/x\\.png'.*directory 'missing' does not exist"
  ${one} -o missing/x.png)
expect_usage_error("output directory missing, absolute"
  "'/nonexistent/rangecast/x\\.png'.*directory '/nonexistent/rangecast' does not exist"
  ${one} -o /nonexistent/rangecast/x.png)
expect_usage_error("depth directory missing" "--depth 'missing/d\\.exr'.*does not exist"
  ${one} -o x.png --depth missing/d.exr)
expect_usage_error("output is a directory" "--output 'existing' is a directory" ${one} -o existing)
expect_usage_error("output is a directory named .png" "--output 'existing\\.png' is a directory"
  ${one} -o existing.png)
expect_usage_error("depth is a directory" "--depth 'existing\\.png' is a directory"
  ${one} -o x.png --depth existing.png)
expect_usage_error("per-surface files with all" "--output.*--surface all" -s all --size 8 -o x.png)
expect_usage_error("unknown option" "--frobnicate" ${one} --frobnicate)
expect_usage_error("two outputs, one file" "must name different files" ${one} -o a.png --heatmap ./a.png)

# Not writable: a read-only directory "ro". Root writes there anyway, so
# first see whether the permissions stop a write at all.
fresh_work()
make_readonly_dir()
execute_process(COMMAND "${CMAKE_COMMAND}" -E touch "${WORK}/ro/probe" RESULT_VARIABLE probe
  OUTPUT_QUIET ERROR_QUIET)
if(probe EQUAL 0 OR EXISTS "${WORK}/ro/probe")
  message(STATUS "skip read-only output directory: permissions do not stop writes here "
    "(running as root?)")
else()
  set(readonly_dir ON)
  expect_usage_error("output directory not writable" "'ro/x\\.png'.*directory 'ro' is not writable"
    ${one} -o ro/x.png)
  expect_usage_error("depth directory not writable" "--depth 'ro/d\\.exr'.*is not writable"
    ${one} -o x.png --depth ro/d.exr)
  set(readonly_dir OFF)
endif()

# ---- a good run ----
fresh_work()
file(MAKE_DIRECTORY "${WORK}/tmp")
execute_process(COMMAND "${RENDER}" -s sphere --size 32 -o tmp/x.png --heatmap tmp/h.png
  --depth tmp/d.exr --levels tmp/l.png
  WORKING_DIRECTORY "${WORK}" RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  fail("good run: exit status ${rc} (stderr: ${err})")
endif()
if(NOT err STREQUAL "")
  fail("good run: wrote to stderr: [${err}]")
endif()
# The defaults: reduced AA, pure, beams.
if(NOT out MATCHES "^sphere +raa +pure +beams +32x32 .*hits +[1-9][0-9]*")
  fail("good run: unexpected summary: [${out}]")
endif()
files_in_work(left tmp tmp/x.png tmp/h.png tmp/d.exr tmp/l.png)
if(left)
  fail("good run: files besides the four images (a .partial left?): ${left}")
endif()
set(expected_x "32 x +32, 3 channel, uint8 png")
set(expected_h "32 x +32, 3 channel, uint8 png")
set(expected_d "32 x +32, 1 channel, float openexr")
set(expected_l "32 x +32, 3 channel, uint8 png")
foreach(image x.png h.png d.exr l.png)
  string(REGEX REPLACE "\\..*" "" stem "${image}")
  if(NOT EXISTS "${WORK}/tmp/${image}")
    fail("good run: tmp/${image} not written")
    continue()
  endif()
  if(OIIOTOOL)
    execute_process(COMMAND "${OIIOTOOL}" --info "tmp/${image}" WORKING_DIRECTORY "${WORK}"
      RESULT_VARIABLE info_rc OUTPUT_VARIABLE info ERROR_VARIABLE info_err)
    if(NOT info_rc EQUAL 0 OR NOT info MATCHES "${expected_${stem}}")
      fail("good run: tmp/${image} reads as [${info}${info_err}], expected [${expected_${stem}}]")
    else()
      string(STRIP "${info}" info)
      message(STATUS "ok   good run: ${info}")
    endif()
  else()
    file(SIZE "${WORK}/tmp/${image}" bytes)
    if(bytes EQUAL 0)
      fail("good run: tmp/${image} is empty")
    endif()
    message(STATUS "note good run: no oiiotool, tmp/${image} checked only for being non-empty")
  endif()
endforeach()

# Without beams: the per-ray search, said so in the summary.
fresh_work()
execute_process(COMMAND "${RENDER}" -s drop --size 12 --no-beams -a ia WORKING_DIRECTORY "${WORK}"
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT out MATCHES "^drop +ia +pure +per-ray +12x12 ")
  fail("--no-beams run: exit ${rc}, stdout [${out}], stderr [${err}]")
else()
  message(STATUS "ok   --no-beams run")
endif()

# The default output name, in the working directory; an existing file is
# replaced; more threads than rows (or than the system allows) are fine.
fresh_work()
file(WRITE "${WORK}/torus.png" "not an image")
execute_process(COMMAND "${RENDER}" -s torus --size 16x8 -q -j 100000 WORKING_DIRECTORY "${WORK}"
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
files_in_work(left torus.png)
if(NOT rc EQUAL 0 OR NOT out STREQUAL "" OR NOT err STREQUAL "" OR left)
  fail("-q run: exit ${rc}, stdout [${out}], stderr [${err}], extra files [${left}]")
elseif(OIIOTOOL)
  execute_process(COMMAND "${OIIOTOOL}" --info torus.png WORKING_DIRECTORY "${WORK}"
    RESULT_VARIABLE info_rc OUTPUT_VARIABLE info ERROR_VARIABLE info_err)
  if(NOT info_rc EQUAL 0 OR NOT info MATCHES "16 x +8, 3 channel, uint8 png")
    fail("-q run: torus.png reads as [${info}${info_err}]")
  else()
    message(STATUS "ok   -q run: default name torus.png, 16x8, replaced")
  endif()
endif()

# ---- --list and --help ----
fresh_work()
execute_process(COMMAND "${RENDER}" --list WORKING_DIRECTORY "${WORK}"
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
string(REGEX REPLACE "\n$" "" list_text "${out}")
string(REPLACE "\n" ";" lines "${list_text}")
list(LENGTH lines count)
if(NOT rc EQUAL 0 OR NOT err STREQUAL "" OR NOT count EQUAL 9)
  fail("--list: exit ${rc}, ${count} lines, stderr [${err}]")
else()
  foreach(name line IN ZIP_LISTS names lines)
    # name, title, then an equation: every Table 1 equation has a square.
    if(NOT line MATCHES "^${name} +[A-Z][A-Za-z +-]* +[-(0-9a-z].*\\^2.*")
      fail("--list: line [${line}] is not '${name} <title> <equation>'")
    endif()
  endforeach()
  message(STATUS "ok   --list: 9 lines")
endif()
execute_process(COMMAND "${RENDER}" --help WORKING_DIRECTORY "${WORK}"
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT out MATCHES "--surface" OR NOT out MATCHES "--tolerance")
  fail("--help: exit ${rc}, stdout [${out}], stderr [${err}]")
else()
  message(STATUS "ok   --help")
endif()
files_in_work(left)
if(left)
  fail("--list/--help wrote files: ${left}")
endif()

fresh_work()
file(REMOVE_RECURSE "${WORK}")
get_property(failures GLOBAL PROPERTY cli_failures)
list(LENGTH failures failed)
if(failed)
  message(FATAL_ERROR "${failed} command-line check(s) failed")
endif()
