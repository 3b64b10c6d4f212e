# `ponder serve`: what it serves and refuses, its data (serve_test), and
# the page in a real browser, headless Chromium, on a finished sweep and a
# live run (browser_test.py, label browser).
ponder_test(serve_test serve_test.cc
  LIBS ponder_serve ponder_rundir ponder_sweepdir)
