# The Python API's extension module `_mtc` (pybind11), built against the interpreter CMake
# found (scripts/python-env.sh makes it the project's virtual environment). It links the
# environment layers only: no libtorch.
pybind11_add_module(_mtc MODULE src/module.cpp src/vec_core.cpp)
target_link_libraries(_mtc PRIVATE mtc_env mtc_options)
target_include_directories(_mtc PRIVATE ${PROJECT_SOURCE_DIR})
# Static libraries linked into a shared module must be position independent.
set_target_properties(mtc_env mtc_scenarios mtc_render mtc_io mtc_sim
                      PROPERTIES POSITION_INDEPENDENT_CODE ON)
# build/<preset>/python/_mtc*.so: python/ (the package) and this folder on sys.path.
set_target_properties(_mtc PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})

if(MTC_BUILD_TESTS)
  # The pytest suite (python/tests), through the same interpreter, on this build's module.
  add_test(NAME python
           COMMAND ${CMAKE_COMMAND} -E env
                   "PYTHONPATH=${CMAKE_CURRENT_SOURCE_DIR}:${CMAKE_CURRENT_BINARY_DIR}"
                   "MTC_CLI=$<TARGET_FILE:mtc>" "MTC_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
                   ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider
                   ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(python PROPERTIES LABELS python TIMEOUT 900)
endif()
