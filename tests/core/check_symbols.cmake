# check_symbols.cmake: prove from the object code that the library has no
# heap calls and no global state.
#   cmake -DNM=<nm> -DLIB=<library file> -P check_symbols.cmake
# Fails if the library references an allocation function, or defines any
# writable data symbol (nm types B, C, D, G, S: bss, common, data).

execute_process(COMMAND ${NM} -u ${LIB} OUTPUT_VARIABLE undefined RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "nm -u ${LIB} failed")
endif()
foreach(fn malloc calloc realloc free strdup strndup aligned_alloc posix_memalign
           memalign valloc alloca)
  if(undefined MATCHES "(^|[ \n])${fn}(@|\n|$)")
    message(FATAL_ERROR "${LIB} calls ${fn}: the core library must not allocate")
  endif()
endforeach()

execute_process(COMMAND ${NM} ${LIB} OUTPUT_VARIABLE all RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "nm ${LIB} failed")
endif()
string(REGEX MATCHALL "[0-9a-fA-F]+ [BbCDdGgSs] [^\n]+" data "${all}")
# the shared object's own linker-made symbols are not state of ours
list(FILTER data EXCLUDE REGEX " (__bss_start|_edata|_end|__dso_handle|__TMC_END__|_DYNAMIC|_GLOBAL_OFFSET_TABLE_|completed\\.[0-9]+|__do_global_dtors_aux_fini_array_entry|__frame_dummy_init_array_entry)$")
if(data)
  message(FATAL_ERROR "${LIB} has writable data (global state):\n${data}")
endif()
message(STATUS "${LIB}: no allocation calls, no writable data")
