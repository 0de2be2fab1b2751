# Example programs, one per use.

add_executable(pfam-print pfam_print.c)
target_link_libraries(pfam-print PRIVATE parafoil_am::parafoil_am pfam_warnings)
set_target_properties(pfam-print PROPERTIES C_STANDARD 99 C_EXTENSIONS OFF)
if(UNIX)
  target_link_libraries(pfam-print PRIVATE m)
endif()
if(PFAM_INSTALL)
  install(TARGETS pfam-print RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
