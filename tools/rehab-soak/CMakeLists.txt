# rehab-soak: a developer's reliability run, not a clinical command (so not in rehabmotion-cli):
# a long, accelerated session of the simulated suit with radio faults through the live pipeline and
# the recording writer, then checks of what was stored (docs/reliability.md). Not installed.
add_executable(rehab-soak
    main.cpp
    soak.h
    soak_options.cpp
    soak_run.cpp
    soak_checks.cpp
    soak_truth.cpp
)
target_link_libraries(rehab-soak PRIVATE Rehab::Session Rehab::Acquisition Rehab::Storage
    Rehab::Motion Rehab::MotionSim Qt6::Core)
rehab_set_target_options(rehab-soak)
