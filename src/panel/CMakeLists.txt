# libparafoil_am_panel: the panel method, potential flow about any closed
# surface. It allocates (O(N) to O(N^2) memory) and uses POSIX threads, so it
# is a library of its own, built on the core. One folder per subsystem.

set(PFAM_PANEL_SOURCES
  fail.c
  memory.c
  # mesh/: storage, the closed-surface checks, panels and volumes
  mesh/mesh.c
  mesh/check.c
  mesh/intersect.c
  mesh/polygon.c
  mesh/geometry.c
  mesh/symmetry.c
  mesh/mass.c
  # io/: mesh files
  io/input.c
  io/obj.c
  io/stl.c
  io/output.c
  # shapes/: the generated meshes (canopies and their sections, ellipsoids)
  shapes/section.c
  shapes/generate.c
  # solver/: the integrals, the dense systems, the solve
  solver/influence.c
  solver/assembly.c
  solver/linsolve.c
  solver/solve.c
  solver/richardson.c
  # fmm/: the fast method (multipole expansions on a tree, threads)
  fmm/expansion.c
  fmm/tree.c
  fmm/threads.c
  fmm/fast.c)

add_library(pfam_panel_objects OBJECT ${PFAM_PANEL_SOURCES})
target_include_directories(pfam_panel_objects PUBLIC ${PROJECT_SOURCE_DIR}/include)
# POSIX: clock_gettime for the timings the result reports
target_compile_definitions(pfam_panel_objects PRIVATE PFAM_BUILDING _POSIX_C_SOURCE=200809L)
if(BUILD_SHARED_LIBS)
  target_compile_definitions(pfam_panel_objects PUBLIC PFAM_SHARED)
endif()
set_target_properties(pfam_panel_objects PROPERTIES
  C_VISIBILITY_PRESET hidden
  POSITION_INDEPENDENT_CODE ON)
target_link_libraries(pfam_panel_objects PRIVATE pfam_warnings)

add_library(parafoil_am_panel $<TARGET_OBJECTS:pfam_panel_objects>)
add_library(parafoil_am::panel ALIAS parafoil_am_panel)
target_include_directories(parafoil_am_panel PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
set_target_properties(parafoil_am_panel PROPERTIES
  VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR}
  EXPORT_NAME panel)
target_link_libraries(parafoil_am_panel PUBLIC parafoil_am)
# the fast method's threads (Threads, found by the top level)
target_link_libraries(pfam_panel_objects PRIVATE Threads::Threads)
target_link_libraries(parafoil_am_panel PRIVATE Threads::Threads)
if(UNIX)
  target_link_libraries(parafoil_am_panel PRIVATE m)
endif()
