# The layer order of docs/architecture.md, checked against every include of
# the tree, and the checker itself checked on trees it is given.
add_test(NAME architecture_include_order
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_includes.py
    --source=${CMAKE_SOURCE_DIR} --build=${CMAKE_BINARY_DIR})
add_test(NAME architecture_checker_test
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_includes_test.py)
set_tests_properties(architecture_include_order architecture_checker_test
  PROPERTIES LABELS architecture)
