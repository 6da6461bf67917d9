# One benchmark program per *_bench.cpp file.
file(GLOB bench_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
foreach(src ${bench_srcs})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE blocksim_tuning blocksim_design benchmark::benchmark)
  target_compile_definitions(${name} PRIVATE BLOCKSIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
endforeach()

# pso_quality_bench runs pagmo2's PSO side by side with ours when pagmo is installed (Debian: libpagmo-dev);
# without it the program still builds and compares our variants only.
find_package(Pagmo QUIET)
if(Pagmo_FOUND AND TARGET pso_quality_bench)
  target_link_libraries(pso_quality_bench PRIVATE Pagmo::pagmo)
  target_compile_definitions(pso_quality_bench PRIVATE BLOCKSIM_HAVE_PAGMO=1)
  message(STATUS "pagmo2 ${Pagmo_VERSION} found: pso_quality_bench compares against its PSO")
endif()

# cvode_plain: SUNDIALS CVODE called directly on the stiff problems of diagrams/stiff/, the baseline of
# scripts/stiff_bench.sh (not a Google Benchmark program: it prints its own table). Debian: libsundials-dev,
# whose CMake package names its libraries SUNDIALS::<name>_shared / _static.
find_package(SUNDIALS CONFIG QUIET)
if(SUNDIALS_FOUND AND TARGET SUNDIALS::cvode_shared)
  add_executable(cvode_plain ${CMAKE_CURRENT_SOURCE_DIR}/cvode_plain.cpp)
  target_link_libraries(cvode_plain PRIVATE SUNDIALS::cvode_shared SUNDIALS::nvecserial_shared
                        SUNDIALS::sunmatrixdense_shared SUNDIALS::sunlinsoldense_shared)
else()
  message(STATUS "SUNDIALS not found (apt-get install libsundials-dev): cvode_plain is not built")
endif()

# stiff_repeat: blocksim's bdf solves of the stiff diagrams, best of N in one process (scripts/stiff_bench.sh).
add_executable(stiff_repeat ${CMAKE_CURRENT_SOURCE_DIR}/stiff_repeat.cpp)
target_link_libraries(stiff_repeat PRIVATE blocksim_tuning)
