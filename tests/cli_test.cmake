# tests/cli_test.cmake: rangecast-render's command line, run by CTest as
#   cmake -DRENDER=<rangecast-render> -DOIIOTOOL=<oiiotool or empty> -DWORK=<dir> -P cli_test.cmake
# Every bad input: exit status 2, one line on stderr naming the problem (and
# the valid choices where there are choices, the column in an equation or a
# list of numbers), nothing on stdout, no file written. A good run: exit 0,
# readable images of the right size, no ".partial" files left. --equation
# with its box and camera, defaulted and given, and from a file (@FILE: a .vm
# model, or the equation syntax with names; errors with line and column).
# --list: nine lines with equations, each of which --equation renders.
# --help: exit 0. --dry-run: its estimate of the peak memory, checked against
# the peak resident size of real runs in every mode. SIGINT and SIGTERM in a
# write: no partial file, death by the signal. The progress line on a
# terminal.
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
expect_usage_error("unknown arithmetic" "--arithmetic.*xx.*\\{auto,ia,aa,raa\\}" ${one} -a xx)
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
expect_usage_error("out-dir with one surface" "--out-dir is for --surface all.*--output" ${one}
  --out-dir existing)
expect_usage_error("dry run, bad equation" "--equation: unbalanced '\\(' at column 4$"
  --equation "sin(x" --size 8 --dry-run)
expect_usage_error("dry run, size beyond memory" "--size 500000x500000 needs about .* GiB"
  -s sphere --size 500000x500000 --dry-run)

# --equation, and the box and camera that go with it. A bad one would render
# equation.png if it were taken.
set(eq --equation "x^2 + y^2 + z^2 - 1" --size 8)
expect_usage_error("unknown function" "--equation: unknown function 'sine' at column 1$"
  --equation "sine(x)" --size 8)
expect_usage_error("unbalanced ')'" "--equation: unbalanced '\\)' at column 7$"
  --equation "x + y )" --size 8)
expect_usage_error("missing operand" "--equation: expected an expression after '\\+' at column 7$"
  --equation "x + y +" --size 8)
# (CMake drops empty arguments: blank ones stand for them.)
expect_usage_error("blank equation" "--equation: expected an expression at column 3$"
  --equation "  " --size 8)
expect_usage_error("unbalanced '('" "--equation: unbalanced '\\(' at column 4$"
  --equation "sin(x" --size 8)
expect_usage_error("non-integer exponent" "--equation: the exponent 0\\.5 of '\\^' is not an integer at column 2$"
  --equation "x^0.5" --size 8)
expect_usage_error("unknown name" "--equation: unknown name 'w' .* at column 5$"
  --equation "x + w" --size 8)
expect_usage_error("box not a number" "--box '1,2,x': expected a number .* at column 5$" ${eq} --box 1,2,x)
expect_usage_error("box blank" "--box ' ': expected a number .* at column 2$" ${eq} --box " ")
expect_usage_error("box empty item" "--box '1,,2': expected a number .* at column 3$" ${eq} --box 1,,2)
expect_usage_error("box infinite" "--box '1,inf': expected a number .* at column 3$" ${eq} --box 1,inf)
expect_usage_error("box three numbers" "--box '1,2,3': expected lo,hi or x0,y0,z0,x1,y1,z1, not 3 numbers, at column 6$"
  ${eq} --box 1,2,3)
expect_usage_error("box seven numbers" "not 7 numbers, at column 13$" ${eq} --box 0,0,0,1,1,1,1)
expect_usage_error("box lo above hi" "--box '2,1': lo = 2 is not below hi = 1 at column 1$" ${eq} --box 2,1)
expect_usage_error("box y0 above y1" "--box '0,0,0,1,-1,1': y0 = 0 is not below y1 = -1 at column 3$"
  ${eq} --box 0,0,0,1,-1,1)
