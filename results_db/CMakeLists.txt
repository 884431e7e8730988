# The results database: every study, run, curve and response in SQLite.
# A storage layer: it knows nothing of the engine or the study layer.
find_package(SQLiteCpp REQUIRED)

file(GLOB RESULTS_DB_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(triaxcal_results_db STATIC ${RESULTS_DB_SOURCES})
target_include_directories(triaxcal_results_db PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(triaxcal_results_db PRIVATE SQLiteCpp SQLite::SQLite3 nlohmann_json::nlohmann_json fmt::fmt)
