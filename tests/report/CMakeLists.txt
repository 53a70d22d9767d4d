# The report: data loading, the document, PDF (checked through pdftotext), CSV (checked against
# the columns documented in docs/report.md), QSaveFile failures and the audit entry (also on
# PostgreSQL when TURMELL_TEST_PG is set). Offscreen platform: QPainter, fonts and QPdfWriter
# without a display.
find_program(TURMELL_PDFTOTEXT pdftotext REQUIRED)
turmell_add_test(report_tests GUI
  SOURCES ReportFixture.h ReportDataTest.cpp ReportPdfTest.cpp ReportCsvTest.cpp
    ReportPostgresTest.cpp
  LIBS Turmell::report
  TIMEOUT 600
  ENVIRONMENT TURMELL_PDFTOTEXT=${TURMELL_PDFTOTEXT})

# The clinical first page and the progress report on a patient with three visits of both ankles
# (session::runDemoVisits, six demo sessions: the suite's cost), and turmell-cli report --progress.
turmell_add_test(report_progress_tests GUI
  SOURCES ReportFixture.h ReportProgressTest.cpp
  LIBS Turmell::report
  TIMEOUT 600
  ENVIRONMENT TURMELL_PDFTOTEXT=${TURMELL_PDFTOTEXT})
add_dependencies(report_progress_tests turmell-cli)
