# Benchmarks (Google Benchmark). Their figures go to docs/performance.md, never into assertions.
# ctest runs each once, briefly, as a smoke test ("bench.<name>") so that a benchmark that no longer
# builds or crashes is noticed; the figures themselves come from running the executables by hand, as
# docs/performance.md says.
find_package(benchmark REQUIRED)

# rehab_add_benchmark(<name> SOURCES ... LIBS ...)
function(rehab_add_benchmark name)
    cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
    add_executable(${name} ${ARG_SOURCES})
    target_link_libraries(${name} PRIVATE ${ARG_LIBS} benchmark::benchmark)
    target_compile_definitions(${name} PRIVATE
        REHAB_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data"
        REHAB_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/datasets")
    rehab_set_target_options(${name})
    add_test(NAME bench.${name} COMMAND ${name} --benchmark_min_time=0.01)
    set_tests_properties(bench.${name} PROPERTIES TIMEOUT 300)
endfunction()

# One benchmark executable per area; add yours below (one block each).
