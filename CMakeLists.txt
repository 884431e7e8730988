cmake_minimum_required(VERSION 3.25)
project(triaxcal VERSION 0.1.0 LANGUAGES CXX)

# Engine version: part of every run's identity (docs/design.md section 7), so a
# change that can alter a result must bump it.
set(TRIAXCAL_ENGINE_VERSION "0.2.4")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# -march=native lets the contact loop use the host's vector units. Results
# stay IEEE (no -ffast-math), so a run is reproducible on a given machine.
option(TRIAXCAL_NATIVE "Tune for the build machine's CPU" ON)
add_compile_options(-Wall -Wextra -Wpedantic)
if(TRIAXCAL_NATIVE AND CMAKE_BUILD_TYPE STREQUAL "Release")
  add_compile_options(-march=native)
endif()
# Keep floating-point contraction off so results do not depend on whether
# the compiler fused a multiply-add somewhere (determinism across builds).
add_compile_options(-ffp-contract=off)
# Neither flag changes a computed value: errno is never read after sqrt,
# and no floating-point trap is ever enabled. Both let the contact loop
# vectorise (a sqrt that may set errno, or a division the compiler must not
# speculate, would keep it scalar).
add_compile_options(-fno-math-errno -fno-trapping-math)

find_package(Threads REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(TOMLPP REQUIRED IMPORTED_TARGET tomlplusplus)

add_subdirectory(engine)
add_subdirectory(study)
add_subdirectory(results_db)
add_subdirectory(reports)
add_subdirectory(cli)

option(TRIAXCAL_BUILD_TESTS "Build the Catch2 test suite" ON)
if(TRIAXCAL_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

add_subdirectory(bench)
