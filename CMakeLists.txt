cmake_minimum_required(VERSION 3.16)

# The version lives in include/parafoil_am/version.h alone; read it from there.
file(STRINGS "${CMAKE_CURRENT_SOURCE_DIR}/include/parafoil_am/version.h" _pfam_version_lines
     REGEX "^#define PFAM_VERSION_(MAJOR|MINOR|PATCH) +[0-9]+")
foreach(_part MAJOR MINOR PATCH)
  string(REGEX MATCH "PFAM_VERSION_${_part} +([0-9]+)" _m "${_pfam_version_lines}")
  set(_pfam_v_${_part} "${CMAKE_MATCH_1}")
endforeach()

project(parafoil_am
  VERSION ${_pfam_v_MAJOR}.${_pfam_v_MINOR}.${_pfam_v_PATCH}
  DESCRIPTION "Apparent mass of parafoil canopies (Barrows 2002)"
  LANGUAGES C)

if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(PFAM_TOP_LEVEL ON)
else()
  set(PFAM_TOP_LEVEL OFF)
endif()

option(BUILD_SHARED_LIBS "Build a shared library instead of a static one" OFF)
option(PFAM_BUILD_TESTS "Build the tests (needs cmocka)" ${PFAM_TOP_LEVEL})
option(PFAM_BUILD_PROGRAMS "Build the programs (pfam-print, pfam-sim, pfam-panel, ...)" ${PFAM_TOP_LEVEL})
option(PFAM_BUILD_BENCHMARKS "Build the benchmark programs" ${PFAM_TOP_LEVEL})
option(PFAM_WARNINGS_AS_ERRORS "Turn compiler warnings into errors" OFF)
option(PFAM_INSTALL "Generate the install target" ${PFAM_TOP_LEVEL})
option(PFAM_BUILD_FUZZERS "Build the libFuzzer harnesses (clang)" OFF)
option(PFAM_SANITIZE "Build everything with AddressSanitizer and UBSan (gcc or clang)" OFF)

include(GNUInstallDirs)

if(PFAM_TOP_LEVEL)
  if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
  endif()
  set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/bin")
endif()

# Installed programs and the panel library find the installed libraries
# relative to themselves ($ORIGIN), so that a shared install works from any
# prefix, given at configure or at install time, and after it is moved. The
# build tree keeps its own RPATH (CMake's default). A static build needs
# none. Set before any target.
if(PFAM_INSTALL AND BUILD_SHARED_LIBS AND NOT DEFINED CMAKE_INSTALL_RPATH)
  if(IS_ABSOLUTE "${CMAKE_INSTALL_LIBDIR}")
    set(CMAKE_INSTALL_RPATH "${CMAKE_INSTALL_LIBDIR}")
  else()
    # bin/ to lib/, and lib/ to itself, as relative paths
    file(RELATIVE_PATH _pfam_bin_to_lib "/_/${CMAKE_INSTALL_BINDIR}" "/_/${CMAKE_INSTALL_LIBDIR}")
    set(CMAKE_INSTALL_RPATH "$ORIGIN/${_pfam_bin_to_lib}")
  endif()
endif()

