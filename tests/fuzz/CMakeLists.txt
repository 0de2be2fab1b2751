# libFuzzer harnesses (clang only): cmake -DPFAM_BUILD_FUZZERS=ON with CC=clang.
# The library's objects are instrumented for this build (coverage for the
# fuzzer, ASan and UBSan), and each harness links them.
set(_pfam_fuzz_flags -fsanitize=address,undefined -fno-sanitize-recover=all -g -O1)
foreach(lib pfam_core_objects pfam_panel_objects)
  if(TARGET ${lib})
    target_compile_options(${lib} PRIVATE -fsanitize=fuzzer-no-link ${_pfam_fuzz_flags})
  endif()
endforeach()

add_executable(fuzz_core fuzz_core.c $<TARGET_OBJECTS:pfam_core_objects>)
set(_pfam_fuzzers fuzz_core)
if(PFAM_BUILD_PANEL)
  add_executable(fuzz_obj fuzz_obj.c $<TARGET_OBJECTS:pfam_core_objects>
                 $<TARGET_OBJECTS:pfam_panel_objects>)
  list(APPEND _pfam_fuzzers fuzz_obj)
  target_compile_definitions(fuzz_obj PRIVATE _POSIX_C_SOURCE=200809L) # open_memstream
  add_executable(fuzz_stl fuzz_stl.c $<TARGET_OBJECTS:pfam_core_objects>
                 $<TARGET_OBJECTS:pfam_panel_objects>)
  list(APPEND _pfam_fuzzers fuzz_stl)
endif()
foreach(t IN LISTS _pfam_fuzzers)
  target_include_directories(${t} PRIVATE ${PROJECT_SOURCE_DIR}/include ${PROJECT_SOURCE_DIR}/src/core)
  target_compile_options(${t} PRIVATE -fsanitize=fuzzer ${_pfam_fuzz_flags})
  target_link_options(${t} PRIVATE -fsanitize=fuzzer ${_pfam_fuzz_flags})
  target_link_libraries(${t} PRIVATE m)
endforeach()
