# rehab_session: the live pipeline on a worker thread (source -> fusion -> skeleton -> angles) and the
# session controller that ties sources, pipeline and storage together. QtCore only.
add_library(rehab_session STATIC
    include/rehab/session/pipeline_output.h
    include/rehab/session/pipeline.h
    include/rehab/session/session_controller.h
    include/rehab/session/stored_replay.h
    src/pipeline_output.cpp
    src/pipeline.cpp
    src/session_controller.cpp
    src/stored_replay.cpp
)
add_library(Rehab::Session ALIAS rehab_session)
target_include_directories(rehab_session PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(rehab_session
    PUBLIC Rehab::Motion Rehab::Acquisition Rehab::Storage Rehab::Reporting Qt6::Core)
rehab_set_target_options(rehab_session)