if(PFAM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# The strict warning set of the project; applied to our own targets only and
# never exported to consumers.
add_library(pfam_warnings INTERFACE)
if(CMAKE_C_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(pfam_warnings INTERFACE
    -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wdouble-promotion
    $<$<COMPILE_LANGUAGE:C>:-Wstrict-prototypes -Wmissing-prototypes>)
  if(PFAM_WARNINGS_AS_ERRORS)
    target_compile_options(pfam_warnings INTERFACE -Werror)
  endif()
endif()

# One C standard for every target of the project (directory scope: a parent
# project that adds this one as a subdirectory keeps its own).
set(CMAKE_C_STANDARD 99)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)

# The products, each in a folder of its own (src/*/CMakeLists.txt).
add_subdirectory(src/core)     # libparafoil_am
option(PFAM_BUILD_PANEL "Build the panel module libparafoil_am_panel" ON)
if(PFAM_BUILD_PANEL)
  # the fast method's threads (POSIX threads: part of libc in glibc 2.34 on);
  # found here, so that the tests that link the panel's objects see it too
  find_package(Threads REQUIRED)
  add_subdirectory(src/panel)  # libparafoil_am_panel
endif()

# The installed programs (pfam-print, pfam-sim, pfam-panel) and their support.
if(PFAM_BUILD_PROGRAMS)
  add_subdirectory(src/programs)
endif()

# The API reference: `cmake --build build --target docs` (needs Doxygen).
find_program(PFAM_DOXYGEN doxygen)
if(PFAM_TOP_LEVEL)
  if(PFAM_DOXYGEN)
    set(PFAM_DOCS_OUT "${PROJECT_BINARY_DIR}/docs")
    configure_file(docs/Doxyfile.in "${PROJECT_BINARY_DIR}/Doxyfile" @ONLY)
    add_custom_target(docs
      COMMAND ${PFAM_DOXYGEN} "${PROJECT_BINARY_DIR}/Doxyfile"
      WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}"
      COMMENT "Doxygen: the API reference in ${PFAM_DOCS_OUT}/html"
      VERBATIM)
  else()
    # The target exists anyway, and says what is missing instead of
    # "no rule to make target".
    add_custom_target(docs
      COMMAND ${CMAKE_COMMAND} -E echo
        "docs: doxygen was not found. Install it (Debian: apt-get install doxygen), then configure again: cmake -S ${PROJECT_SOURCE_DIR} -B ${PROJECT_BINARY_DIR}"
      COMMAND ${CMAKE_COMMAND} -E false
      VERBATIM)
  endif()
endif()

# The benchmarks (src/bench) and the validation programs that write docs/
# (src/validation): programs of the project's own, not installed.
if(PFAM_BUILD_BENCHMARKS)
  add_subdirectory(src/bench)
endif()
if(PFAM_BUILD_PROGRAMS)
  add_subdirectory(src/validation)
endif()

if(PFAM_BUILD_FUZZERS)
  if(NOT CMAKE_C_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "PFAM_BUILD_FUZZERS needs clang (libFuzzer)")
  endif()
  add_subdirectory(tests/fuzz)
endif()

if(PFAM_BUILD_TESTS)
  include(CTest)
  add_subdirectory(tests)
endif()

# Octave and MATLAB functions (MEX) for the core library, in build/matlab
# (needs Octave's mkoctfile or MATLAB; src/matlab/CMakeLists.txt).
option(PFAM_BUILD_MEX "Build the Octave and MATLAB functions (MEX) in build/matlab" OFF)
if(PFAM_BUILD_MEX)
  add_subdirectory(src/matlab "${PROJECT_BINARY_DIR}/matlab")
endif()

