# The validation programs: they recompute the figures and data of docs/ from
# the libraries. Not installed.

# pfam-fig6: Fig. 6 of Barrows (2002), docs/fig6.svg
add_executable(pfam-fig6 pfam_fig6.c)
target_link_libraries(pfam-fig6 PRIVATE pfam_program_support pfam_warnings)

if(TARGET parafoil_am_panel)
  # pfam-panel-validate: the panel module at 2000 and 8000 panels, with the
  # tables of docs/validation.md. Too slow for CI; run it by hand (Release).
  add_executable(pfam-panel-validate panel_validate.c)
  target_link_libraries(pfam-panel-validate PRIVATE parafoil_am::panel pfam_program_support
                        pfam_warnings)

  # pfam-sweep: the panel method over a grid of canopies (docs/accuracy.md,
  # docs/sweep/).
  add_executable(pfam-sweep pfam_sweep.c)
  target_link_libraries(pfam-sweep PRIVATE parafoil_am::panel pfam_program_support pfam_warnings
                        m)
endif()
