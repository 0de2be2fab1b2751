# Example programs, one per use.

# helpers shared by the programs: flag parsing, matrix output, SVG plots and
# checked output (output.c: POSIX open, rename, fsync)
add_library(pfam_example_support STATIC cli.c report.c svgplot.c output.c)
target_link_libraries(pfam_example_support PUBLIC parafoil_am::parafoil_am PRIVATE pfam_warnings)
target_compile_definitions(pfam_example_support PRIVATE _POSIX_C_SOURCE=200809L)
target_include_directories(pfam_example_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
if(UNIX)
  target_link_libraries(pfam_example_support PUBLIC m)
endif()

add_executable(pfam-print pfam_print.c)
target_link_libraries(pfam-print PRIVATE pfam_example_support pfam_warnings)
if(UNIX)
  target_link_libraries(pfam-print PRIVATE m)
endif()
if(PFAM_INSTALL)
  install(TARGETS pfam-print RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()

add_executable(pfam-sim pfam_sim.c)
target_link_libraries(pfam-sim PRIVATE pfam_example_support pfam_warnings)
target_compile_definitions(pfam-sim PRIVATE _POSIX_C_SOURCE=200809L) # clock_gettime
if(PFAM_INSTALL)
  install(TARGETS pfam-sim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()

add_executable(pfam-fig6 pfam_fig6.c)
target_link_libraries(pfam-fig6 PRIVATE pfam_example_support pfam_warnings)

if(TARGET parafoil_am_panel)
  add_executable(pfam-panel pfam_panel.c)
  target_link_libraries(pfam-panel PRIVATE parafoil_am::panel pfam_example_support pfam_warnings)
  target_compile_definitions(pfam-panel PRIVATE _POSIX_C_SOURCE=200809L) # clock_gettime
  if(PFAM_INSTALL)
    install(TARGETS pfam-panel RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  endif()
endif()
