# Unit tests of the physics core (GoogleTest) and integration tests driving lmp and the
# Python module (pytest), all registered with CTest.

find_package(GTest REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
include(GoogleTest)

file(GLOB SPH_SOIL_UNIT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/test_*.cpp)
# the physics core uses LAMMPS's math helpers: header-only ones (math_const.h,
# math_special.h) and the Jacobi eigen-decomposition of math_eigen.cpp
add_executable(sph_soil_unit_tests ${SPH_SOIL_UNIT_TESTS} ${LAMMPS_SOURCE_DIR}/src/math_eigen.cpp)
target_include_directories(sph_soil_unit_tests PRIVATE ${SPH_SOIL_PKG_DIR} ${LAMMPS_SOURCE_DIR}/src
  ${CMAKE_CURRENT_SOURCE_DIR}/unit)
target_link_libraries(sph_soil_unit_tests PRIVATE GTest::gtest_main Eigen3::Eigen)
target_compile_options(sph_soil_unit_tests PRIVATE -Wall -Wextra)
gtest_discover_tests(sph_soil_unit_tests TEST_PREFIX "unit.")

# Integration tests: pytest files driving lmp (subprocess, mpirun) and the lammps module,
# run with Debian's interpreter, which has NumPy, SciPy and pytest.
set(SPH_SOIL_PYTHON /usr/bin/python3 CACHE FILEPATH "Python interpreter with numpy, scipy, pytest")
file(GLOB SPH_SOIL_INTEGRATION_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/integration/test_*.py)
foreach(test_file ${SPH_SOIL_INTEGRATION_TESTS})
  get_filename_component(test_name ${test_file} NAME_WE)
  add_test(NAME integration.${test_name}
    COMMAND ${SPH_SOIL_PYTHON} -m pytest -q -p no:cacheprovider -rs ${test_file}
    WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
  set_tests_properties(integration.${test_name} PROPERTIES
    ENVIRONMENT "SPH_SOIL_LMP=$<TARGET_FILE:lmp>;PYTHONPATH=${SPH_SOIL_PYTHON_DIR}:${SPH_SOIL_DIR}/tools;LAMMPS_POTENTIALS=${SPH_SOIL_DIR}/potentials;OMP_NUM_THREADS=1"
    TIMEOUT 1800)
endforeach()

# LAMMPS's coding conventions: the package's C++ sources as LAMMPS's clang-format
# configuration writes them (tools/format.sh formats them)
add_test(NAME conventions.format COMMAND bash ${SPH_SOIL_DIR}/tools/format.sh --check)

# LAMMPS's own YAML-driven test harness for pair styles (unittest/force-styles of the LAMMPS
# tree), built here against Debian's libyaml and GoogleTest, with the package's YAML tests
# and input files in tests/harness.
set(SPH_SOIL_HARNESS_SOURCES ${SPH_SOIL_LAMMPS_LINK}/unittest/force-styles)
find_package(PkgConfig REQUIRED)
pkg_check_modules(YAML REQUIRED IMPORTED_TARGET yaml-0.1)
find_package(GTest REQUIRED)
add_library(sph_soil_style_tests STATIC
  ${SPH_SOIL_HARNESS_SOURCES}/yaml_writer.cpp ${SPH_SOIL_HARNESS_SOURCES}/error_stats.cpp
  ${SPH_SOIL_HARNESS_SOURCES}/test_config_reader.cpp ${SPH_SOIL_HARNESS_SOURCES}/test_main.cpp)
target_compile_definitions(sph_soil_style_tests PRIVATE
  TEST_INPUT_FOLDER=${CMAKE_CURRENT_SOURCE_DIR}/harness)
target_include_directories(sph_soil_style_tests PUBLIC ${SPH_SOIL_HARNESS_SOURCES}
  ${SPH_SOIL_LAMMPS_LINK}/src ${CMAKE_BINARY_DIR}/lammps/styles)
target_link_libraries(sph_soil_style_tests PUBLIC GTest::gmock PkgConfig::YAML lammps)
add_executable(test_pair_style ${SPH_SOIL_HARNESS_SOURCES}/test_pair_style.cpp)
target_link_libraries(test_pair_style PRIVATE sph_soil_style_tests)

# tests of the styles' C++ interfaces, on a LAMMPS instance of their own
add_executable(sph_soil_api_tests ${CMAKE_CURRENT_SOURCE_DIR}/api/test_first_pass.cpp)
target_include_directories(sph_soil_api_tests PRIVATE ${SPH_SOIL_LAMMPS_LINK}/src
  ${SPH_SOIL_PKG_DIR} ${CMAKE_BINARY_DIR}/lammps/styles)
target_link_libraries(sph_soil_api_tests PRIVATE GTest::gtest lammps)
# listed when ctest runs, not after the build: the binary starts MPI, and a sanitizer build
# would report Open MPI's start-up allocations as leaks at the end of a listing run
gtest_discover_tests(sph_soil_api_tests TEST_PREFIX "api." DISCOVERY_MODE PRE_TEST
  PROPERTIES ENVIRONMENT "OMP_NUM_THREADS=1")

file(GLOB SPH_SOIL_PAIR_YAML CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/harness/pair-*.yaml)
foreach(yaml ${SPH_SOIL_PAIR_YAML})
  get_filename_component(name ${yaml} NAME_WE)
  add_test(NAME harness.${name} COMMAND test_pair_style ${yaml}
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(harness.${name} PROPERTIES
    ENVIRONMENT "LAMMPS_POTENTIALS=${SPH_SOIL_DIR}/potentials;OMP_PROC_BIND=false;OMP_NUM_THREADS=2"
    TIMEOUT 600)
endforeach()
