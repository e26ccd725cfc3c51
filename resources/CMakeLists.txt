# rehab_resources: icons and other files compiled into the programs as Qt resources.
qt_add_library(rehab_resources STATIC)
qt_add_resources(rehab_resources "rehab_resources"
    PREFIX "/rehab"
    FILES
        icons/rehabmotion.svg
)
