# The package guard (scripts/check-packages.sh) tested on this build: it must fail when a
# package the build uses is left out of scripts/packages-*.txt.
add_test(NAME package_guard_catches_a_missing_package
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/GuardSelfTest.sh" "${PROJECT_SOURCE_DIR}"
                 "${PROJECT_BINARY_DIR}")
set_tests_properties(package_guard_catches_a_missing_package PROPERTIES TIMEOUT 300
                     LABELS packaging)
