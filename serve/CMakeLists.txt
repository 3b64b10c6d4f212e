# `ponder serve`: the page of a run or sweep directory and its JSON, served
# over HTTP (http/), with the chart library uPlot built in.

# uPlot, pinned: scripts/setup.sh installs this version from npm into
# third_party/npm/ (never committed); its files are checked against these
# checksums and compiled in, so the page works with no network.
set(PONDER_UPLOT_VERSION 1.6.32)
set(PONDER_UPLOT_DIR ${CMAKE_SOURCE_DIR}/third_party/npm/node_modules/uplot
    CACHE PATH "uPlot's npm package (scripts/setup.sh installs it)")
set(PONDER_UPLOT_SCRIPT_SHA256
    19c8d4c6ad88929a79f4ae49d6f7161566dfd0ba3d15cc495e974f787eb78f1f)
set(PONDER_UPLOT_STYLE_SHA256
    df630c6a8d6f8eeaff264b50f73ce5b114f646ffd9a0bb74f049b0a00135fa04)

set(PONDER_PAGE_FILES page/index.html page/page.js page/page.css)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
             ${PONDER_PAGE_FILES})
if(PONDER_SERVE_PAGE)
  set(uplot_script ${PONDER_UPLOT_DIR}/dist/uPlot.iife.min.js)
  set(uplot_style ${PONDER_UPLOT_DIR}/dist/uPlot.min.css)
  foreach(file script style)
    string(TOUPPER ${file} upper)
    if(NOT EXISTS ${uplot_${file}})
      message(FATAL_ERROR "ponder serve's page needs uPlot "
        "${PONDER_UPLOT_VERSION} at ${uplot_${file}}, which is missing: run "
        "scripts/setup.sh (it installs uPlot from npm), or configure with "
        "-DPONDER_SERVE_PAGE=OFF to build `ponder serve` without its page")
    endif()
    file(SHA256 ${uplot_${file}} found)
    if(NOT found STREQUAL PONDER_UPLOT_${upper}_SHA256)
      message(FATAL_ERROR "${uplot_${file}} is not uPlot "
        "${PONDER_UPLOT_VERSION}'s (sha256 ${found}): rerun scripts/setup.sh")
    endif()
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
                 ${uplot_${file}})
    file(READ ${uplot_${file}} PONDER_UPLOT_${upper})
  endforeach()
  file(READ page/index.html PONDER_PAGE_HTML)
  file(READ page/page.js PONDER_PAGE_SCRIPT)
  file(READ page/page.css PONDER_PAGE_STYLE)
  set(PONDER_HAS_PAGE true)
else()
  message(STATUS "ponder serve: built without its page "
    "(-DPONDER_SERVE_PAGE=OFF); it serves the JSON endpoints only")
  set(PONDER_HAS_PAGE false)
  foreach(text PAGE_HTML PAGE_SCRIPT PAGE_STYLE UPLOT_SCRIPT UPLOT_STYLE)
    set(PONDER_${text} "")
  endforeach()
endif()
configure_file(page_assets.cc.in ${CMAKE_CURRENT_BINARY_DIR}/page_assets.cc
               @ONLY)

add_library(ponder_serve
  page_server.cc
  run_page_data.cc
  served_directory.cc
  sweep_page_data.cc
  ${CMAKE_CURRENT_BINARY_DIR}/page_assets.cc
)
target_link_libraries(ponder_serve
  PUBLIC ponder_base ponder_common ponder_http ponder_experiment
  ponder_rundir ponder_sweepdir absl::status absl::statusor
  PRIVATE absl::strings)
