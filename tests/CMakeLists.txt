find_package(GTest REQUIRED)
include(GoogleTest)

# One test program per folder under tests/ (tests/robot -> robot_tests, tests/tuning with its pso/ -> tuning_tests),
# each file *_test.cpp, with that folder's *_helpers.cpp. tests/support/ is shared: headers, its *.cpp (running
# the blocksim binary, ...) compiled once into blocksim_test_support and linked into every test program, plus
# the counting allocator (alloc_guard.cpp), which replaces malloc for the whole program it is in and so is
# linked into alloc_tests only.
# The test programs share one precompiled header of GoogleTest and Eigen (the first program builds it, the
# others reuse it): parsing those two dominated the compile time of a test file.
file(GLOB support_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)
list(REMOVE_ITEM support_srcs ${CMAKE_CURRENT_SOURCE_DIR}/support/alloc_guard.cpp)
add_library(blocksim_test_support OBJECT ${support_srcs})
target_link_libraries(blocksim_test_support PUBLIC blocksim_tuning GTest::gtest)
target_compile_definitions(blocksim_test_support PRIVATE BLOCKSIM_BINARY="$<TARGET_FILE:blocksim>")

set(pch_owner "")
file(GLOB groups LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(group ${groups})
  if(IS_DIRECTORY ${group})
    get_filename_component(name ${group} NAME)
    file(GLOB_RECURSE srcs CONFIGURE_DEPENDS ${group}/*_test.cpp ${group}/*_helpers.cpp)
    if(srcs)
      if(name STREQUAL "alloc")
        list(APPEND srcs ${CMAKE_CURRENT_SOURCE_DIR}/support/alloc_guard.cpp)
      endif()
      if(name STREQUAL "mpi")  # runs the tuner's small diagrams on MPI ranks
        list(APPEND srcs ${CMAKE_CURRENT_SOURCE_DIR}/tuning/tune_helpers.cpp)
      endif()
      add_executable(${name}_tests ${srcs})
      if(name STREQUAL "bench")  # the benchmark figures' table (bench/report/), built without Google Benchmark
        target_link_libraries(${name}_tests PRIVATE blocksim_bench_report)
      endif()
      target_link_libraries(${name}_tests PRIVATE blocksim_test_support blocksim_tuning blocksim_design blocksim_inspect
                            GTest::gtest GTest::gtest_main)
      target_compile_definitions(${name}_tests PRIVATE
        BLOCKSIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}" BLOCKSIM_BINARY="$<TARGET_FILE:blocksim>")
      add_dependencies(${name}_tests blocksim)
      if(BLOCKSIM_PCH)
        if(pch_owner)
          target_precompile_headers(${name}_tests REUSE_FROM ${pch_owner})
        else()
          target_precompile_headers(${name}_tests PRIVATE <gtest/gtest.h> <Eigen/Dense> <string> <vector>)
          set(pch_owner ${name}_tests)
        endif()
      endif()
      gtest_discover_tests(${name}_tests WORKING_DIRECTORY ${CMAKE_BINARY_DIR} DISCOVERY_TIMEOUT 60
                           PROPERTIES TIMEOUT 600)
    endif()
  endif()
endforeach()

# The inspector's page in a real headless Chromium (tests/inspect/browser_test.py; Debian's chromium,
# chromium-driver and python3-selenium, which scripts/setup-deps.sh installs). Screenshots in inspect_browser/.
add_test(NAME inspect_browser
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/inspect/browser_test.py $<TARGET_FILE:blocksim>
                 ${CMAKE_BINARY_DIR}/inspect_browser)
set_tests_properties(inspect_browser PROPERTIES TIMEOUT 300)
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/inspect_browser)
