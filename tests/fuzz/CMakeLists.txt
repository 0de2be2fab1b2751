# libFuzzer harnesses (clang only): cmake -DPFAM_BUILD_FUZZERS=ON with CC=clang.
# Each is built from the library's sources with the fuzzer and sanitizers.
set(_pfam_fuzz_flags -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all -g -O1)

add_executable(fuzz_core fuzz_core.c ${PFAM_SOURCES})
set(_pfam_fuzzers fuzz_core)
if(PFAM_BUILD_PANEL)
  add_executable(fuzz_obj fuzz_obj.c ${PFAM_SOURCES} ${PFAM_PANEL_SOURCES})
  list(APPEND _pfam_fuzzers fuzz_obj)
endif()
foreach(t IN LISTS _pfam_fuzzers)
  target_include_directories(${t} PRIVATE ${PROJECT_SOURCE_DIR}/include)
  target_compile_definitions(${t} PRIVATE _POSIX_C_SOURCE=200809L) # clock_gettime (panel)
  target_compile_options(${t} PRIVATE ${_pfam_fuzz_flags})
  target_link_options(${t} PRIVATE ${_pfam_fuzz_flags})
  target_link_libraries(${t} PRIVATE m)
  set_target_properties(${t} PROPERTIES C_STANDARD 99 C_EXTENSIONS OFF)
endforeach()
