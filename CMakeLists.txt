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
option(PFAM_BUILD_EXAMPLES "Build the example programs" ${PFAM_TOP_LEVEL})
option(PFAM_BUILD_BENCHMARKS "Build the benchmark programs" ${PFAM_TOP_LEVEL})
option(PFAM_WARNINGS_AS_ERRORS "Turn compiler warnings into errors" OFF)
option(PFAM_INSTALL "Generate the install target" ${PFAM_TOP_LEVEL})
option(PFAM_BUILD_FUZZERS "Build the libFuzzer harnesses (clang)" OFF)

include(GNUInstallDirs)

if(PFAM_TOP_LEVEL)
  if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
  endif()
  set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/bin")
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

# The core library's sources, with absolute paths so that the tests and the
# fuzzers, which compile them again with their own flags, can use the list as is.
set(PFAM_SOURCES
  ${PROJECT_SOURCE_DIR}/src/status.c
  ${PROJECT_SOURCE_DIR}/src/version.c
  ${PROJECT_SOURCE_DIR}/src/canopy.c
  ${PROJECT_SOURCE_DIR}/src/flat.c
  ${PROJECT_SOURCE_DIR}/src/arched.c
  ${PROJECT_SOURCE_DIR}/src/matrix.c
  ${PROJECT_SOURCE_DIR}/src/translate.c
  ${PROJECT_SOURCE_DIR}/src/centres.c
  ${PROJECT_SOURCE_DIR}/src/rigid.c
  ${PROJECT_SOURCE_DIR}/src/dynamics.c
  ${PROJECT_SOURCE_DIR}/src/lissaman_brown.c
  ${PROJECT_SOURCE_DIR}/src/ellipsoid.c)
set(PFAM_PANEL_SOURCES
  ${PROJECT_SOURCE_DIR}/src/panel_mesh.c
  ${PROJECT_SOURCE_DIR}/src/panel_influence.c
  ${PROJECT_SOURCE_DIR}/src/panel_solve.c
  ${PROJECT_SOURCE_DIR}/src/panel_obj.c)

add_library(parafoil_am ${PFAM_SOURCES})
add_library(parafoil_am::parafoil_am ALIAS parafoil_am)
target_include_directories(parafoil_am PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_definitions(parafoil_am PRIVATE PFAM_BUILDING)
if(BUILD_SHARED_LIBS)
  target_compile_definitions(parafoil_am PUBLIC PFAM_SHARED)
endif()
set_target_properties(parafoil_am PROPERTIES
  C_STANDARD 99
  C_STANDARD_REQUIRED ON
  C_EXTENSIONS OFF
  C_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON
  VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR}
  EXPORT_NAME parafoil_am)
target_link_libraries(parafoil_am PRIVATE $<BUILD_INTERFACE:pfam_warnings>)
if(UNIX)
  target_link_libraries(parafoil_am PRIVATE m)
endif()

