add_executable(triaxcal_bench_throughput throughput.cpp)
target_link_libraries(triaxcal_bench_throughput PRIVATE triaxcal_engine CLI11::CLI11 fmt::fmt)
