# SPH-SOIL: SPH solid mechanics with tensile damage for soil desiccation cracking,
# compiled into LAMMPS as a package.
#
# This wrapper builds LAMMPS from source with the package's styles inside lmp and
# liblammps.so (no plugin loading).  -DLAMMPS_SOURCE_DIR=<tree> takes a LAMMPS tree of
# 4Feb2025 or newer; without it tools/fetch-lammps.sh obtains LAMMPS 4Feb2025.

cmake_minimum_required(VERSION 3.16)
project(sph_soil CXX)

set(SPH_SOIL_DIR ${CMAKE_CURRENT_SOURCE_DIR})
set(SPH_SOIL_PACKAGE SPH-SOIL)
set(SPH_SOIL_PKG_DIR ${SPH_SOIL_DIR}/src/${SPH_SOIL_PACKAGE})
set(SPH_SOIL_MIN_LAMMPS_VERSION 20250204)

set(LAMMPS_SOURCE_DIR "" CACHE PATH "LAMMPS source tree (4Feb2025 or newer); fetched when empty")
option(SPH_SOIL_TESTS "Build the package's unit tests and register all tests with CTest" ON)
option(SPH_SOIL_NATIVE "Compile for the build machine's CPU (-march=native)" OFF)
option(SPH_SOIL_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# ---------------------------------------------------------------------------------------
# Locate (or fetch) the LAMMPS source tree and check its version
# ---------------------------------------------------------------------------------------
if(NOT LAMMPS_SOURCE_DIR)
  message(STATUS "LAMMPS_SOURCE_DIR not given: fetching LAMMPS 4Feb2025 with tools/fetch-lammps.sh")
  execute_process(COMMAND bash ${SPH_SOIL_DIR}/tools/fetch-lammps.sh
    OUTPUT_VARIABLE _fetched_tree OUTPUT_STRIP_TRAILING_WHITESPACE
    RESULT_VARIABLE _fetch_status)
  if(NOT _fetch_status EQUAL 0)
    message(FATAL_ERROR "tools/fetch-lammps.sh failed; pass -DLAMMPS_SOURCE_DIR=<LAMMPS tree>")
  endif()
  set(LAMMPS_SOURCE_DIR ${_fetched_tree} CACHE PATH "LAMMPS source tree (4Feb2025 or newer); fetched when empty" FORCE)
endif()
get_filename_component(_lammps_tree ${LAMMPS_SOURCE_DIR} ABSOLUTE)
if(NOT EXISTS ${_lammps_tree}/cmake/CMakeLists.txt AND EXISTS ${_lammps_tree}/../cmake/CMakeLists.txt)
  get_filename_component(_lammps_tree ${_lammps_tree}/.. ABSOLUTE)   # user gave <tree>/src
endif()
if(NOT EXISTS ${_lammps_tree}/cmake/CMakeLists.txt OR NOT EXISTS ${_lammps_tree}/src/version.h)
  message(FATAL_ERROR "LAMMPS_SOURCE_DIR=${LAMMPS_SOURCE_DIR} is not a LAMMPS source tree (no cmake/CMakeLists.txt or src/version.h)")
endif()

file(STRINGS ${_lammps_tree}/src/version.h _version_line REGEX "LAMMPS_VERSION")
string(REGEX MATCH "\"([0-9]+) ([A-Za-z]+) ([0-9]+)\"" _match "${_version_line}")
set(_months Jan Feb Mar Apr May Jun Jul Aug Sep Oct Nov Dec)
list(FIND _months "${CMAKE_MATCH_2}" _month_index)
if(NOT _match OR _month_index LESS 0)
  message(FATAL_ERROR "Cannot read the LAMMPS version from ${_lammps_tree}/src/version.h")
endif()
math(EXPR _lammps_version "${CMAKE_MATCH_3} * 10000 + (${_month_index} + 1) * 100 + ${CMAKE_MATCH_1}")
if(_lammps_version LESS SPH_SOIL_MIN_LAMMPS_VERSION)
  message(FATAL_ERROR "LAMMPS ${CMAKE_MATCH_1} ${CMAKE_MATCH_2} ${CMAKE_MATCH_3} is too old: "
    "${SPH_SOIL_PACKAGE} needs 4 Feb 2025 or newer")
endif()
message(STATUS "Building ${SPH_SOIL_PACKAGE} into LAMMPS ${_lammps_version} from ${_lammps_tree}")

# The tree is reached through a link inside the build folder so that every path the
# compiler sees lies under the clone: with CCACHE_BASEDIR at the clone, a fresh clone
# anywhere on the machine hits the cache for all of LAMMPS.
set(SPH_SOIL_LAMMPS_LINK ${CMAKE_BINARY_DIR}/lammps-source)
file(CREATE_LINK ${_lammps_tree} ${SPH_SOIL_LAMMPS_LINK} SYMBOLIC)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CMAKE_COMMAND} -E env CCACHE_BASEDIR=${SPH_SOIL_DIR}
    CCACHE_NOHASHDIR=1 ${CCACHE_PROGRAM})
