# libparafoil_am: the core library, Barrows (2002) and the dynamics; libc and
# libm only, no allocation, no global state.

set(PFAM_CORE_SOURCES
  status.c
  version.c
  canopy.c
  flat.c
  arched.c
  matrix.c
  translate.c
  centres.c
  rigid.c
  dynamics.c
  lissaman_brown.c
  corrected.c
  ellipsoid.c
  air.c
  diag.c)

# Each source is compiled once, into an object library; the library, the
# MEX functions and the tests that link the objects with wrapped allocators
# use the objects. Position-independent, so that the same objects make a
# shared library too.
add_library(pfam_core_objects OBJECT ${PFAM_CORE_SOURCES})
target_include_directories(pfam_core_objects PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_compile_definitions(pfam_core_objects PRIVATE PFAM_BUILDING)
if(BUILD_SHARED_LIBS)
  target_compile_definitions(pfam_core_objects PUBLIC PFAM_SHARED)
endif()
set_target_properties(pfam_core_objects PROPERTIES
  C_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON
  POSITION_INDEPENDENT_CODE ON)
target_link_libraries(pfam_core_objects PRIVATE pfam_warnings)

add_library(parafoil_am $<TARGET_OBJECTS:pfam_core_objects>)
add_library(parafoil_am::parafoil_am ALIAS parafoil_am)
target_include_directories(parafoil_am PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
if(BUILD_SHARED_LIBS)
  target_compile_definitions(parafoil_am PUBLIC PFAM_SHARED)
endif()
set_target_properties(parafoil_am PROPERTIES
  VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR}
  EXPORT_NAME parafoil_am)
if(UNIX)
  target_link_libraries(parafoil_am PRIVATE m)
endif()