if(PFAM_INSTALL)
  include(CMakePackageConfigHelpers)
  set(PFAM_CMAKE_DIR "${CMAKE_INSTALL_LIBDIR}/cmake/parafoil_am")

  set(_pfam_install_targets parafoil_am)
  if(PFAM_BUILD_PANEL)
    list(APPEND _pfam_install_targets parafoil_am_panel)
  endif()
  install(TARGETS ${_pfam_install_targets} EXPORT parafoil_amTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
    RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
    INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(DIRECTORY include/parafoil_am DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
    FILES_MATCHING PATTERN "*.h")
  install(EXPORT parafoil_amTargets
    NAMESPACE parafoil_am::
    DESTINATION ${PFAM_CMAKE_DIR})

  # The templates are written from here, so that the top level holds only
  # the project's own folders.
  file(WRITE "${PROJECT_BINARY_DIR}/parafoil_amConfig.cmake.in" [=[
@PACKAGE_INIT@
include(CMakeFindDependencyMacro)
if(@PFAM_BUILD_PANEL@)
  find_dependency(Threads) # the panel module's threads
endif()
include("${CMAKE_CURRENT_LIST_DIR}/parafoil_amTargets.cmake")
check_required_components(parafoil_am)
]=])
  configure_package_config_file("${PROJECT_BINARY_DIR}/parafoil_amConfig.cmake.in"
    "${PROJECT_BINARY_DIR}/parafoil_amConfig.cmake"
    INSTALL_DESTINATION ${PFAM_CMAKE_DIR})
  # From 1.0, only a major release may break the API or the ABI.
  write_basic_package_version_file("${PROJECT_BINARY_DIR}/parafoil_amConfigVersion.cmake"
    COMPATIBILITY SameMajorVersion)
  install(FILES
    "${PROJECT_BINARY_DIR}/parafoil_amConfig.cmake"
    "${PROJECT_BINARY_DIR}/parafoil_amConfigVersion.cmake"
    DESTINATION ${PFAM_CMAKE_DIR})

  # pkg-config files that find the prefix from where they are (pkg-config's
  # ${pcfiledir}, i.e. <prefix>/<libdir>/pkgconfig), so that they hold for a
  # prefix given at install time (cmake --install --prefix) and after a move.
  # `pkg-config --cflags --libs` is enough as it stands, without --static: a
  # static libparafoil_am needs libm, so -lm is in Libs then.
  if(IS_ABSOLUTE "${CMAKE_INSTALL_LIBDIR}")
    set(PFAM_PC_PREFIX "${CMAKE_INSTALL_PREFIX}")
    set(PFAM_PC_LIBDIR "${CMAKE_INSTALL_LIBDIR}")
  else()
    file(RELATIVE_PATH _pfam_pc_up "/_/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/_")
    string(REGEX REPLACE "/$" "" _pfam_pc_up "${_pfam_pc_up}") # ../.. for lib
    set(PFAM_PC_PREFIX "\${pcfiledir}/${_pfam_pc_up}")
    set(PFAM_PC_LIBDIR "\${prefix}/${CMAKE_INSTALL_LIBDIR}")
  endif()
  if(IS_ABSOLUTE "${CMAKE_INSTALL_INCLUDEDIR}")
    set(PFAM_PC_INCLUDEDIR "${CMAKE_INSTALL_INCLUDEDIR}")
  else()
    set(PFAM_PC_INCLUDEDIR "\${prefix}/${CMAKE_INSTALL_INCLUDEDIR}")
  endif()
  if(BUILD_SHARED_LIBS)
    set(PFAM_PC_CFLAGS " -DPFAM_SHARED")
    set(PFAM_PC_LIBS "")
  else()
    set(PFAM_PC_CFLAGS "")
    set(PFAM_PC_LIBS " -lm")
  endif()
  # a static panel library needs the thread library too
  if(BUILD_SHARED_LIBS)
    set(PFAM_PC_PANEL_LIBS "")
  else()
    set(PFAM_PC_PANEL_LIBS " -pthread")
  endif()
  file(WRITE "${PROJECT_BINARY_DIR}/parafoil_am.pc.in" [=[
prefix=@PFAM_PC_PREFIX@
exec_prefix=${prefix}
libdir=@PFAM_PC_LIBDIR@
includedir=@PFAM_PC_INCLUDEDIR@

Name: parafoil_am
Description: @PROJECT_DESCRIPTION@
Version: @PROJECT_VERSION@
Cflags: -I${includedir}@PFAM_PC_CFLAGS@
Libs: -L${libdir} -lparafoil_am@PFAM_PC_LIBS@
Libs.private: -lm
]=])
  configure_file("${PROJECT_BINARY_DIR}/parafoil_am.pc.in" "${PROJECT_BINARY_DIR}/parafoil_am.pc" @ONLY)
  install(FILES "${PROJECT_BINARY_DIR}/parafoil_am.pc"
    DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
  if(PFAM_BUILD_PANEL)
    # the core's Libs (Requires) follow the panel's, with -lm if static
    file(WRITE "${PROJECT_BINARY_DIR}/parafoil_am_panel.pc.in" [=[
prefix=@PFAM_PC_PREFIX@
exec_prefix=${prefix}
libdir=@PFAM_PC_LIBDIR@
includedir=@PFAM_PC_INCLUDEDIR@

Name: parafoil_am_panel
Description: Panel-method apparent mass of closed surfaces (parafoil_am)
Version: @PROJECT_VERSION@
Requires: parafoil_am = @PROJECT_VERSION@
Cflags: -I${includedir}@PFAM_PC_CFLAGS@
Libs: -L${libdir} -lparafoil_am_panel@PFAM_PC_PANEL_LIBS@
Libs.private: -lm -pthread
]=])
    configure_file("${PROJECT_BINARY_DIR}/parafoil_am_panel.pc.in"
      "${PROJECT_BINARY_DIR}/parafoil_am_panel.pc" @ONLY)
    install(FILES "${PROJECT_BINARY_DIR}/parafoil_am_panel.pc"
      DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
  endif()
endif()