endif()
if(SPH_SOIL_NATIVE)
  add_compile_options(-march=native)
endif()
if(SPH_SOIL_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# ---------------------------------------------------------------------------------------
# LAMMPS configuration: MPI, OpenMP, shared library, images, and the peer packages
# ---------------------------------------------------------------------------------------
set(BUILD_SHARED_LIBS ON CACHE BOOL "Build LAMMPS as a shared library (Python module)")
set(BUILD_MPI ON CACHE BOOL "Build with MPI")
set(BUILD_OMP ON CACHE BOOL "Build with OpenMP")
set(WITH_PNG ON CACHE BOOL "PNG images for dump image")
set(WITH_JPEG ON CACHE BOOL "JPEG images for dump image")
set(DOWNLOAD_EIGEN3 OFF CACHE BOOL "Use the system's Eigen (libeigen3-dev)")
set(DOWNLOAD_POTENTIALS OFF CACHE BOOL "No network access for potential files")
foreach(_pkg SPH MACHDYN OPENMP)
  set(PKG_${_pkg} ON CACHE BOOL "Build the ${_pkg} package")
endforeach()

add_subdirectory(${SPH_SOIL_LAMMPS_LINK}/cmake lammps)

# ---------------------------------------------------------------------------------------
# The SPH-SOIL package compiled into the lammps target
# ---------------------------------------------------------------------------------------
file(GLOB SPH_SOIL_SOURCES CONFIGURE_DEPENDS ${SPH_SOIL_PKG_DIR}/[^.]*.cpp)
file(GLOB SPH_SOIL_OMP_SOURCES CONFIGURE_DEPENDS ${SPH_SOIL_PKG_DIR}/OPENMP/[^.]*.cpp)
target_sources(lammps PRIVATE ${SPH_SOIL_SOURCES})
target_include_directories(lammps PRIVATE ${SPH_SOIL_PKG_DIR} ${SPH_SOIL_DIR}/src)
RegisterStyles(${SPH_SOIL_PKG_DIR})
RegisterPackages(${SPH_SOIL_PKG_DIR})
if(PKG_OPENMP AND SPH_SOIL_OMP_SOURCES)
  # The /omp variants live in a folder of their own so that they are registered only
  # when LAMMPS's OPENMP package is built.
  target_sources(lammps PRIVATE ${SPH_SOIL_OMP_SOURCES})
  target_include_directories(lammps PRIVATE ${SPH_SOIL_PKG_DIR}/OPENMP)
  RegisterStyles(${SPH_SOIL_PKG_DIR}/OPENMP)
endif()
# The force pass takes square roots in SIMD lanes.  C's errno for sqrt of a negative number
# would put a branch and a library call in each lane and keep the loop scalar; the package
# reads no errno.  Only the package's own sources get the flag.
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang" AND NOT CMAKE_VERSION VERSION_LESS 3.18)
  set_source_files_properties(${SPH_SOIL_SOURCES} ${SPH_SOIL_OMP_SOURCES} TARGET_DIRECTORY lammps
    PROPERTIES COMPILE_OPTIONS -fno-math-errno)
endif()

set(_style_dir ${CMAKE_BINARY_DIR}/lammps/styles)
GenerateStyleHeaders(${_style_dir})
GeneratePackagesHeaders(${_style_dir})

# List the package among the installed ones (lmp -h, info config, lammps.installed_packages)
file(READ ${_style_dir}/lmpinstalledpkgs.h _installed)
if(NOT _installed MATCHES "\"${SPH_SOIL_PACKAGE}\"")
  string(REPLACE "  NULL\n" "  \"${SPH_SOIL_PACKAGE}\",\n  NULL\n" _installed "${_installed}")
  file(WRITE ${_style_dir}/lmpinstalledpkgs.h "${_installed}")
endif()

# ---------------------------------------------------------------------------------------
# LAMMPS's Python module, usable straight from the build folder:
#   PYTHONPATH=<build>/python python3 -c "import lammps; lammps.lammps()"
# ---------------------------------------------------------------------------------------
set(SPH_SOIL_PYTHON_DIR ${CMAKE_BINARY_DIR}/python)
add_custom_target(sph_soil_python ALL
  COMMAND ${CMAKE_COMMAND} -E copy_directory ${SPH_SOIL_LAMMPS_LINK}/python/lammps ${SPH_SOIL_PYTHON_DIR}/lammps
  COMMAND ${CMAKE_COMMAND} -E create_symlink $<TARGET_LINKER_FILE:lammps> ${SPH_SOIL_PYTHON_DIR}/lammps/$<TARGET_LINKER_FILE_NAME:lammps>
  DEPENDS lammps
  COMMENT "Setting up LAMMPS's Python module in ${SPH_SOIL_PYTHON_DIR}")

# ---------------------------------------------------------------------------------------
# Tests
# ---------------------------------------------------------------------------------------
if(SPH_SOIL_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
