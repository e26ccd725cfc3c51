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
        REHAB_SHARED_DATA_DIR="${REHAB_SHARED_DATA_DIR}")
    rehab_set_target_options(${name})
    add_test(NAME bench.${name} COMMAND ${name} --benchmark_min_time=0.01)
    set_tests_properties(bench.${name} PROPERTIES TIMEOUT 300)
endfunction()

# One benchmark executable per area; add yours below (one block each).

# Orientation fusion: one filter update, nine- and six-axis (docs/performance.md).
rehab_add_benchmark(rehab_fusion_bench
    SOURCES fusion_bench.cpp
    LIBS Rehab::Motion Rehab::MotionIo)
set_target_properties(rehab_fusion_bench PROPERTIES AUTOMOC OFF AUTOUIC OFF AUTORCC OFF)

# Acquisition: notification -> pose latency, and the simulated suit's soak (docs/performance.md).
rehab_add_benchmark(rehab_acquisition_bench
    SOURCES acquisition_bench.cpp
    LIBS Rehab::Acquisition Rehab::Session)

# Storage: recording writer CPU and database growth, patient trend, session comparison
# (docs/performance.md, "Storage").
rehab_add_benchmark(rehab_storage_bench
    SOURCES storage_bench.cpp
    LIBS Rehab::Storage Qt6::Core)

# The 3D view's frame rate with the 15-node simulated suit moving through the live pipeline: a
# program (Qt 3D needs a window and an X server), run under xvfb-run; ctest runs it for 1 s as a
# smoke test (docs/performance.md, "3D view").
if(REHAB_BUILD_UI)
    add_executable(rehab_skeleton_view_fps skeleton_view_fps.cpp)
    target_link_libraries(rehab_skeleton_view_fps PRIVATE Rehab::Ui Qt6::Widgets Qt6::3DRender)
    rehab_set_target_options(rehab_skeleton_view_fps)
    add_test(NAME bench.rehab_skeleton_view_fps
        COMMAND xvfb-run -a -s "-screen 0 1280x800x24" $<TARGET_FILE:rehab_skeleton_view_fps>
                --seconds 1)
    set_tests_properties(bench.rehab_skeleton_view_fps PROPERTIES
        ENVIRONMENT "QT_QPA_PLATFORM=offscreen;QT3D_RENDERER=opengl" TIMEOUT 300)
endif()

# Reports: the PDF of a 30-minute session and of a comparison of two (docs/performance.md,
# "Reports"; target under 5 s).
rehab_add_benchmark(rehab_report_bench
    SOURCES report_bench.cpp
    LIBS Rehab::Session Rehab::Reporting Qt6::Gui)
target_include_directories(rehab_report_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)

# Reprocessing a finished 10-minute, 15-node recording: the estimator's offline mode and the whole
# stored-result path of Stop and import (docs/performance.md, "Reprocessing"; target under 10 s).
rehab_add_benchmark(rehab_estimator_bench
    SOURCES estimator_bench.cpp
    LIBS Rehab::Session Qt6::Core)
