# A consumer project, built by CI against parafoil_am in one of two ways:
#   -DPFAM_CONSUMER=find_package  (with CMAKE_PREFIX_PATH at an install)
#   -DPFAM_CONSUMER=subdirectory  (with PFAM_SOURCE_DIR at the source tree)
cmake_minimum_required(VERSION 3.16)
project(pfam_consumer LANGUAGES C)

set(PFAM_CONSUMER "find_package" CACHE STRING "find_package or subdirectory")
if(PFAM_CONSUMER STREQUAL "subdirectory")
  add_subdirectory(${PFAM_SOURCE_DIR} parafoil_am)
else()
  find_package(parafoil_am 1.0 REQUIRED)
endif()

add_executable(consumer consumer.c)
target_link_libraries(consumer PRIVATE parafoil_am::parafoil_am m)

# the panel module, through the same package
add_executable(consumer_panel consumer_panel.c)
target_link_libraries(consumer_panel PRIVATE parafoil_am::panel m)
