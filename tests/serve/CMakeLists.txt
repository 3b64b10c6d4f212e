# `ponder serve`: what it serves and refuses, its data (serve_test), and
# the page in a real browser, headless Chromium, on a finished sweep and a
# live run (browser_test.py, label browser).
ponder_test(serve_test serve_test.cc
  LIBS ponder_serve ponder_rundir ponder_sweepdir)
add_test(NAME browser_test
  COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/browser_test.py
    --ponder=$<TARGET_FILE:ponder>
    --check=${CMAKE_CURRENT_SOURCE_DIR}/page_check.mjs
    --shots=${CMAKE_CURRENT_BINARY_DIR}/screenshots)
set_tests_properties(browser_test PROPERTIES
  SKIP_RETURN_CODE 77 TIMEOUT 300 LABELS "serve;browser")
ponder_test(serve_cli_test serve_cli_test.cc
  LIBS ponder_experiment ponder_common ponder_testing_ponder_process
  RUNS_PONDER)