expect_usage_error("box flat" "z0 = 1 is not below z1 = 1 at column 5$" ${eq} --box 0,0,1,1,1,1)
expect_usage_error("eye two numbers" "--eye '1,2': expected x,y,z, not 2 numbers, at column 4$" ${eq} --eye 1,2)
expect_usage_error("target not a number" "--target '0,a,0': expected a number .* at column 3$"
  ${eq} --target 0,a,0)
expect_usage_error("eye on target" "--eye and --target must be different points" ${eq} --eye 1,1,1
  --target 1,1,1)
expect_usage_error("eye straight above" "--eye straight above or below --target" ${eq} --eye 0,0,5)
foreach(fov 0 180 -3)
  expect_usage_error("fov ${fov}" "--fov must be in \\(0, 180\\) degrees, got ${fov}$" ${eq} --fov ${fov})
endforeach()
expect_usage_error("fov not a number" "--fov" ${eq} --fov wide)
expect_usage_error("box without an equation" "--box needs --equation or --model$" -s sphere --size 8 --box -1,1)
expect_usage_error("eye without an equation" "--eye needs --equation or --model$" -s sphere --size 8 --eye 1,2,3)
expect_usage_error("ortho without an equation" "--ortho needs --equation or --model$" -s sphere --size 8 --ortho 2)
expect_usage_error("ortho with fov" "--ortho excludes --fov|--fov excludes --ortho" --equation "x^2 + y^2 + z^2 - 1" --size 8 --ortho 2 --fov 30)
expect_usage_error("ortho not positive" "--ortho: must be a height > 0 in scene units, got -2" --equation "x^2 + y^2 + z^2 - 1" --size 8 --ortho -2)
expect_usage_error("equation and surface" "--surface excludes --equation" ${eq} -s sphere)
expect_usage_error("equation and out-dir" "--equation excludes --out-dir" ${eq} --out-dir .)
expect_usage_error("equation, bad output" "--output 'x\\.xyz'.*unknown image format" ${eq} -o x.xyz)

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

# ---- --equation: good runs ----

# The default box (a search) and camera, every output, the summary and its box line.
fresh_work()
file(MAKE_DIRECTORY "${WORK}/tmp")
execute_process(COMMAND "${RENDER}" --equation "x^4 + y^4 + z^4 - (x^2 + y^2 + z^2) + 0.3"
  --size 32 -o tmp/e.png --heatmap tmp/eh.png --depth tmp/ed.exr
  WORKING_DIRECTORY "${WORK}" RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT err STREQUAL "")
  fail("equation run: exit status ${rc}, stderr [${err}]")
endif()
if(NOT out MATCHES "^equation +raa +pure +beams +32x32 .*hits +[1-9][0-9]* .*\n  box -1\\.2,-1\\.2,-1\\.2,1\\.2,1\\.2,1\\.2 \\(searched; --box sets it\\), eye [-0-9.,]+, target 0,0,0, fov 32\n$")
  fail("equation run: unexpected summary: [${out}]")
endif()
# An orthographic view: parallel rays, through the tile pass too.
execute_process(COMMAND "${RENDER}" --equation "x^2 + y^2 + z^2 - 1" --box -1.2,1.2 --ortho 2.5
  --size 32 -o tmp/ortho.png
  WORKING_DIRECTORY "${WORK}" RESULT_VARIABLE rc OUTPUT_VARIABLE ortho_out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT err STREQUAL "" OR NOT EXISTS "${WORK}/tmp/ortho.png"
    OR NOT ortho_out MATCHES "^equation +raa +pure +beams +32x32 .*hits +[1-9][0-9]* .*, ortho 2\\.5\n$")
  fail("orthographic run: exit status ${rc}, stdout [${ortho_out}], stderr [${err}]")
else()
  message(STATUS "ok   orthographic run: --ortho 2.5")
endif()
file(REMOVE "${WORK}/tmp/ortho.png")
files_in_work(left tmp tmp/e.png tmp/eh.png tmp/ed.exr)
if(left)
  fail("equation run: files besides the three images: ${left}")
