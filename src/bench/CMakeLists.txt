# Benchmarks: programs that report figures. Never run as timed tests.
# (bench.py times the Python package, bench_pfam.m the MEX functions.)

add_executable(pfam-bench bench_core.c)
target_link_libraries(pfam-bench PRIVATE parafoil_am::parafoil_am pfam_warnings)
if(UNIX)
  target_link_libraries(pfam-bench PRIVATE m) # floor, for its arguments
endif()
# clock_gettime is POSIX
target_compile_definitions(pfam-bench PRIVATE _POSIX_C_SOURCE=200809L)

# pfam-panel-bench: the panel module's time, memory and error against N,
# dense and fast (the table and plot of docs/panel.md)
if(TARGET parafoil_am_panel AND TARGET pfam_program_support)
  add_executable(pfam-panel-bench bench_panel.c)
  target_link_libraries(pfam-panel-bench PRIVATE parafoil_am::panel pfam_program_support
                        pfam_warnings)
  target_compile_definitions(pfam-panel-bench PRIVATE _POSIX_C_SOURCE=200809L) # output.h
endif()
