# Tests: cmocka unit tests, one executable per topic, in folders that mirror
# src/ (core/, panel/<subsystem>/, programs/, python/), with what they share in
# support/; plus the no-allocation proof and a C++ consumer. ctest names are
# the folder and the topic: core/canopy, panel/io/stl, programs/pfam-print.

find_path(CMOCKA_INCLUDE_DIR cmocka.h)
find_library(CMOCKA_LIBRARY cmocka)
if(NOT CMOCKA_INCLUDE_DIR OR NOT CMOCKA_LIBRARY)
  message(WARNING "cmocka not found: tests are not built. "
                  "On Debian: apt-get install libcmocka-dev")
  return()
endif()

# support/: the tolerance ladder, sentinels, running a program, the paper's
# tables (ref_barrows2002.h)
add_library(pfam_testsupport STATIC support/pfam_test.c support/files.c)
target_include_directories(pfam_testsupport SYSTEM PUBLIC ${CMOCKA_INCLUDE_DIR})
target_include_directories(pfam_testsupport PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(pfam_testsupport PUBLIC parafoil_am::parafoil_am ${CMOCKA_LIBRARY}
                      PRIVATE pfam_warnings)
if(UNIX)
  target_link_libraries(pfam_testsupport PUBLIC m)
endif()
# POSIX: system() and the wait macros, for running the programs
target_compile_definitions(pfam_testsupport PRIVATE _POSIX_C_SOURCE=200809L)

# pfam_add_test(NAME SOURCE [ARGS...]): the program test_NAME (its / and -
# made _: test_core_canopy, test_programs_pfam_print) built from SOURCE and
# linked with the support library, run as ctest NAME with ARGS
function(pfam_add_test name source)
  string(REGEX REPLACE "[/-]" "_" _exe "${name}")
  set(_exe "test_${_exe}")
  add_executable(${_exe} ${source})
  target_link_libraries(${_exe} PRIVATE pfam_testsupport pfam_warnings)
  add_test(NAME ${name} COMMAND ${_exe} ${ARGN})
  set(PFAM_LAST_TEST ${_exe} PARENT_SCOPE)
endfunction()

# ---- core/ ------------------------------------------------------------------
foreach(topic status diag canopy flat arched matrix translate centres lissaman_brown rigid dynamics
        ellipsoid air)
  pfam_add_test(core/${topic} core/test_${topic}.c)
endforeach()
# R_D is internal (pfami_carlson_rd): the ellipsoid's test links the objects
target_sources(test_core_ellipsoid PRIVATE $<TARGET_OBJECTS:pfam_core_objects>)
target_include_directories(test_core_ellipsoid PRIVATE ${PROJECT_SOURCE_DIR}/src/core)
target_compile_definitions(test_core_status PRIVATE PFAM_CMAKE_VERSION="${PROJECT_VERSION}")
# the corrected model, against the design-space map in docs/sweep
pfam_add_test(core/corrected core/test_corrected.c ${PROJECT_SOURCE_DIR}/docs/sweep)

# No heap: the library's own sources, linked with allocation wrappers.
if(CMAKE_C_COMPILER_ID MATCHES "GNU|Clang" AND UNIX AND NOT APPLE)
  add_executable(test_core_noalloc core/test_noalloc.c support/pfam_test.c support/files.c
                 support/failalloc.c
                 $<TARGET_OBJECTS:pfam_core_objects>)
  target_include_directories(test_core_noalloc PRIVATE ${PROJECT_SOURCE_DIR}/include
                             ${PROJECT_SOURCE_DIR}/src/core ${CMAKE_CURRENT_SOURCE_DIR}/support)
  target_include_directories(test_core_noalloc SYSTEM PRIVATE ${CMOCKA_INCLUDE_DIR})
  target_link_libraries(test_core_noalloc PRIVATE ${CMOCKA_LIBRARY} m pfam_warnings)
  target_compile_definitions(test_core_noalloc PRIVATE _POSIX_C_SOURCE=200809L)
  target_link_options(test_core_noalloc PRIVATE
    "LINKER:--wrap=malloc,--wrap=calloc,--wrap=realloc,--wrap=free")
  add_test(NAME core/noalloc COMMAND test_core_noalloc)
endif()

# No allocation calls and no writable data, read from the object code.
# Sanitizer and coverage instrumentation add data of their own, so
# instrumented builds skip this check (the plain builds run it).
if(CMAKE_NM AND UNIX AND NOT APPLE AND NOT PFAM_SANITIZE
   AND NOT CMAKE_C_FLAGS MATCHES "-fsanitize|--coverage")
  add_test(NAME core/symbols COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM}
           -DLIB=$<TARGET_FILE:parafoil_am> -P ${CMAKE_CURRENT_SOURCE_DIR}/core/check_symbols.cmake)
endif()