# The optional panel module: potential flow about any closed surface. It
# allocates (O(N^2) memory), so it is a library of its own.
option(PFAM_BUILD_PANEL "Build the panel module libparafoil_am_panel" ON)
if(PFAM_BUILD_PANEL)
  add_library(parafoil_am_panel ${PFAM_PANEL_SOURCES})
  add_library(parafoil_am::panel ALIAS parafoil_am_panel)
  target_include_directories(parafoil_am_panel PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  # POSIX: clock_gettime, for the timings the result reports
  target_compile_definitions(parafoil_am_panel PRIVATE PFAM_BUILDING _POSIX_C_SOURCE=200809L)
  set_target_properties(parafoil_am_panel PROPERTIES
    C_STANDARD 99
    C_STANDARD_REQUIRED ON
    C_EXTENSIONS OFF
    C_VISIBILITY_PRESET hidden
    VERSION ${PROJECT_VERSION}
    SOVERSION ${PROJECT_VERSION_MAJOR}
    EXPORT_NAME panel)
  target_link_libraries(parafoil_am_panel PUBLIC parafoil_am PRIVATE $<BUILD_INTERFACE:pfam_warnings>)
  if(UNIX)
    target_link_libraries(parafoil_am_panel PRIVATE m)
  endif()
endif()

if(PFAM_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()

# The API reference: `cmake --build build --target docs` (needs Doxygen).
find_program(PFAM_DOXYGEN doxygen)
if(PFAM_DOXYGEN AND PFAM_TOP_LEVEL)
  set(PFAM_DOCS_OUT "${PROJECT_BINARY_DIR}/docs")
  configure_file(docs/Doxyfile.in "${PROJECT_BINARY_DIR}/Doxyfile" @ONLY)
  add_custom_target(docs
    COMMAND ${PFAM_DOXYGEN} "${PROJECT_BINARY_DIR}/Doxyfile"
    WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}"
    COMMENT "Doxygen: the API reference in ${PFAM_DOCS_OUT}/html"
    VERBATIM)
endif()

if(PFAM_BUILD_BENCHMARKS)
  add_subdirectory(tests/bench)
  if(TARGET parafoil_am_panel AND TARGET pfam_example_support)
    add_subdirectory(tests/validation)
  endif()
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

  # Templates are written here to keep the top level to the design card's list.
  file(WRITE "${PROJECT_BINARY_DIR}/parafoil_amConfig.cmake.in" [=[
@PACKAGE_INIT@
include("${CMAKE_CURRENT_LIST_DIR}/parafoil_amTargets.cmake")
check_required_components(parafoil_am)
]=])
  file(WRITE "${PROJECT_BINARY_DIR}/parafoil_am.pc.in" [=[
prefix=@CMAKE_INSTALL_PREFIX@
exec_prefix=${prefix}
libdir=${prefix}/@CMAKE_INSTALL_LIBDIR@
includedir=${prefix}/@CMAKE_INSTALL_INCLUDEDIR@

Name: parafoil_am
Description: @PROJECT_DESCRIPTION@
Version: @PROJECT_VERSION@
Cflags: -I${includedir} @PFAM_PC_CFLAGS@
Libs: -L${libdir} -lparafoil_am
Libs.private: -lm
]=])
  configure_package_config_file("${PROJECT_BINARY_DIR}/parafoil_amConfig.cmake.in"
    "${PROJECT_BINARY_DIR}/parafoil_amConfig.cmake"
    INSTALL_DESTINATION ${PFAM_CMAKE_DIR})
  # 0.x: a minor release may break the API, so only the same minor matches.
  write_basic_package_version_file("${PROJECT_BINARY_DIR}/parafoil_amConfigVersion.cmake"
    COMPATIBILITY SameMinorVersion)
  install(FILES
    "${PROJECT_BINARY_DIR}/parafoil_amConfig.cmake"
    "${PROJECT_BINARY_DIR}/parafoil_amConfigVersion.cmake"
    DESTINATION ${PFAM_CMAKE_DIR})

  if(BUILD_SHARED_LIBS)
    set(PFAM_PC_CFLAGS "-DPFAM_SHARED")
  else()
    set(PFAM_PC_CFLAGS "")
  endif()
  configure_file("${PROJECT_BINARY_DIR}/parafoil_am.pc.in" "${PROJECT_BINARY_DIR}/parafoil_am.pc" @ONLY)
  install(FILES "${PROJECT_BINARY_DIR}/parafoil_am.pc"
    DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
  if(PFAM_BUILD_PANEL)
    file(WRITE "${PROJECT_BINARY_DIR}/parafoil_am_panel.pc.in" [=[
prefix=@CMAKE_INSTALL_PREFIX@
libdir=${prefix}/@CMAKE_INSTALL_LIBDIR@
includedir=${prefix}/@CMAKE_INSTALL_INCLUDEDIR@

Name: parafoil_am_panel
Description: Panel-method apparent mass of closed surfaces (parafoil_am)
Version: @PROJECT_VERSION@
Requires: parafoil_am
Cflags: -I${includedir}
Libs: -L${libdir} -lparafoil_am_panel
Libs.private: -lm
]=])
    configure_file("${PROJECT_BINARY_DIR}/parafoil_am_panel.pc.in"
      "${PROJECT_BINARY_DIR}/parafoil_am_panel.pc" @ONLY)
    install(FILES "${PROJECT_BINARY_DIR}/parafoil_am_panel.pc"
      DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
  endif()
endif()
