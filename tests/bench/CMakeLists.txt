# Benchmarks: programs that report figures. Never run as timed tests.

add_executable(pfam-bench bench_core.c)
target_link_libraries(pfam-bench PRIVATE parafoil_am::parafoil_am pfam_warnings)
# clock_gettime is POSIX
target_compile_definitions(pfam-bench PRIVATE _POSIX_C_SOURCE=200809L)
