# rehab_session: the live pipeline on a worker thread (source -> fusion -> skeleton -> angles) and the
# session controller that ties sources, pipeline and storage together. QtCore only.
add_library(rehab_session STATIC
    include/rehab/session/acquisition_thread.h
    include/rehab/session/app_settings.h
    include/rehab/session/calibration_store.h
    include/rehab/session/clinician_identity.h
    include/rehab/session/comparison_queries.h
    include/rehab/session/database_connection.h
    include/rehab/session/live_posture_calibration.h
    include/rehab/session/node_setup.h
    include/rehab/session/pipeline_output.h
    include/rehab/session/patient_service.h
    include/rehab/session/pipeline.h
    include/rehab/session/sample_queue.h
    include/rehab/session/session_controller.h
    include/rehab/session/session_playback.h
    include/rehab/session/source_types.h
    include/rehab/session/simulated_patient.h
    include/rehab/session/source_factory.h
    include/rehab/session/stored_replay.h
    include/rehab/session/stored_result.h
    include/rehab/session/protocol_run.h
    include/rehab/session/records.h
    include/rehab/session/recording_service.h
    include/rehab/session/user_message.h
    src/acquisition_thread.cpp
    src/app_settings.cpp
    src/calibration_store.cpp
    src/clinician_identity.cpp
    src/comparison_queries.cpp
    src/database_connection.cpp
    src/live_posture_calibration.cpp
    src/node_setup.cpp
    src/pipeline_output.cpp
    src/patient_service.cpp
    src/pipeline.cpp
    src/sample_queue.cpp
    src/session_controller.cpp
    src/session_playback.cpp
    src/simulated_patient.cpp
    src/source_factory.cpp
    src/stored_replay.cpp
    src/stored_result.cpp
    src/protocol_run.cpp
    src/recording_service.cpp
    src/user_message.cpp
)
add_library(Rehab::Session ALIAS rehab_session)
# Exports of stored sessions to files and the import of raw recordings.
target_sources(rehab_session PRIVATE
    include/rehab/session/session_export.h
    include/rehab/session/session_import.h
    src/session_export.cpp
    src/session_import.cpp
)
# The data of a PDF report, read from the database for rehab_reporting's renderer.
target_sources(rehab_session PRIVATE
    include/rehab/session/report_data.h
    src/report_data.cpp
)
target_include_directories(rehab_session PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(rehab_session
    PUBLIC Rehab::Motion Rehab::MotionIo Rehab::Acquisition Rehab::Storage Rehab::Reporting Qt6::Core)
rehab_set_target_options(rehab_session)
