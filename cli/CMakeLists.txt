file(GLOB CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(triaxcal ${CLI_SOURCES})
target_link_libraries(triaxcal PRIVATE triaxcal_engine triaxcal_study triaxcal_results_db triaxcal_reports CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json)
