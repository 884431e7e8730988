# Catch2 tests mirroring the source tree: engine/x/y.cpp <-> tests/engine/x/y.test.cpp.
# Checks tagged [slow] stay out of the default suite; run them with
# `ctest -L slow` (or ./triaxcal_tests "[slow]").
find_package(Catch2 2.13 REQUIRED)
include(Catch)

file(GLOB_RECURSE TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.test.cpp)
add_executable(triaxcal_tests main.cpp ${TEST_SOURCES})
target_link_libraries(triaxcal_tests PRIVATE triaxcal_engine triaxcal_study triaxcal_results_db triaxcal_reports Catch2::Catch2)
target_compile_definitions(triaxcal_tests PRIVATE
  TRIAXCAL_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  TRIAXCAL_BINARY_DIR="${PROJECT_BINARY_DIR}")

catch_discover_tests(triaxcal_tests TEST_SPEC "~[slow]" PROPERTIES LABELS default)
catch_discover_tests(triaxcal_tests TEST_SPEC "[slow]" TEST_PREFIX "slow:" PROPERTIES LABELS slow)