# A shared library exports exactly what its headers declare (PFAM_API).
# Coverage and sanitizer runtimes export symbols of their own, so
# instrumented builds skip it (as the symbols check above).
if(BUILD_SHARED_LIBS AND CMAKE_NM AND UNIX AND NOT APPLE AND NOT PFAM_SANITIZE
   AND NOT CMAKE_C_FLAGS MATCHES "-fsanitize|--coverage")
  set(_pfam_core_headers "")
  foreach(h status diag version canopy terms matrix dynamics ellipsoid air)
    list(APPEND _pfam_core_headers ${PROJECT_SOURCE_DIR}/include/parafoil_am/${h}.h)
  endforeach()
  add_test(NAME core/exports COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM}
           -DLIB=$<TARGET_FILE:parafoil_am> "-DHEADERS=${_pfam_core_headers}"
           -P ${CMAKE_CURRENT_SOURCE_DIR}/support/check_exports.cmake)
  if(TARGET parafoil_am_panel)
    set(_pfam_panel_headers "")
    foreach(h mesh mesh_io mesh_shapes panel)
      list(APPEND _pfam_panel_headers ${PROJECT_SOURCE_DIR}/include/parafoil_am/${h}.h)
    endforeach()
    add_test(NAME panel/exports COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM}
             -DLIB=$<TARGET_FILE:parafoil_am_panel> "-DHEADERS=${_pfam_panel_headers}"
             -P ${CMAKE_CURRENT_SOURCE_DIR}/support/check_exports.cmake)
  endif()
endif()

# The headers compile as C++ (extern "C"), and a C++ program links.
include(CheckLanguage)
check_language(CXX)
if(CMAKE_CXX_COMPILER)
  enable_language(CXX)
  add_executable(test_core_cxx core/test_cxx.cpp)
  target_link_libraries(test_core_cxx PRIVATE parafoil_am::parafoil_am)
  target_compile_options(test_core_cxx PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra
                         -Wpedantic -Wshadow -Wconversion -Wdouble-promotion>)
  set_target_properties(test_core_cxx PROPERTIES CXX_STANDARD 98 CXX_STANDARD_REQUIRED ON
                        CXX_EXTENSIONS OFF)
  add_test(NAME core/cxx COMMAND test_core_cxx)
endif()

# ---- panel/ -----------------------------------------------------------------
if(TARGET parafoil_am_panel)
  # support/mesh_support.c: the panel tests' meshes
  add_library(pfam_testmesh STATIC support/mesh_support.c)
  target_link_libraries(pfam_testmesh PUBLIC parafoil_am::panel pfam_testsupport
                        PRIVATE pfam_warnings)
  set(_pfam_panel_tests mesh/check mesh/air io/obj io/stl shapes/section solver/solve fmm/fast)
  foreach(t IN LISTS _pfam_panel_tests)
    get_filename_component(_dir "${t}" DIRECTORY)
    get_filename_component(_topic "${t}" NAME)
    pfam_add_test(panel/${t} panel/${_dir}/test_${_topic}.c ${CMAKE_CURRENT_BINARY_DIR})
    target_link_libraries(${PFAM_LAST_TEST} PRIVATE pfam_testmesh)
  endforeach()
  # the 1.0 API as a caller meets it: the diag, versioned structs, units,
  # the STL writer, engines, canopy options
  pfam_add_test(panel/api panel/test_api.c ${CMAKE_CURRENT_BINARY_DIR})
  target_link_libraries(${PFAM_LAST_TEST} PRIVATE pfam_testmesh)
  target_compile_definitions(${PFAM_LAST_TEST} PRIVATE _POSIX_C_SOURCE=200809L) # stat
  # POSIX: fork, pipes, FIFOs and resource limits, for the readers and writer
  target_compile_definitions(test_panel_io_obj PRIVATE _POSIX_C_SOURCE=200809L)
  target_compile_definitions(test_panel_io_stl PRIVATE _POSIX_C_SOURCE=200809L)
  # Every allocation of the module made to fail in turn: its objects linked
  # with wrapped allocators, as for core/noalloc.
  if(CMAKE_C_COMPILER_ID MATCHES "GNU|Clang" AND UNIX AND NOT APPLE)
    add_executable(test_panel_internal panel/test_internal.c support/mesh_support.c
                   support/failalloc.c $<TARGET_OBJECTS:pfam_panel_objects>)
    target_include_directories(test_panel_internal PRIVATE ${PROJECT_SOURCE_DIR}/src)
    target_link_libraries(test_panel_internal PRIVATE pfam_testsupport pfam_warnings
                          Threads::Threads)
    target_link_options(test_panel_internal PRIVATE
      "LINKER:--wrap=malloc,--wrap=calloc,--wrap=realloc,--wrap=free,--wrap=newlocale,--wrap=pthread_create")
    target_compile_definitions(test_panel_internal PRIVATE _POSIX_C_SOURCE=200809L) # newlocale
    add_test(NAME panel/internal COMMAND test_panel_internal ${CMAKE_CURRENT_BINARY_DIR})
  endif()
