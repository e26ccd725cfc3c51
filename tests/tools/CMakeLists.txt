# The developer tools of tools/, run as a developer would.

# The short soak (docs/reliability.md): 3 minutes of session time of the simulated suit with radio
# faults through the pipeline and the recording writer into a temporary database; rehab-soak
# checks order, gaps, memory and accuracy against the truth and exits 1 when a check fails. All
# the faults are on, the two nodes' dropouts and reconnections included. --speed 10 paces the suit
# so that the memory check measures the pipeline, not a writer starved by parallel tests.
add_test(NAME tools.soak_short COMMAND rehab-soak --minutes 3 --speed 10)
set_tests_properties(tools.soak_short PROPERTIES TIMEOUT 900 PASS_REGULAR_EXPRESSION "Soak passed")
# Issue 18, item 6: a node outside the session's setup is ignored, counted and said, never stored.
# Paced like the short soak: unpaced, the writer's 500 ms commits fall behind a suit running 80
# times real time, and its queue grew the resident set past the memory check's 16 MiB under
# parallel tests (30 -> 49 MiB once, 22 Dec 2026), which measured the machine, not the soak.
add_test(NAME tools.soak_stray_node COMMAND rehab-soak --minutes 1.5 --speed 10 --stray-node 4711)
set_tests_properties(tools.soak_stray_node PROPERTIES TIMEOUT 900 PASS_REGULAR_EXPRESSION
    "unknown node 4711 ignored \\([1-9][0-9]* samples\\).*PASS  samples of a node outside the setup are ignored: node 4711: [1-9][0-9]* samples ignored, 0 stored.*Soak passed")
# A usage error names the option and its range and exits 2 before anything runs.
add_test(NAME tools.soak_usage_error COMMAND rehab-soak --minutes 0.1)
set_tests_properties(tools.soak_usage_error PROPERTIES WILL_FAIL TRUE)
add_test(NAME tools.soak_usage_error_message COMMAND rehab-soak --minutes 0.1)
set_tests_properties(tools.soak_usage_error_message PROPERTIES PASS_REGULAR_EXPRESSION
    "^rehab-soak: --minutes must be a number from 0.5 to 1440, not '0.1'\n$")