endif()
foreach(image e.png eh.png ed.exr)
  if(NOT EXISTS "${WORK}/tmp/${image}")
    fail("equation run: tmp/${image} not written")
  elseif(OIIOTOOL)
    set(expected "32 x +32, 3 channel, uint8 png")
    if(image STREQUAL "ed.exr")
      set(expected "32 x +32, 1 channel, float openexr")
    endif()
    execute_process(COMMAND "${OIIOTOOL}" --info "tmp/${image}" WORKING_DIRECTORY "${WORK}"
      RESULT_VARIABLE info_rc OUTPUT_VARIABLE info ERROR_VARIABLE info_err)
    if(NOT info_rc EQUAL 0 OR NOT info MATCHES "${expected}")
      fail("equation run: tmp/${image} reads as [${info}${info_err}], expected [${expected}]")
    endif()
  endif()
endforeach()
message(STATUS "ok   equation run: searched box, three images, summary")

# Every other option with it: arithmetic, method, rounding, domain, narrowing,
# tolerance, threads, a given box and camera, a WxH size; the default name.
fresh_work()
execute_process(COMMAND "${RENDER}" --equation "max(x^2 + y^2 + z^2 - 1, 0.25 - min(y^2 + z^2, x^2 + y^2))"
  -a ia -m hybrid-newton --rounding none --domain far -t 1e-3 -j 1 --box -1.5,1.5
  --eye 4,-5,3 --target 0,0,0.1 --fov 30 --size 24x16 -q
  WORKING_DIRECTORY "${WORK}" RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
files_in_work(left equation.png)
if(NOT rc EQUAL 0 OR NOT out STREQUAL "" OR NOT err STREQUAL "" OR left)
  fail("equation -q run: exit ${rc}, stdout [${out}], stderr [${err}], extra files [${left}]")
elseif(OIIOTOOL)
  execute_process(COMMAND "${OIIOTOOL}" --info equation.png WORKING_DIRECTORY "${WORK}"
    RESULT_VARIABLE info_rc OUTPUT_VARIABLE info ERROR_VARIABLE info_err)
  if(NOT info_rc EQUAL 0 OR NOT info MATCHES "24 x +16, 3 channel, uint8 png")
    fail("equation -q run: equation.png reads as [${info}${info_err}]")
  else()
    message(STATUS "ok   equation -q run: every option, default name equation.png, 24x16")
  endif()
endif()

# Reduced AA, AA' and a six-number box, into a float image; the summary names the box given.
fresh_work()
execute_process(COMMAND "${RENDER}" --equation "sin(x)cos(y) + sin(y)cos(z) + sin(z)cos(x)"
  -a raa --no-narrowing --box -3,-3,-1,3,3,1 --size 16 -o g.exr
  WORKING_DIRECTORY "${WORK}" RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT err STREQUAL "" OR NOT EXISTS "${WORK}/g.exr"
    OR NOT out MATCHES "^equation +raa .*\n  box -3,-3,-1,3,3,1, eye ")
  fail("equation raa run: exit ${rc}, stdout [${out}], stderr [${err}]")
else()
  message(STATUS "ok   equation raa run: a given box, an EXR")
endif()

# --model FILE (or --equation @FILE): models/colonnade.vm (Fidget's .vm
# format, by its name), and a model in the equation syntax; a mistake in a
# file names the file, line and column.
fresh_work()
execute_process(COMMAND "${RENDER}" --model "${CMAKE_CURRENT_LIST_DIR}/../models/colonnade.vm"
  --box -1,1 --size 16 -o c.png
  WORKING_DIRECTORY "${WORK}" RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT err STREQUAL "" OR NOT EXISTS "${WORK}/c.png"
    OR NOT out MATCHES "^equation +ia .* hits +[1-9][0-9]* ")
  fail("model file run (-a auto picks ia: 332 min and max): exit ${rc}, stdout [${out}], stderr [${err}]")
else()
  message(STATUS "ok   model file run: models/colonnade.vm, in IA by -a auto")
endif()
# The same model with the whole tape everywhere: the same hits.
string(REGEX MATCH "hits +[0-9]+" shrunk_hits "${out}")
execute_process(COMMAND "${RENDER}" --equation "@${CMAKE_CURRENT_LIST_DIR}/../models/colonnade.vm"
  --box -1,1 --size 16 --no-shrink -o whole.png
  WORKING_DIRECTORY "${WORK}" RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
string(REGEX MATCH "hits +[0-9]+" whole_hits "${out}")
if(NOT rc EQUAL 0 OR NOT EXISTS "${WORK}/whole.png" OR NOT whole_hits STREQUAL shrunk_hits)
  fail("--no-shrink run: exit ${rc}, [${whole_hits}] against [${shrunk_hits}], stderr [${err}]")
else()
  message(STATUS "ok   --no-shrink: the same ${whole_hits}")
endif()
# One pixel at a time: the same image, byte for byte.
execute_process(COMMAND "${RENDER}" --equation "@${CMAKE_CURRENT_LIST_DIR}/../models/colonnade.vm"
  --box -1,1 --size 16 --no-packets -o scalar.png
  WORKING_DIRECTORY "${WORK}" RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files "${WORK}/c.png" "${WORK}/scalar.png"
  RESULT_VARIABLE differ)
if(NOT rc EQUAL 0 OR NOT differ EQUAL 0)
  fail("--no-packets run: exit ${rc}, images differ: ${differ}, stderr [${err}]")
else()
  message(STATUS "ok   --no-packets: the same image")
endif()
set(models "${WORK}-models")
file(MAKE_DIRECTORY "${models}")
file(WRITE "${models}/drilled.txt" "# a sphere drilled along its axes\nball = x^2 + y^2 + z^2 - 1\n"
  "drill = min(y^2 + z^2, z^2 + x^2, x^2 + y^2)\nmax(ball, 0.25 - drill)\n")
file(WRITE "${models}/bad.txt" "r = x^2 + y^2\nr + w\n")
file(WRITE "${models}/bad.vm" "x var-x\n_1 tan x\n")
fresh_work()
execute_process(COMMAND "${RENDER}" --equation "@${models}/drilled.txt" --size 8 -q
  WORKING_DIRECTORY "${WORK}" RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT err STREQUAL "" OR NOT EXISTS "${WORK}/equation.png")
  fail("equation file run: exit ${rc}, stdout [${out}], stderr [${err}]")
else()
  message(STATUS "ok   equation file run: names and comments")
endif()
expect_usage_error("bad equation file"
  "--equation @.*/bad\\.txt: unknown name 'w' .* at line 2, column 5$"
  --equation "@${models}/bad.txt" --size 8)
expect_usage_error("bad .vm file"
  "--equation @.*/bad\\.vm: unsupported operation 'tan' .* at line 2, column 4$"
  --equation "@${models}/bad.vm" --size 8)
expect_usage_error("missing model file" "--equation @missing\\.vm: no such file$"
  --equation @missing.vm --size 8)
expect_usage_error("missing --model file" "--model missing\\.vm: no such file$"
  --model missing.vm --size 8)
expect_usage_error("bad --model file"
  "--model .*/bad\\.vm: unsupported operation 'tan' .* at line 2, column 4$"
  --model "${models}/bad.vm" --size 8)
expect_usage_error("--model and --equation" "--equation excludes --model"
  --model "${models}/bad.vm" --equation x --size 8)
file(REMOVE_RECURSE "${models}")

# ---- --dry-run and the memory estimate ----

# dry_run(<out var> <arguments>...): the MiB --dry-run estimates; exit 0, one
# line on stdout, nothing on stderr, nothing written (not even out/), in a
# fresh WORK holding an empty directory "all".
function(dry_run out)
  fresh_work()
  file(MAKE_DIRECTORY "${WORK}/all")
  execute_process(COMMAND "${RENDER}" --dry-run ${ARGN} WORKING_DIRECTORY "${WORK}"
    RESULT_VARIABLE rc OUTPUT_VARIABLE text ERROR_VARIABLE err)
  files_in_work(left all)
  if(NOT rc EQUAL 0 OR NOT err STREQUAL "" OR left OR NOT text MATCHES
      "^[^\n]* at [0-9]+x[0-9]+: about ([0-9.]+) MiB at the peak; nothing rendered \\(--dry-run\\)\n$")
    fail("--dry-run ${ARGN}: exit ${rc}, stdout [${text}], stderr [${err}], files [${left}]")
    set(${out} 0 PARENT_SCOPE)
    return()
  endif()
  set(${out} "${CMAKE_MATCH_1}" PARENT_SCOPE)
  string(STRIP "${text}" text)
  set(dry_run_text "${text}" PARENT_SCOPE)
endfunction()

dry_run(mib)
if(NOT dry_run_text MATCHES "^--surface all at 512x512: ")
  fail("--dry-run: [${dry_run_text}] does not name --surface all at 512x512")
endif()
dry_run(mib -s torus --size 64x32 -o t.exr)
if(NOT dry_run_text MATCHES "^--surface torus at 64x32: ")
  fail("--dry-run -s torus: [${dry_run_text}]")
endif()
dry_run(mib --equation "x^2 + y^2 + z^2 - 1" --size 16)
if(NOT dry_run_text MATCHES "^--equation at 16x16: ")
  fail("--dry-run --equation: [${dry_run_text}]")
endif()

# A size one surface fits in this machine's memory at and --surface all,
# with its contact sheets, does not: 8e-3 bytes of memory in pixels, 2000
# rows (one surface with its image alone needs about 54 bytes a pixel, all
# about 170).
file(STRINGS /proc/meminfo memtotal REGEX "^MemTotal:")
if(memtotal MATCHES "([0-9]+) kB")
  math(EXPR columns "${CMAKE_MATCH_1} * 1024 / 125 / 2000")
  if(columns GREATER 1048576)
    set(columns 1048576)
  endif()
  dry_run(mib -s sphere --size ${columns}x2000)
  expect_usage_error("all beyond memory, one surface not"
    "--size ${columns}x2000 needs about .* GiB for the frame and its images and the contact sheets"
    --size ${columns}x2000)
else()
  message(STATUS "skip memory of all against one surface: no /proc/meminfo")
endif()

# The estimate against the peak resident size (/usr/bin/time -v) at two
# sizes: what the estimate adds from the smaller to the larger must cover
# what the peak adds (the estimate is not too small) and be less than twice
# it (not uselessly large). The smaller size is big enough that its images
# outweigh what the process frees after starting up (about 8 MiB, reused
# by small images, which would hide part of their growth).
set(time_tool /usr/bin/time)
function(peak_rss out)
  execute_process(COMMAND ${time_tool} -v "${RENDER}" -q ${ARGN} WORKING_DIRECTORY "${WORK}"
    RESULT_VARIABLE rc OUTPUT_VARIABLE text ERROR_VARIABLE err)
  if(NOT rc EQUAL 0 OR NOT err MATCHES "Maximum resident set size \\(kbytes\\): ([0-9]+)")
    fail("${ARGN} under time -v: exit ${rc}, stderr [${err}]")
    set(${out} 0 PARENT_SCOPE)
    return()
  endif()
  set(${out} "${CMAKE_MATCH_1}" PARENT_SCOPE)
endfunction()

# expect_estimate(<label> <small size> <large size> <arguments>...)
function(expect_estimate label small large)
  get_property(failed_before GLOBAL PROPERTY cli_failures)
  foreach(size small large)
    dry_run(estimate_${size} --size ${${size}} ${ARGN})
    fresh_work()
    file(MAKE_DIRECTORY "${WORK}/all")
    peak_rss(kib_${size} --size ${${size}} ${ARGN})
  endforeach()
  # In KiB, as time reports: the estimate's 0.1 MiB steps are 102.4 KiB.
  math(EXPR measured "${kib_large} - ${kib_small}")
  string(REPLACE "." "" tenths_small "${estimate_small}")
  string(REPLACE "." "" tenths_large "${estimate_large}")
  math(EXPR estimated "(${tenths_large} - ${tenths_small}) * 1024 / 10")
  math(EXPR twice "2 * ${measured}")
  if(measured LESS_EQUAL 4096)
    fail("memory ${label}: the peak grew by ${measured} KiB only from ${small} to ${large}")
  elseif(estimated LESS measured)
    fail("memory ${label}: from ${small} to ${large} the peak grew by ${measured} KiB, the \
estimate (${estimate_small} to ${estimate_large} MiB) by ${estimated} KiB only")
  elseif(estimated GREATER twice)
    fail("memory ${label}: from ${small} to ${large} the peak grew by ${measured} KiB, the \
estimate (${estimate_small} to ${estimate_large} MiB) by ${estimated} KiB, over twice that")
  endif()
  get_property(failed_after GLOBAL PROPERTY cli_failures)
  if("${failed_before}" STREQUAL "${failed_after}")
    message(STATUS "ok   memory ${label}: from ${small} to ${large} the peak grew by \
${measured} KiB, the estimate by ${estimated} KiB")
  endif()
  set(kib_large ${kib_large} PARENT_SCOPE)
endfunction()

if(EXISTS ${time_tool})
  expect_estimate("one surface, 8-bit" 512 1024 -s sphere -o x.png)
  expect_estimate("one surface, every output, float" 512 1024 -s torus -o x.exr --heatmap h.exr
    --depth d.exr --levels l.exr)
  expect_estimate("--equation, heatmap" 512 1024 --equation "x^2 + y^2 + z^2 - 1" -o e.png
    --heatmap h.png)
  # --surface all: nine renders and 30 files, so at smaller sizes.
  expect_estimate("--surface all" 256 512 --out-dir all)
  # What that run wrote: every image and sheet, nothing partial.
  file(GLOB_RECURSE written RELATIVE "${WORK}/all" "${WORK}/all/*")
  list(LENGTH written count)
  file(GLOB partial "${WORK}/all/.*")
  if(NOT count EQUAL 30 OR partial)
    fail("--surface all: ${count} files in --out-dir, expected 27 images and 3 contact sheets \
(hidden: ${partial})")
  endif()
  foreach(name IN LISTS names)
    foreach(suffix .png -cost.png -levels.png)
      if(NOT EXISTS "${WORK}/all/${name}${suffix}")
        fail("--surface all: ${name}${suffix} not written")
      endif()
    endforeach()
  endforeach()
  if(OIIOTOOL)
    # Three tiles of 512 a row, and three rows of 512 and a 51-pixel label.
    foreach(sheet contact-sheet contact-sheet-cost contact-sheet-levels)
      execute_process(COMMAND "${OIIOTOOL}" --info "all/${sheet}.png" WORKING_DIRECTORY "${WORK}"
        RESULT_VARIABLE info_rc OUTPUT_VARIABLE info ERROR_VARIABLE info_err)
      if(NOT info_rc EQUAL 0 OR NOT info MATCHES "1536 x +1689, 3 channel, uint8 png")
        fail("--surface all: ${sheet}.png reads as [${info}${info_err}]")
      endif()
    endforeach()
  endif()
else()
  message(STATUS "skip memory estimates: no ${time_tool}")
endif()

# ---- signals: no partial file left ----

# A signal while an image is written removes its partial file, and the run
# dies of that signal. To be inside the write for sure, the test makes the
# partial file itself, as a named pipe held open at both ends: the renderer
# opens it and writes into it (OpenImageIO truncates, then writes in order),
# and stops when the pipe is full, an uncompressed image being larger than
# its 64 KiB. The signal is sent once the image's first byte is read. Job
# control (set -m): a script's background job would ignore SIGINT.
find_program(BASH bash)
find_program(MKFIFO mkfifo)
if(BASH AND MKFIFO)
  foreach(signal INT TERM)
    fresh_work()
    file(WRITE "${WORK}/interrupt.sh" [[
set -m
mkfifo .big.partial.ppm || exit 3
exec 3<>.big.partial.ppm
"$1" -q -s sphere --size 512x256 -o big.ppm &
pid=$!
read -r -t 60 -N 1 -u 3 first || { echo "nothing written into the partial file"; exit 4; }
kill -"$2" $pid
wait $pid
echo "status $?"
]])
    execute_process(COMMAND "${BASH}" interrupt.sh "${RENDER}" ${signal}
      WORKING_DIRECTORY "${WORK}" RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
    if(signal STREQUAL "INT")
      set(expected 130) # 128 + the signal, as a shell reports a death by it
    else()
      set(expected 143)
    endif()
    files_in_work(left interrupt.sh)
    if(NOT rc EQUAL 0 OR NOT out MATCHES "status ${expected}\n$" OR left)
      fail("SIG${signal} in the write: script exit ${rc}, stdout [${out}], stderr [${err}], \
left [${left}] (expected the status ${expected} and no file)")
    else()
      message(STATUS "ok   SIG${signal} in the write: status ${expected}, no partial file")
    endif()
  endforeach()
else()
  message(STATUS "skip signals: no bash or mkfifo")
endif()

# ---- the progress line, on a terminal ----

# One thread, so the calling thread reports each of the 16 x 8 tiles: the
# percentages rise, each once, to 100 and then the line is cleared.
find_program(SCRIPT script)
if(SCRIPT)
  fresh_work()
  execute_process(COMMAND "${SCRIPT}" -qec "'${RENDER}' -s sphere --size 256x128 -j 1 -o p.png"
    /dev/null WORKING_DIRECTORY "${WORK}" RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  string(ASCII 27 esc)
  string(REGEX MATCHALL "\r  sphere +[0-9]+%" lines "${out}")
  set(previous -1)
  set(rising ON)
  foreach(line IN LISTS lines)
    string(REGEX REPLACE ".* ([0-9]+)%" "\\1" percent "${line}")
    if(NOT percent GREATER previous OR percent GREATER 100)
      set(rising OFF)
    endif()
    set(previous ${percent})
  endforeach()
  list(LENGTH lines count)
  if(NOT rc EQUAL 0 OR NOT rising OR count LESS 50 OR NOT previous EQUAL 100
      OR NOT out MATCHES "\r  sphere +100%\r${esc}\\[Ksphere +raa ")
    fail("progress: exit ${rc}, ${count} lines, rising ${rising}, last ${previous}%, \
output [${out}${err}]")
  else()
    message(STATUS "ok   progress: ${count} lines, rising to 100%, then cleared")
  endif()
else()
  message(STATUS "skip progress: no script")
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
    # The equation (after the name and title columns, 18 and 14 wide) is an --equation.
    string(SUBSTRING "${line}" 34 -1 equation)
    execute_process(COMMAND "${RENDER}" --equation "${equation}" --size 8 -q -o l.png
      WORKING_DIRECTORY "${WORK}" RESULT_VARIABLE list_rc ERROR_VARIABLE list_err)
    if(NOT list_rc EQUAL 0)
      fail("--list: '${equation}' does not render as an --equation: ${list_err}")
    endif()
    file(REMOVE "${WORK}/l.png")
  endforeach()
  message(STATUS "ok   --list: 9 lines, each equation renders with --equation")
endif()
execute_process(COMMAND "${RENDER}" --help WORKING_DIRECTORY "${WORK}"
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT out MATCHES "--surface" OR NOT out MATCHES "--tolerance"
    OR NOT out MATCHES "--equation" OR NOT out MATCHES "--box" OR NOT out MATCHES "\\[-2, 2\\]\\^3")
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
