# report.html: the run's page (--html, or "report": {"html": true}), its bytes for any --jobs,
# a missing Chart.js, and the page in a real browser (tests/check_report_html.py drives headless
# Chromium; it skips, exit 77, where chromium is not installed). Included from
# tests/CMakeLists.txt after report_cli_tests.cmake (REPORT_DATA, drivesweep_cli_case).

# The report block's "html" alone: the tables, pareto.csv and the page, no plots.
drivesweep_cli_case(report_html.study_key
  ARGS run ${REPORT_DATA}/html_sweep.json --out out --quiet --jobs 2
  EXIT 0 TEXT "Wrote report.html"
  PRESENT out/report.html out/report.md out/pareto.csv ABSENT out/plot-data.json
  FILE_MATCHES out/report.html "<table class=\"data\">"
  FILE_MATCHES out/report.html "<script type=\"application/json\" id=\"plot-data\">")
# Without it nothing changes: no page.
drivesweep_cli_case(report_html.not_asked
  ARGS run ${REPORT_DATA}/review_sweep.json --out out --quiet
  EXIT 0 REJECT "report.html" PRESENT out/report.md ABSENT out/report.html)
# The same bytes for any number of threads, with --html on a study without the key.
drivesweep_cli_case(report_html.determinism
  ARGS run ${REPORT_DATA}/html_sweep.json --jobs @VARIANT@ --out out@VARIANT@ --quiet
  VARIANTS 1 2 3
  IDENTICAL out@VARIANT@/report.html)
drivesweep_cli_case(report_html.determinism_robust
  ARGS run ${STUDIES}/robust-sweep.json --html --jobs @VARIANT@ --out out@VARIANT@ --quiet
  VARIANTS 1 2
  IDENTICAL out@VARIANT@/report.html)
# Nothing feasible: exit 1 as without the page, which says so.
drivesweep_cli_case(report_html.nothing_feasible
  ARGS run ${BAD}/infeasible.json --html --out out --quiet
  EXIT 1 TEXT "no feasible design"
  PRESENT out/report.md out/report.html
  FILE_MATCHES out/report.html "id=\"nothing-feasible\"><strong>No feasible design</strong>")
# No Chart.js: one warning line naming the package, every other file written, exit 0.
drivesweep_cli_case(report_html.chart_js_missing
  ARGS run ${REPORT_DATA}/html_sweep.json --out out --quiet
  EXIT 0
  TEXT "warning: report.html not written: Chart.js not found (looked for /nonexistent/chart.min.js): apt-get install libjs-chart.js. The other files were written; the run does not fail for this."
  PRESENT out/report.md out/results.json ABSENT out/report.html)
set_tests_properties(cli.report_html.chart_js_missing PROPERTIES
                     ENVIRONMENT "DRIVESWEEP_CHART_JS=/nonexistent/chart.min.js")

# In the browser: each shipped study the page is made for, the small test study, and a run
# with nothing feasible. The runs are fixtures; the checks need Debian's python3-websocket.
set(REPORT_HTML_WORK ${CMAKE_CURRENT_BINARY_DIR}/report_html)
set(REPORT_HTML_CASES
    "shear-force-sweep|${STUDIES}/shear-force-sweep.json"
    "robust-sweep|${STUDIES}/robust-sweep.json"
    "buildable-sweep|${STUDIES}/buildable-sweep.json"
    "physical-sweep|${STUDIES}/physical-sweep.json"
    "match-sweep|${STUDIES}/match-sweep.json"
    "html-sweep|${REPORT_DATA}/html_sweep.json"
    "nothing-feasible|${BAD}/infeasible.json")
set(pages "")
set(fixtures "")
foreach(case IN LISTS REPORT_HTML_CASES)
  string(REPLACE "|" ";" parts "${case}")
  list(GET parts 0 name)
  list(GET parts 1 study)
  set(out ${REPORT_HTML_WORK}/${name})
  # Exit 1 is a run with nothing feasible, which writes its page too.
  add_test(NAME report_html.run.${name}
           COMMAND ${CMAKE_COMMAND} -E env --unset=DRIVESWEEP_CHART_JS
                   sh -c "\"$0\" run \"$1\" --html --quiet --out \"$2\" >/dev/null; test $? -le 1 && test -s \"$2/report.html\""
                   $<TARGET_FILE:drivesweep> ${study} ${out})
  set_tests_properties(report_html.run.${name} PROPERTIES
                       LABELS report_html FIXTURES_SETUP report_html_${name} TIMEOUT 120)
  list(APPEND pages ${out}/report.html ${out}/results.json)
  list(APPEND fixtures report_html_${name})
endforeach()
# One browser opens every page in turn (starting one takes seconds).
add_test(NAME report_html.browser_dom
         COMMAND ${DRIVESWEEP_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_report_html.py dom
                 ${pages})
set_tests_properties(report_html.browser_dom PROPERTIES
                     LABELS report_html FIXTURES_REQUIRED "${fixtures}" TIMEOUT 180
                     SKIP_RETURN_CODE 77)
add_test(NAME report_html.browser_screenshot
         COMMAND ${DRIVESWEEP_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_report_html.py screenshot
                 ${REPORT_HTML_WORK}/shear-force-sweep/report.html
                 ${REPORT_HTML_WORK}/report-html.png)
set_tests_properties(report_html.browser_screenshot PROPERTIES
                     LABELS report_html FIXTURES_REQUIRED report_html_shear-force-sweep
                     TIMEOUT 120 SKIP_RETURN_CODE 77)