endif()

# ---- programs/: each program run as a user would run it -----------------------
if(TARGET pfam-print)
  pfam_add_test(programs/pfam-print programs/test_pfam_print.c $<TARGET_FILE:pfam-print>
                ${CMAKE_CURRENT_BINARY_DIR})
  # POSIX: system() and the wait macros
  target_compile_definitions(${PFAM_LAST_TEST} PRIVATE _POSIX_C_SOURCE=200809L)
endif()
if(TARGET pfam-sim AND TARGET pfam-fig6)
  pfam_add_test(programs/pfam-sim programs/test_pfam_sim.c $<TARGET_FILE:pfam-sim>
                $<TARGET_FILE:pfam-fig6> ${CMAKE_CURRENT_BINARY_DIR})
endif()
if(TARGET pfam-panel)
  pfam_add_test(programs/pfam-panel programs/test_pfam_panel.c $<TARGET_FILE:pfam-panel>
                ${CMAKE_CURRENT_BINARY_DIR})
  target_compile_definitions(${PFAM_LAST_TEST} PRIVATE _POSIX_C_SOURCE=200809L) # fork, mkfifo
endif()

# ---- bindings/ ----------------------------------------------------------------
# The binding table (src/bindings/api.py) against the headers, and the
# generated wrappers, stubs and help files up to date (generate.py --check):
# a header or table changed without running the generator fails here.
find_program(PFAM_PYTHON3 NAMES python3)
if(PFAM_PYTHON3)
  add_test(NAME bindings/generate
           COMMAND ${PFAM_PYTHON3} -m unittest discover -s ${CMAKE_CURRENT_SOURCE_DIR}/bindings
                   -p "test_*.py")
  add_test(NAME bindings/check
           COMMAND ${PFAM_PYTHON3} ${PROJECT_SOURCE_DIR}/src/bindings/generate.py --check)
endif()

# ---- validation/ and bench/: the programs at their doors -----------------------
# usage, output and round-trip errors of pfam-sweep, pfam-panel-validate and
# pfam-bench, pfam-panel-bench (POSIX sh; 0.3 s: the failing paths end
# before the solves, and the runs are of a few hundred panels)
if(UNIX AND TARGET pfam-sweep AND TARGET pfam-panel-validate AND TARGET pfam-bench
   AND TARGET pfam-panel-bench)
  add_test(NAME validation/programs
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/validation/test_programs.sh
                   $<TARGET_FILE:pfam-sweep> $<TARGET_FILE:pfam-panel-validate>
                   $<TARGET_FILE:pfam-bench> ${CMAKE_CURRENT_BINARY_DIR}/validation
                   $<TARGET_FILE:pfam-panel-bench>)
endif()

# ---- python/ ------------------------------------------------------------------
# The Python package (src/python), with Debian's /usr/bin/python3 when it
# exists: python/run.sh installs it into a venv in the build tree as the
# README says (its extension compiles the library's sources in) and runs
# test_parafoil_am.py from there: its numbers against the C library's
# (pfam_reference) and pfam-panel's, batches against scalar calls, errors.
# Without numpy, the Python headers, venv or setuptools it skips and says why.
find_program(PFAM_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
find_program(PFAM_PYTHON NAMES python3)
if(PFAM_PYTHON AND UNIX AND TARGET pfam-panel)
  add_executable(pfam_reference python/pfam_reference.c)
  target_link_libraries(pfam_reference PRIVATE parafoil_am::parafoil_am pfam_warnings)
  target_include_directories(pfam_reference PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
  # the panel module's refusal too (refusals.h)
  target_link_libraries(pfam_reference PRIVATE parafoil_am::panel)
  target_compile_definitions(pfam_reference PRIVATE PFAMT_WITH_PANEL)
  add_test(NAME python COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/python/run.sh ${PFAM_PYTHON}
           ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/python
           $<TARGET_FILE:pfam_reference> $<TARGET_FILE:pfam-panel>)
  set_tests_properties(python PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900 LABELS python)
  # examples/python/monte_carlo.py, in one process and on a Dask cluster
  add_test(NAME examples/python COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/python/run.sh ${PFAM_PYTHON}
           ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/python
           $<TARGET_FILE:pfam_reference> $<TARGET_FILE:pfam-panel>
           ${CMAKE_CURRENT_SOURCE_DIR}/examples/python)
  set_tests_properties(examples/python PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900 LABELS python
                       DEPENDS python RESOURCE_LOCK python_venv)
  set_tests_properties(python PROPERTIES RESOURCE_LOCK python_venv)
endif()
