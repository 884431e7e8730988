# The DEM engine: a library that knows nothing of studies or databases.
configure_file(version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/engine/version.hpp @ONLY)

file(GLOB_RECURSE ENGINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(triaxcal_engine STATIC ${ENGINE_SOURCES})
target_include_directories(triaxcal_engine PUBLIC ${PROJECT_SOURCE_DIR}
                                                  ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(triaxcal_engine PUBLIC OpenMP::OpenMP_CXX fmt::fmt)
