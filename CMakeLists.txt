cmake_minimum_required(VERSION 3.25)
project(blocksim VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(BLOCKSIM_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(BLOCKSIM_TESTS "Build the tests" ON)
option(BLOCKSIM_BENCH "Build the benchmarks (make bench turns it on)" OFF)
option(BLOCKSIM_PCH "Precompile Eigen, yaml-cpp and GoogleTest headers (faster builds)" ON)

# ccache, where installed, makes a rebuild of unchanged sources (another build folder, a fresh clone) a copy.
find_program(BLOCKSIM_CCACHE ccache)
if(BLOCKSIM_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CMAKE_COMMAND} -E env CCACHE_BASEDIR=${CMAKE_SOURCE_DIR}
      CCACHE_SLOPPINESS=pch_defines,time_macros,include_file_mtime,include_file_ctime ${BLOCKSIM_CCACHE})
endif()

add_compile_options(-Wall -Wextra -Wpedantic)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  # GCC 12 warns falsely on std::string operator+ at -O2 and above (GCC bugs 105329, 105651: -Wrestrict,
  # -Wstringop-overflow/-overread, -Warray-bounds inside char_traits.h); with precompiled headers it inlines more and says so
  # in a dozen files. Nothing of ours is wrong; GCC 13 fixed these.
  add_compile_options(-Wno-restrict -Wno-stringop-overflow -Wno-stringop-overread -Wno-array-bounds)
endif()
if(BLOCKSIM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  # GCC 12 at -O1 with the sanitizers warns "may be used uninitialized" inside libstdc++'s <regex>, which some
  # tests use; the Release build (make test) keeps the warning for our own code.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    add_compile_options(-Wno-maybe-uninitialized)
  endif()
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(MUPARSER REQUIRED IMPORTED_TARGET muparser)
# SUNDIALS CVODE (libsundials-dev) for the bdf and adams solvers.
find_package(SUNDIALS 6 REQUIRED CONFIG)
# yaml-cpp and SUNDIALS are linked from their static archives where they are installed (Debian's -dev
# packages ship them, built as PIC): each shared library is one more for every start of blocksim to open
# and map, and one more object that the dynamic linker searches for every symbol of libstdc++ (ROBER's
# whole run: 33.4 M -> 32.5 M instructions, 0.6 M of them in ld.so). The shared ones otherwise.
set(BLOCKSIM_SUNDIALS_PARTS cvode nvecserial sunmatrixdense sunlinsoldense)
set(BLOCKSIM_SUNDIALS)
foreach(part ${BLOCKSIM_SUNDIALS_PARTS})
  if(TARGET SUNDIALS::${part}_static)
    list(APPEND BLOCKSIM_SUNDIALS SUNDIALS::${part}_static)
  else()
    list(APPEND BLOCKSIM_SUNDIALS SUNDIALS::${part}_shared)
  endif()
endforeach()
# FFTW (libfftw3-dev) for the torque metrics' power spectra, from its static archive where installed, as above.
find_path(BLOCKSIM_FFTW_INCLUDE fftw3.h REQUIRED)
find_library(BLOCKSIM_FFTW NAMES libfftw3.a fftw3 REQUIRED)
# The binary scope logs (scheduler/h5_log_writer.cpp, mat_log_writer.cpp, logio/log_reader.cpp): HDF5 (libhdf5-dev,
# the serial build) and MAT-files through matio (libmatio-dev). Both are linked shared: Debian's static
# libhdf5 pulls in libcurl and libcrypto (its read-only S3 driver) and its own szip, for nothing we use.
pkg_check_modules(HDF5 REQUIRED IMPORTED_TARGET hdf5-serial)  # Debian's serial build (FindHDF5 needs C)
pkg_check_modules(MATIO REQUIRED IMPORTED_TARGET matio)
pkg_check_modules(ZLIB REQUIRED IMPORTED_TARGET zlib)  # MAT v5's compressed variables (mat5_log_writer.cpp)
find_library(BLOCKSIM_YAML_CPP_ARCHIVE NAMES libyaml-cpp.a)
# Debian's libyaml-cpp.a and libfftw3.a are not position-independent, so a shared object (the Python
# module) links their shared libraries instead: a target with the property BLOCKSIM_SHARED_DEPS gets those
# (the generator expressions are evaluated for the target being linked), the programs the archives.
find_library(BLOCKSIM_FFTW_SHARED NAMES libfftw3.so fftw3 REQUIRED)
set(BLOCKSIM_SHARED_DEPS "$<BOOL:$<TARGET_PROPERTY:BLOCKSIM_SHARED_DEPS>>")
add_library(blocksim_fftw INTERFACE)
target_link_libraries(blocksim_fftw INTERFACE "$<IF:${BLOCKSIM_SHARED_DEPS},${BLOCKSIM_FFTW_SHARED},${BLOCKSIM_FFTW}>")
set(BLOCKSIM_YAML_CPP yaml-cpp)
if(BLOCKSIM_YAML_CPP_ARCHIVE)
  add_library(blocksim_yaml_cpp INTERFACE)
  target_link_libraries(blocksim_yaml_cpp INTERFACE "$<IF:${BLOCKSIM_SHARED_DEPS},yaml-cpp,${BLOCKSIM_YAML_CPP_ARCHIVE}>")
  target_include_directories(blocksim_yaml_cpp INTERFACE $<TARGET_PROPERTY:yaml-cpp,INTERFACE_INCLUDE_DIRECTORIES>)
  set(BLOCKSIM_YAML_CPP blocksim_yaml_cpp)
endif()

# The Python module (python/, `import blocksim`) is a shared object that links the static libraries below, so
# they must be position-independent: Debian's GCC builds PIE by default, whose code a shared object cannot
# take. Only the libraries, and only when the module is built (blocksim_library below); the programs and tests
# keep the default. What it costs is at blocksim_no_interposition below. The sanitizer build leaves the module
# out: an ASan-instrumented extension loads into an uninstrumented python3 only with LD_PRELOAD of libasan,
# which is fragile.
option(BLOCKSIM_PYTHON "Build the Python module blocksim into build/python (python/)" ON)
if(BLOCKSIM_PYTHON AND (BLOCKSIM_SANITIZE OR BLOCKSIM_FUZZ))
  message(STATUS "Python module skipped in the sanitizer/fuzz build (python3 would need LD_PRELOAD of libasan)")
  set(BLOCKSIM_PYTHON OFF)
endif()
if(BLOCKSIM_PYTHON)
  # Debian's interpreter, not whichever python3 comes first on PATH: a pyenv or venv python there has
  # neither numpy nor pytest (python3-numpy, python3-pytest are Debian packages for /usr/bin/python3), and
  # the module must be built for the interpreter that will import it.
  if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python 3.8 COMPONENTS Interpreter Development.Module)
  find_package(pybind11 2.6 CONFIG QUIET)
  if(NOT (Python_FOUND AND pybind11_FOUND))
    message(STATUS "Python module not built (apt-get install pybind11-dev python3-dev python3-numpy)")
    set(BLOCKSIM_PYTHON OFF)
  endif()
endif()

# One library per top-level folder, linked in one direction (docs/ARCHITECTURE.md):
#   util <- logio, robot <- codegen <- blocks <- scheduler <- design <- tuning -> analysis -> util; apps link
#   them all (blocks link logio too: from_file reads every scope log format; tuning links design: the study's
#   loop margins).
# Sources are globbed per folder, so that adding a block is adding a file (plus its line in
# blocks/register_all.cpp).
# Position-independent code lets another library replace any of our global functions at load time (semantic
# interposition), so GCC will not inline one into another of the same file: the real-arm PID tuning ran 11 %
# slower with the PIC libraries, 2.5 % with this flag. Nothing replaces them (they are linked statically into
# the module).
function(blocksim_no_interposition target)
  if(BLOCKSIM_PYTHON AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(${target} PRIVATE -fno-semantic-interposition)
  endif()
endfunction()

function(blocksim_library name dir)
  file(GLOB_RECURSE srcs CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/${dir}/*.cpp)
  list(FILTER srcs EXCLUDE REGEX "/tuning/mpi/")  # its own library below: the only code that sees MPI
  add_library(${name} STATIC ${srcs})
  set_target_properties(${name} PROPERTIES POSITION_INDEPENDENT_CODE ${BLOCKSIM_PYTHON})
  blocksim_no_interposition(${name})
  target_include_directories(${name} PUBLIC ${CMAKE_SOURCE_DIR})
  target_link_libraries(${name} PUBLIC ${ARGN})
endfunction()

blocksim_library(blocksim_util util ${BLOCKSIM_YAML_CPP})  # input errors, YAML checks, numbers, CSV
blocksim_library(blocksim_logio logio blocksim_util PkgConfig::HDF5 PkgConfig::MATIO)  # scope logs: formats, reader
blocksim_library(blocksim_robot robot blocksim_util Eigen3::Eigen)  # robot models: kinematics, dynamics, files
# Dynamics compiled from the shipped robot files (codegen/): the build runs its generator over
# diagrams/robots/*.yaml and compiles the straight-line C++ it writes; models of other robots use the generic
# kernels of robot/.
file(GLOB codegen_srcs CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/codegen/generator/*.cpp)
add_executable(blocksim_codegen ${codegen_srcs})
target_link_libraries(blocksim_codegen PRIVATE blocksim_robot)
file(GLOB shipped_robots CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/diagrams/robots/*.yaml)
set(generated_dynamics ${CMAKE_BINARY_DIR}/generated/robot_dynamics_generated.cpp)
add_custom_command(OUTPUT ${generated_dynamics}
                   COMMAND blocksim_codegen ${generated_dynamics} ${shipped_robots}
                   DEPENDS blocksim_codegen ${shipped_robots}
                   COMMENT "Generating the dynamics of the shipped robots")
add_library(blocksim_codegen_models STATIC ${generated_dynamics} ${CMAKE_SOURCE_DIR}/codegen/use_generated_dynamics.cpp)
set_target_properties(blocksim_codegen_models PROPERTIES POSITION_INDEPENDENT_CODE ${BLOCKSIM_PYTHON})
blocksim_no_interposition(blocksim_codegen_models)
target_include_directories(blocksim_codegen_models PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(blocksim_codegen_models PUBLIC blocksim_robot)
blocksim_library(blocksim_blocks blocks blocksim_codegen_models blocksim_logio PkgConfig::MUPARSER)  # the block library
blocksim_library(blocksim_scheduler scheduler blocksim_blocks ${BLOCKSIM_YAML_CPP} PkgConfig::MUPARSER ${BLOCKSIM_SUNDIALS}
                 PkgConfig::HDF5 PkgConfig::MATIO PkgConfig::ZLIB)  # the engine, and the scope logs' formats
blocksim_library(blocksim_analysis analysis blocksim_util blocksim_fftw)  # metrics, FFT, plots of CSV tables
target_include_directories(blocksim_analysis PRIVATE ${BLOCKSIM_FFTW_INCLUDE})
blocksim_library(blocksim_tuning tuning blocksim_scheduler blocksim_analysis blocksim_design Threads::Threads)  # PSO, tune, sweep
blocksim_library(blocksim_design design blocksim_scheduler)  # linearise, Bode, margins
# The data inspector (inspect/, `blocksim inspect`): its page's HTML, JS and CSS and Debian's dygraphs
# (libjs-dygraphs) are compiled in, so that the page it writes opens from disk with nothing else.
set(BLOCKSIM_DYGRAPHS_DIR /usr/share/javascript/dygraphs CACHE PATH "Debian's libjs-dygraphs")
if(NOT EXISTS ${BLOCKSIM_DYGRAPHS_DIR}/dygraph.min.js)
  message(FATAL_ERROR "dygraphs not found in ${BLOCKSIM_DYGRAPHS_DIR} (apt-get install libjs-dygraphs)")
endif()
set(inspect_assets inspector.html=${CMAKE_SOURCE_DIR}/inspect/page/inspector.html
    inspector.js=${CMAKE_SOURCE_DIR}/inspect/page/inspector.js inspector.css=${CMAKE_SOURCE_DIR}/inspect/page/inspector.css
    dygraph.min.js=${BLOCKSIM_DYGRAPHS_DIR}/dygraph.min.js dygraph.min.css=${BLOCKSIM_DYGRAPHS_DIR}/dygraph.min.css)
set(inspect_asset_files)
foreach(pair ${inspect_assets})
  string(REGEX REPLACE "^[^=]*=" "" f ${pair})
  list(APPEND inspect_asset_files ${f})
endforeach()
string(REPLACE ";" "|" inspect_assets_arg "${inspect_assets}")
set(inspect_assets_cpp ${CMAKE_BINARY_DIR}/generated/inspector_assets.cpp)
add_custom_command(OUTPUT ${inspect_assets_cpp}
                   COMMAND ${CMAKE_COMMAND} -DOUT=${inspect_assets_cpp} "-DINPUTS=${inspect_assets_arg}"
                           -P ${CMAKE_SOURCE_DIR}/inspect/page/embed.cmake
                   DEPENDS ${inspect_asset_files} ${CMAKE_SOURCE_DIR}/inspect/page/embed.cmake
                   COMMENT "Embedding the inspector's page and dygraphs" VERBATIM)
# `blocksim inspect --serve`: Debian's cpp-httplib (libcpp-httplib-dev), a compiled library whose header must be
# read with the definitions it was built with (its pkg-config file has them).
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
blocksim_library(blocksim_inspect inspect blocksim_tuning PkgConfig::HTTPLIB)
target_sources(blocksim_inspect PRIVATE ${inspect_assets_cpp})

# Eigen and yaml-cpp are parsed once per library instead of once per file.
if(BLOCKSIM_PCH)
  foreach(lib blocksim_robot blocksim_blocks blocksim_scheduler blocksim_tuning)
    target_precompile_headers(${lib} PRIVATE <Eigen/Dense> <yaml-cpp/yaml.h> <string> <vector>)
  endforeach()
endif()

# The command-line program's objects, compiled once: linked into blocksim and, with MPI, blocksim-mpi.
file(GLOB_RECURSE app_srcs CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/apps/*.cpp)
add_library(blocksim_app OBJECT ${app_srcs})
target_link_libraries(blocksim_app PUBLIC blocksim_tuning blocksim_design blocksim_inspect CLI11::CLI11)
target_include_directories(blocksim_app PUBLIC ${CMAKE_SOURCE_DIR})
if(BLOCKSIM_PCH)  # CLI11 is header-only and took a dozen seconds per command file
  target_precompile_headers(blocksim_app PRIVATE <CLI/CLI.hpp> <Eigen/Dense> <string> <vector>)
endif()

# MPI ranks for tune and sweep (tuning/mpi/): Open MPI from Debian (libopenmpi-dev). Without it blocksim still
# builds, and says so when it is started by mpirun or srun. With it, the MPI code lives in blocksim-mpi, and
# blocksim, linked without Open MPI's nine shared libraries (about 1.4 ms of every start), hands itself over
# to blocksim-mpi when a launcher starts it (tuning/mpi/handover.cpp).
find_package(MPI COMPONENTS CXX)
if(MPI_CXX_FOUND)
  add_library(blocksim_mpi STATIC ${CMAKE_SOURCE_DIR}/tuning/mpi/cluster.cpp ${CMAKE_SOURCE_DIR}/tuning/mpi/wire.cpp
              ${CMAKE_SOURCE_DIR}/tuning/mpi/launch.cpp)
  target_link_libraries(blocksim_mpi PUBLIC blocksim_tuning PRIVATE MPI::MPI_CXX)
  add_library(blocksim_launch STATIC ${CMAKE_SOURCE_DIR}/tuning/mpi/handover.cpp
              ${CMAKE_SOURCE_DIR}/tuning/mpi/launch.cpp)
  add_executable(blocksim-mpi $<TARGET_OBJECTS:blocksim_app>)
  target_link_libraries(blocksim-mpi PRIVATE blocksim_mpi blocksim_tuning blocksim_design blocksim_inspect CLI11::CLI11)
else()
  message(STATUS "MPI not found (apt-get install libopenmpi-dev): blocksim tune/sweep run in one process only")
  add_library(blocksim_launch STATIC ${CMAKE_SOURCE_DIR}/tuning/mpi/no_mpi.cpp
              ${CMAKE_SOURCE_DIR}/tuning/mpi/launch.cpp)
endif()
target_link_libraries(blocksim_launch PUBLIC blocksim_tuning)
target_include_directories(blocksim_launch PUBLIC ${CMAKE_SOURCE_DIR})

add_executable(blocksim $<TARGET_OBJECTS:blocksim_app>)
target_link_libraries(blocksim PRIVATE blocksim_launch blocksim_tuning blocksim_design blocksim_inspect CLI11::CLI11)
if(TARGET blocksim-mpi)
  add_dependencies(blocksim blocksim-mpi)  # whatever runs blocksim under mpirun (tests/mpi) needs it built
endif()

# bin/bench_report: the benchmark figures' table against bench/targets.yaml (bench/report/, scripts/bench.sh).
# Built always, as its tests are: it reads the benchmarks' JSON with yaml-cpp and needs no Google Benchmark.
add_library(blocksim_bench_report STATIC ${CMAKE_SOURCE_DIR}/bench/report/report.cpp)
target_include_directories(blocksim_bench_report PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(blocksim_bench_report PUBLIC blocksim_util)
add_executable(bench_report ${CMAKE_SOURCE_DIR}/bench/report/main.cpp)
target_link_libraries(bench_report PRIVATE blocksim_bench_report)

if(BLOCKSIM_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(BLOCKSIM_PYTHON)
  add_subdirectory(python)
endif()
if(BLOCKSIM_BENCH)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_subdirectory(bench)
  endif()
endif()

# libFuzzer targets over every format the program reads (tests/fuzz/), clang only; tests/fuzz/run.sh
# (`make fuzz`) configures a build with them. The libraries get coverage instrumentation and ASan/UBSan too, so
# the fuzzer sees into them and a bug anywhere below the loader is a crash.
option(BLOCKSIM_FUZZ "Build the libFuzzer targets of tests/fuzz/ (needs clang)" OFF)
if(BLOCKSIM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "BLOCKSIM_FUZZ needs clang++ (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  set(fuzz_flags -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  foreach(lib blocksim_util blocksim_robot blocksim_codegen_models blocksim_blocks blocksim_scheduler
          blocksim_analysis blocksim_tuning)
    target_compile_options(${lib} PRIVATE ${fuzz_flags})
  endforeach()
  # The programs that link the instrumented libraries: the command and the build-time code generator.
  foreach(exe blocksim blocksim_codegen)
    target_compile_options(${exe} PRIVATE ${fuzz_flags})
    target_link_options(${exe} PRIVATE -fsanitize=fuzzer-no-link,address,undefined)
  endforeach()
  # The private folder each target writes its inputs into (tests/fuzz/fuzz_folder.hpp).
  add_library(blocksim_fuzz_folder STATIC tests/fuzz/fuzz_folder.cpp)
  target_compile_options(blocksim_fuzz_folder PRIVATE ${fuzz_flags})
  target_compile_definitions(blocksim_fuzz_folder PRIVATE BLOCKSIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  target_link_libraries(blocksim_fuzz_folder PUBLIC blocksim_util)
  # One target per format: tests/fuzz/NAME.cpp, linked with the library of its loader.
  foreach(target_lib diagram_fuzzer:blocksim_scheduler tune_spec_fuzzer:blocksim_tuning
          study_fuzzer:blocksim_tuning robot_file_fuzzer:blocksim_robot csv_fuzzer:blocksim_analysis
          params_fuzzer:blocksim_scheduler checkpoint_fuzzer:blocksim_tuning)
    string(REPLACE ":" ";" pair ${target_lib})
    list(GET pair 0 name)
    list(GET pair 1 lib)
    add_executable(${name} tests/fuzz/${name}.cpp)
    target_compile_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined)
    target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_libraries(${name} PRIVATE blocksim_fuzz_folder ${lib})
  endforeach()
endif()
