# The Python module: build/python/blocksim/ holds the package (python/blocksim/*.py, *.pyi, copied at every
# build) and the extension _blocksim (python/src/, a thin binding over the libraries), so that
# `PYTHONPATH=build/python /usr/bin/python3 -c "import blocksim"` works from the build tree.
set(BLOCKSIM_PY_DIR ${CMAKE_BINARY_DIR}/python/blocksim)

file(GLOB py_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
# NO_EXTRAS: no link-time optimisation (the libraries are not LTO objects, and it took a minute and a half to
# link the binding alone) and no strip.
pybind11_add_module(_blocksim NO_EXTRAS ${py_srcs})
target_link_libraries(_blocksim PRIVATE blocksim_tuning)
# Where a bare robot name (puma560) is looked up after the working directory's folders: the source tree's
# robot files, and those installed beside the package (cmake --install).
target_compile_definitions(_blocksim PRIVATE BLOCKSIM_SOURCE_ROBOTS="${CMAKE_SOURCE_DIR}/diagrams/robots")
set_target_properties(_blocksim PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${BLOCKSIM_PY_DIR} BLOCKSIM_SHARED_DEPS ON)

file(GLOB py_package CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/blocksim/*.py
     ${CMAKE_CURRENT_SOURCE_DIR}/blocksim/*.pyi ${CMAKE_CURRENT_SOURCE_DIR}/blocksim/py.typed)
set(py_copied)
foreach(f ${py_package})
  get_filename_component(fname ${f} NAME)
  add_custom_command(OUTPUT ${BLOCKSIM_PY_DIR}/${fname}
                     COMMAND ${CMAKE_COMMAND} -E copy_if_different ${f} ${BLOCKSIM_PY_DIR}/${fname}
                     DEPENDS ${f})
  list(APPEND py_copied ${BLOCKSIM_PY_DIR}/${fname})
endforeach()
add_custom_target(blocksim_python ALL DEPENDS ${py_copied} _blocksim)

# cmake --install build --component python --prefix P: the package into P/lib/python3.X/site-packages, the
# folder Python reads for the user's ~/.local and for a virtual environment, with the shipped robot files
# beside it.
execute_process(COMMAND ${Python_EXECUTABLE} -c
                "import sys; print('lib/python%d.%d/site-packages' % sys.version_info[:2])"
                OUTPUT_VARIABLE BLOCKSIM_PY_SITE OUTPUT_STRIP_TRAILING_WHITESPACE)
set(BLOCKSIM_PYTHON_INSTALL_DIR ${BLOCKSIM_PY_SITE} CACHE STRING "Where cmake --install puts the package, below the prefix")
install(TARGETS _blocksim LIBRARY DESTINATION ${BLOCKSIM_PYTHON_INSTALL_DIR}/blocksim COMPONENT python)
install(FILES ${py_package} DESTINATION ${BLOCKSIM_PYTHON_INSTALL_DIR}/blocksim COMPONENT python)
install(DIRECTORY ${CMAKE_SOURCE_DIR}/diagrams/robots/ DESTINATION ${BLOCKSIM_PYTHON_INSTALL_DIR}/blocksim/robots
        COMPONENT python FILES_MATCHING PATTERN "*.yaml")

if(BLOCKSIM_TESTS)
  # The pytest suite (python/tests/), with Debian's interpreter; it runs build/bin/blocksim for the CLI's
  # side of each comparison.
  add_test(NAME python_tests
           COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests
           WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  set_tests_properties(python_tests PROPERTIES ENVIRONMENT
    "PYTHONPATH=${CMAKE_BINARY_DIR}/python;BLOCKSIM_BINARY=$<TARGET_FILE:blocksim>;PYTHONDONTWRITEBYTECODE=1"
    TIMEOUT 600)
endif()
