cmake_minimum_required(VERSION 3.25)
project(fvpm VERSION 0.2.0 LANGUAGES CXX)

# Reference builds: no fast-math, no native tuning, no FMA contraction (bit-reproducible results).
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
# Functions at 64 and loops at 32 bytes: without it the step's speed moves by up to 14% with where
# the linker happens to place the hot loops (reference/cost.md 9.1); it changes no arithmetic.
set(CMAKE_CXX_FLAGS_RELEASE "-O2 -falign-functions=64 -falign-loops=32 -DNDEBUG")
add_compile_options(-Wall -Wextra -Wpedantic -ffp-contract=off)

# OFF builds and installs only the solver library and `fvpm`: no GSL, Catch2 or Google Benchmark.
option(FVPM_TESTS "Build the verification harness, the unit tests and the benchmarks" ON)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED)
find_package(tomlplusplus 3.3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
if(FVPM_TESTS)
  find_package(GSL 2.7 REQUIRED)
  find_package(Catch2 2.13 REQUIRED)
  find_package(benchmark 1.7 REQUIRED)
endif()
include(GNUInstallDirs)

# --- the solver library: one .cpp per header in solver/src ---
file(GLOB FVPM_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/solver/src/*.cpp)
# The build's identity (run_info: `fvpm info`, summary.json, CSV provenance): the solver's source
# hash and the git revision, both taken at every build by solver/build_id.cmake. Its header changes
# only when they do, so a build after a commit recompiles run_info.cpp alone; the harness reuses a
# finished run only when the source hash matches (harness/run_folder.hpp).
set(FVPM_BUILD_ID_HEADER ${CMAKE_BINARY_DIR}/generated/fvpm_build_id.hpp)
add_custom_target(fvpm_build_id
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DOUT=${FVPM_BUILD_ID_HEADER}
          -P ${CMAKE_SOURCE_DIR}/solver/build_id.cmake
  BYPRODUCTS ${FVPM_BUILD_ID_HEADER}
  COMMENT "Hashing the solver's sources")
add_library(fvpm_core STATIC ${FVPM_CORE_SOURCES})
add_dependencies(fvpm_core fvpm_build_id)
target_include_directories(fvpm_core PUBLIC $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}/solver/include>
                                            $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_include_directories(fvpm_core PRIVATE ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(fvpm_core PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX fmt::fmt
                      tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json)
target_compile_definitions(fvpm_core PRIVATE
  FVPM_CXX_FLAGS="${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_RELEASE} -ffp-contract=off"
  FVPM_BUILD_TYPE="${CMAKE_BUILD_TYPE}"
  FVPM_VERSION="${PROJECT_VERSION}")

# --- the command ---
file(GLOB FVPM_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/solver/app/*.cpp)
add_executable(fvpm ${FVPM_APP_SOURCES})
target_link_libraries(fvpm PRIVATE fvpm_core CLI11::CLI11)

# --- install: the library, its headers and `fvpm`, with a package config, so that another CMake
# project uses `find_package(fvpm)` and links `fvpm::fvpm_core` (verification/install/) ---
include(CMakePackageConfigHelpers)
install(TARGETS fvpm_core EXPORT fvpmTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS fvpm RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${CMAKE_SOURCE_DIR}/solver/include/fvpm DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
set(FVPM_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/fvpm)
install(EXPORT fvpmTargets NAMESPACE fvpm:: DESTINATION ${FVPM_CMAKE_DIR})
configure_package_config_file(${CMAKE_SOURCE_DIR}/solver/fvpmConfig.cmake.in
  ${CMAKE_BINARY_DIR}/fvpmConfig.cmake INSTALL_DESTINATION ${FVPM_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_BINARY_DIR}/fvpmConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/fvpmConfig.cmake ${CMAKE_BINARY_DIR}/fvpmConfigVersion.cmake
        DESTINATION ${FVPM_CMAKE_DIR})

if(NOT FVPM_TESTS)
  return()
endif()

# --- verification harness (fits, reference computations, gates) and cases ---
# The harness minus its main is a library, so unit tests can check its fits too; the cases
# self-register through static objects and therefore live in the executable itself.
file(GLOB FVPM_HARNESS_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/verification/harness/*.cpp)
list(FILTER FVPM_HARNESS_SOURCES EXCLUDE REGEX ".*/main\\.cpp$")
add_library(fvpm_harness STATIC ${FVPM_HARNESS_SOURCES})
target_include_directories(fvpm_harness PUBLIC ${CMAKE_SOURCE_DIR}/verification)
target_link_libraries(fvpm_harness PUBLIC fvpm_core GSL::gsl)
target_compile_definitions(fvpm_harness PRIVATE FVPM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
file(GLOB FVPM_CASE_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/verification/cases/*/*.cpp ${CMAKE_SOURCE_DIR}/studies/*/*.cpp)
add_executable(fvpm_verify ${CMAKE_SOURCE_DIR}/verification/harness/main.cpp ${FVPM_CASE_SOURCES})
target_link_libraries(fvpm_verify PRIVATE fvpm_harness CLI11::CLI11)
# Cases that run the solver as separate processes (vella_impact) call the `fvpm` built here.
target_compile_definitions(fvpm_verify PRIVATE FVPM_SOURCE_DIR="${CMAKE_SOURCE_DIR}" FVPM_EXE="$<TARGET_FILE:fvpm>")
add_dependencies(fvpm_verify fvpm)

# --- unit tests ---
file(GLOB FVPM_UNIT_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/verification/unit/*.cpp)
add_executable(fvpm_unit ${FVPM_UNIT_SOURCES})
target_link_libraries(fvpm_unit PRIVATE fvpm_harness Catch2::Catch2)
target_compile_definitions(fvpm_unit PRIVATE FVPM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# --- benchmarks (not part of the tests) ---
file(GLOB FVPM_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/verification/bench/*.cpp)
if(FVPM_BENCH_SOURCES)
  add_executable(fvpm_bench ${FVPM_BENCH_SOURCES})
  target_link_libraries(fvpm_bench PRIVATE fvpm_harness benchmark::benchmark)  # the impact scene
  target_compile_definitions(fvpm_bench PRIVATE FVPM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")  # the case scenes
endif()

enable_testing()
add_test(NAME unit COMMAND fvpm_unit)
add_test(NAME cli COMMAND bash ${CMAKE_SOURCE_DIR}/verification/cli/cli_tests.sh $<TARGET_FILE:fvpm> ${CMAKE_SOURCE_DIR})
# Hostile input and a failing machine (full disk, no memory): documented exit code, one line, the
# output folder as it was (verification/hostile/).
add_test(NAME hostile COMMAND bash ${CMAKE_SOURCE_DIR}/verification/hostile/hostile.sh $<TARGET_FILE:fvpm>
         $<TARGET_FILE:fvpm_verify> ${CMAKE_SOURCE_DIR})
set_tests_properties(hostile PROPERTIES TIMEOUT 600)
add_test(NAME verify_quick COMMAND fvpm_verify --tier quick --out ${CMAKE_BINARY_DIR}/verification-quick)
set_tests_properties(verify_quick PROPERTIES TIMEOUT 1200 FIXTURES_SETUP quick_data)
# The quick tier's report (make-report: gnuplot pages, phases table, report.pdf), so a broken
# report script or template fails `make test`, not only `make verify`.
add_test(NAME report_quick COMMAND bash ${CMAKE_SOURCE_DIR}/reports/make-report
         ${CMAKE_BINARY_DIR}/verification-quick ${CMAKE_BINARY_DIR}/reports-quick)
set_tests_properties(report_quick PROPERTIES TIMEOUT 300 FIXTURES_REQUIRED quick_data)
# The regime tier's bisections, tables, gates and pages on a stand-in solver with a known boundary
# (verification/stand_in/), in minutes: the tier itself takes ~12 h on 2 cores. Once through the
# local executor and once through Slurm, on a single-node cluster the test starts on localhost.
add_test(NAME regime_local COMMAND bash ${CMAKE_SOURCE_DIR}/verification/stand_in/regime_logic.sh
         $<TARGET_FILE:fvpm_verify> ${CMAKE_SOURCE_DIR} local)
add_test(NAME regime_slurm COMMAND bash ${CMAKE_SOURCE_DIR}/verification/stand_in/regime_logic.sh
         $<TARGET_FILE:fvpm_verify> ${CMAKE_SOURCE_DIR} slurm)
set_tests_properties(regime_local regime_slurm PROPERTIES TIMEOUT 600)
# The test cluster listens on fixed ports: never two of it at once.
set_tests_properties(regime_slurm PROPERTIES RESOURCE_LOCK slurm_ports SKIP_RETURN_CODE 77)
# docs/scenes.md is generated from `fvpm keys` (docs/gen-scenes): a key added or changed without
# regenerating the page fails here.
add_test(NAME docs_scenes COMMAND bash ${CMAKE_SOURCE_DIR}/docs/gen-scenes $<TARGET_FILE:fvpm>
         --check ${CMAKE_SOURCE_DIR}/docs/scenes.md)
# Every threshold a figure draws comes from its case's gates.toml (reports/check-thresholds).
add_test(NAME check_thresholds COMMAND perl ${CMAKE_SOURCE_DIR}/reports/check-thresholds ${CMAKE_SOURCE_DIR})
# `cmake --install` into a temporary prefix, then a separate CMake project that finds it with
# find_package(fvpm) and runs the solver library (verification/install/).
add_test(NAME install_downstream COMMAND bash ${CMAKE_SOURCE_DIR}/verification/install/install_test.sh
         ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR})
set_tests_properties(install_downstream PROPERTIES TIMEOUT 600)
# The example scenes users start from (examples/): each checked and run for a few steps.
add_test(NAME examples COMMAND bash ${CMAKE_SOURCE_DIR}/examples/run_examples.sh $<TARGET_FILE:fvpm> ${CMAKE_SOURCE_DIR})
# The snapshots and run.pvd read back with VTK's own reader (verification/vtk/, python3-vtk9).
add_test(NAME vtk_read_back COMMAND bash ${CMAKE_SOURCE_DIR}/verification/vtk/vtk_test.sh $<TARGET_FILE:fvpm> ${CMAKE_SOURCE_DIR})
set_tests_properties(vtk_read_back PROPERTIES TIMEOUT 300)
# summary.json and results.json against their JSON Schemas (docs/schemas/, python3-jsonschema).
add_test(NAME schemas COMMAND bash ${CMAKE_SOURCE_DIR}/verification/schemas/validate.sh
         $<TARGET_FILE:fvpm> ${CMAKE_SOURCE_DIR} $<TARGET_FILE:fvpm_verify>)
set_tests_properties(schemas PROPERTIES SKIP_RETURN_CODE 77)
