# The study layer: spec and design files, their expansion into runs, the
# runner and the analyses. Depends on the engine, never the other way round.
file(GLOB_RECURSE STUDY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(triaxcal_study STATIC ${STUDY_SOURCES})
target_link_libraries(triaxcal_study PUBLIC triaxcal_engine triaxcal_results_db PkgConfig::TOMLPP fmt::fmt Eigen3::Eigen nlohmann_json::nlohmann_json)

# Run and packing keys (run_key.cpp): SHA-1 through OpenSSL's public EVP API.
find_package(OpenSSL REQUIRED)
target_link_libraries(triaxcal_study PRIVATE OpenSSL::Crypto)

# Calibration (issue 6): NLopt 2.7's C++ API (nlopt.hpp).
find_package(NLopt 2.7 REQUIRED)
target_link_libraries(triaxcal_study PUBLIC NLopt::nlopt)

# Runs across machines (mpirun -n K triaxcal run ...): Open MPI's C API.
# The C API only: skip Open MPI's deprecated C++ bindings.
set(MPI_CXX_SKIP_MPICXX ON)
find_package(MPI REQUIRED COMPONENTS CXX)
target_link_libraries(triaxcal_study PUBLIC MPI::MPI_CXX)
