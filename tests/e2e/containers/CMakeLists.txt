# The container tests (label containers): the image built from
# docker/Dockerfile and the compose cluster of docker/docker-compose.yml on
# a real Docker engine, every container on the host's network. Not in the
# native stage (`ctest -LE containers`); `scripts/test.sh containers` starts
# the engine (../shared/tools/container-engine) and runs them. Each skips
# (77), saying why, without root or an engine.
set(PONDER_TEST_IMAGE ponder:test)

# Builds the image once (about 7 min on 2 cores); the tests below need it.
add_test(NAME container_image_build
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/image_build.sh
    ${CMAKE_SOURCE_DIR} ${PONDER_TEST_IMAGE})
set_tests_properties(container_image_build PROPERTIES
  FIXTURES_SETUP ponder_image SKIP_RETURN_CODE 77 TIMEOUT 1800
  LABELS containers)

# image: uid 10001, no compiler. compose_run: `up` with three actors to the
# budget. compose_stop: `docker stop` of the learner mid-run. compose_kill:
# actors killed mid-run, one brought back by `restart: on-failure`.
foreach(test image compose_run compose_stop compose_kill)
  add_test(NAME container_${test}_test
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/${test}_test.sh
      ${CMAKE_SOURCE_DIR} ${PONDER_TEST_IMAGE})
  set_tests_properties(container_${test}_test PROPERTIES
    FIXTURES_REQUIRED ponder_image SKIP_RETURN_CODE 77 RUN_SERIAL TRUE
    TIMEOUT 300 LABELS containers)
endforeach()
