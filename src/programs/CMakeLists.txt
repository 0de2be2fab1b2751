# The installed programs, one per use, and the support they share
# (support/: flag parsing, matrix output, SVG plots and checked output).

# output.c: POSIX open, rename, fsync
add_library(pfam_program_support STATIC support/cli.c support/failure.c support/report.c
            support/svgplot.c support/output.c)
target_link_libraries(pfam_program_support PUBLIC parafoil_am::parafoil_am PRIVATE pfam_warnings)
# POSIX and X/Open: realpath, for telling two names of one file apart
target_compile_definitions(pfam_program_support PRIVATE _POSIX_C_SOURCE=200809L _XOPEN_SOURCE=700)
target_include_directories(pfam_program_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
if(UNIX)
  target_link_libraries(pfam_program_support PUBLIC m)
endif()

add_executable(pfam-print pfam_print.c)
target_link_libraries(pfam-print PRIVATE pfam_program_support pfam_warnings)
if(PFAM_INSTALL)
  install(TARGETS pfam-print RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()

add_executable(pfam-sim pfam_sim.c)
target_link_libraries(pfam-sim PRIVATE pfam_program_support pfam_warnings)
target_compile_definitions(pfam-sim PRIVATE _POSIX_C_SOURCE=200809L) # clock_gettime
if(PFAM_INSTALL)
  install(TARGETS pfam-sim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()

if(TARGET parafoil_am_panel)
  add_executable(pfam-panel pfam_panel.c)
  target_link_libraries(pfam-panel PRIVATE parafoil_am::panel pfam_program_support pfam_warnings)
  target_compile_definitions(pfam-panel PRIVATE _POSIX_C_SOURCE=200809L) # clock_gettime
  if(PFAM_INSTALL)
    install(TARGETS pfam-panel RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  endif()
endif()
