# Developer tools: built with the programs (REHAB_BUILD_PROGRAMS), never installed by the package.
#   rehab-soak   the reliability soak of docs/reliability.md ("Soak and faults")
add_subdirectory(rehab-soak)
