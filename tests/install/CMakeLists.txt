# cmake --install into a scratch prefix: the binary runs from there and the installed
# scenarios, campaigns, plot scripts and manual are where README says.
add_test(NAME Install COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_install.sh ${PROJECT_BINARY_DIR})
