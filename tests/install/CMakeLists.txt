# cmake --install into a temporary prefix, then the installed program run
# from a folder outside the tree (README.md "Install"; issue 11 section 4)
add_test(NAME install.run_from_prefix
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${CMAKE_COMMAND}
                 ${PROJECT_BINARY_DIR})
set_tests_properties(install.run_from_prefix PROPERTIES LABELS install TIMEOUT 60)
