# Octave and MATLAB functions (MEX) for the core library, one per C function
# of the core, built into this folder of the build tree (build/matlab) with
# their .m help files: `addpath build/matlab` makes them callable.
#
# Octave: mkoctfile --mex, found with find_program (Debian: apt-get install
# octave liboctave-dev); tested under ctest. MATLAB: where find_package(Matlab)
# finds one, the same sources through matlab_add_mex (not tested here).
# Every MEX file links the core statically (its position-independent
# objects), so nothing else has to be found at run time.

# The functions: the list, the gateways (gateways/) and the help files (help/)
# are generated from src/bindings/api.py and the headers by
# src/bindings/generate.py.
include("${CMAKE_CURRENT_SOURCE_DIR}/functions.cmake")

if(PFAM_SANITIZE)
  message(FATAL_ERROR "PFAM_BUILD_MEX: not with PFAM_SANITIZE (Octave and MATLAB do not load "
                      "the sanitizers' runtime); configure a separate build folder")
endif()

find_program(PFAM_MKOCTFILE mkoctfile)
find_program(PFAM_OCTAVE NAMES octave-cli octave)
find_package(Matlab QUIET COMPONENTS MEX_COMPILER)
if(NOT PFAM_MKOCTFILE AND NOT Matlab_FOUND)
  message(FATAL_ERROR "PFAM_BUILD_MEX: neither Octave's mkoctfile nor MATLAB was found. "
                      "Install Octave (Debian: apt-get install octave liboctave-dev), or set "
                      "Matlab_ROOT_DIR, or configure with -DPFAM_BUILD_MEX=OFF")
endif()

# The core's objects in a static archive of their own (they are compiled
# position-independent), whatever BUILD_SHARED_LIBS says.
add_library(pfam_mex_core STATIC $<TARGET_OBJECTS:pfam_core_objects>)
set_target_properties(pfam_mex_core PROPERTIES
  ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/core")

file(GLOB _pfam_mex_headers "${PROJECT_SOURCE_DIR}/include/parafoil_am/*.h")
set(_pfam_mex_common pfam_mex.c)
set(_pfam_mex_outputs "")

# the help files (and Contents.m) beside the MEX files
foreach(_m ${PFAM_MEX_FUNCTIONS} Contents)
  add_custom_command(OUTPUT "${CMAKE_CURRENT_BINARY_DIR}/${_m}.m"
    COMMAND ${CMAKE_COMMAND} -E copy "${CMAKE_CURRENT_SOURCE_DIR}/help/${_m}.m"
            "${CMAKE_CURRENT_BINARY_DIR}/${_m}.m"
    DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/help/${_m}.m"
    VERBATIM)
  list(APPEND _pfam_mex_outputs "${CMAKE_CURRENT_BINARY_DIR}/${_m}.m")
endforeach()

if(PFAM_MKOCTFILE)
  # The project's warning set, as errors when asked (mkoctfile takes its
  # compiler flags from CFLAGS in the environment).
  set(_pfam_mex_cflags "-std=c99 -O2 -g -Wall -Wextra -Wpedantic -Wshadow -Wconversion")
  string(APPEND _pfam_mex_cflags " -Wdouble-promotion -Wstrict-prototypes -Wmissing-prototypes")
  if(PFAM_WARNINGS_AS_ERRORS)
    string(APPEND _pfam_mex_cflags " -Werror")
  endif()
  foreach(_fn ${PFAM_MEX_FUNCTIONS})
    set(_out "${CMAKE_CURRENT_BINARY_DIR}/${_fn}.mex")
    add_custom_command(OUTPUT "${_out}"
      COMMAND ${CMAKE_COMMAND} -E env "CFLAGS=${_pfam_mex_cflags}"
              "${PFAM_MKOCTFILE}" --mex -DPFAMX_OCTAVE "-I${PROJECT_SOURCE_DIR}/include" -I.
              -o "${_out}"
              "gateways/${_fn}.c" ${_pfam_mex_common} "$<TARGET_FILE:pfam_mex_core>" -lm
      DEPENDS "gateways/${_fn}.c" ${_pfam_mex_common} pfam_mex.h ${_pfam_mex_headers}
              pfam_mex_core
      WORKING_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}"
      COMMENT "mkoctfile --mex: build/matlab/${_fn}.mex"
      VERBATIM)
    list(APPEND _pfam_mex_outputs "${_out}")
  endforeach()
endif()
add_custom_target(pfam_mex ALL DEPENDS ${_pfam_mex_outputs})

if(Matlab_FOUND)
  # MATLAB's own extension (.mexa64, .mexmaci64, .mexw64) keeps its files
  # apart from Octave's .mex in the same folder. Untested in this project's
  # CI, which has no MATLAB.
  foreach(_fn ${PFAM_MEX_FUNCTIONS})
    matlab_add_mex(NAME pfam_matlab_${_fn} OUTPUT_NAME ${_fn}
      SRC "gateways/${_fn}.c" ${_pfam_mex_common}
      LINK_TO pfam_mex_core)
    target_include_directories(pfam_matlab_${_fn} PRIVATE "${PROJECT_SOURCE_DIR}/include"
                               "${CMAKE_CURRENT_SOURCE_DIR}")
    set_target_properties(pfam_matlab_${_fn} PROPERTIES
      LIBRARY_OUTPUT_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}"
      RUNTIME_OUTPUT_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
  endforeach()
endif()

# The Octave tests: reference values of the paper's tables, the MEX
# functions against the C library bit for bit (a reference program and
# pfam-print), every error identifier, the argument checks, round trips.
if(PFAM_BUILD_TESTS AND BUILD_TESTING AND PFAM_MKOCTFILE AND PFAM_OCTAVE)
  add_executable(pfam_mex_reference ${PROJECT_SOURCE_DIR}/tests/matlab/pfam_mex_reference.c)
  target_link_libraries(pfam_mex_reference PRIVATE parafoil_am::parafoil_am pfam_warnings)
  target_include_directories(pfam_mex_reference PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
  set(_pfam_print "")
  if(TARGET pfam-print)
    set(_pfam_print "$<TARGET_FILE:pfam-print>")
  endif()
  add_test(NAME matlab/octave
    COMMAND "${PFAM_OCTAVE}" --no-gui --norc --no-window-system --quiet --eval
            "addpath('${CMAKE_CURRENT_BINARY_DIR}'); addpath('${PROJECT_SOURCE_DIR}/tests/matlab'); exit(test_pfam('$<TARGET_FILE:pfam_mex_reference>', '${_pfam_print}'))")
  if(TARGET pfam-sim)
    # the example's ode45 turn against pfam-sim's RK4 one
    add_test(NAME matlab/octave-example
      COMMAND "${PFAM_OCTAVE}" --no-gui --norc --no-window-system --quiet --eval
              "addpath('${CMAKE_CURRENT_BINARY_DIR}'); addpath('${PROJECT_SOURCE_DIR}/examples/octave'); addpath('${PROJECT_SOURCE_DIR}/tests/matlab'); exit(test_pfam_sim_turn('$<TARGET_FILE:pfam-sim>', '${CMAKE_CURRENT_BINARY_DIR}/pfam_sim_turn.svg'))")
  endif()
endif()
