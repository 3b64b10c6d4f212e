# Deployment files (docker/, deploy/) checked offline against the real
# binary's flags. A missing docker-compose or kubectl fails them with a
# message naming the tool: CI machines have both, and a skip there would let
# a broken compose file or kustomization through unnoticed.
foreach(check compose manifests dockerfile sweep_job)
  add_test(NAME deploy_${check}_test
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/${check}_test.py
      --source=${CMAKE_SOURCE_DIR} --ponder=$<TARGET_FILE:ponder>
      --build=${CMAKE_BINARY_DIR})
  set_tests_properties(deploy_${check}_test PROPERTIES LABELS deploy)
endforeach()
