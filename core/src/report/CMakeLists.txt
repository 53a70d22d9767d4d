# turmell_report: the session report (PDF, CSV) over the core. Qt Gui without Widgets: the
# document, its charts and the PDF render headless on the offscreen platform, so turmell-cli
# writes reports on a machine without a display.
turmell_add_area(report USES io geometry protocol device analysis storage session
                 PUBLIC_LIBS Qt6::Gui)
target_include_directories(turmell_report PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
target_sources(turmell_report PRIVATE
  ${PROJECT_SOURCE_DIR}/core/include/turmell/report/ReportCharts.h
  ${PROJECT_SOURCE_DIR}/core/include/turmell/report/ReportData.h
  ${PROJECT_SOURCE_DIR}/core/include/turmell/report/ReportDocument.h
  ${PROJECT_SOURCE_DIR}/core/include/turmell/report/ReportExport.h
  ${PROJECT_SOURCE_DIR}/core/include/turmell/report/ReportLanguage.h
  ${PROJECT_SOURCE_DIR}/core/include/turmell/report/ProgressReport.h
  ${PROJECT_SOURCE_DIR}/core/include/turmell/report/C3dExport.h
  ${PROJECT_SOURCE_DIR}/core/include/turmell/report/OsimExport.h
  ${PROJECT_SOURCE_DIR}/core/include/turmell/report/FhirExport.h
  AuditedExport.h
  C3dExport.cpp
  ChartStyle.h
  ClinicalCharts.cpp
  ClinicalPage.cpp
  ClinicalPage.h
  OsimExport.cpp
  FhirExport.cpp
  ProgressReport.cpp
  ReportCharts.cpp
  ReportData.cpp
  ReportDocument.cpp
  ReportSections.h
  ReportTrials.cpp
  ReportExport.cpp
  ReportHtml.cpp
  ReportHtml.h
  ReportLanguage.cpp
  ReportLog.cpp
  ReportLog.h)

# The Spanish translation of the whole application, embedded here as :/i18n/turmell_es.qm so
# that the CLI's reports (which link only this library) and the GUI (through turmell_ui) both
# carry it. lupdate runs through the turmell_update_translations target (ui/CMakeLists.txt).
qt_add_lrelease(turmell_report
  TS_FILES "${PROJECT_SOURCE_DIR}/translations/turmell_es.ts"
  QM_FILES_OUTPUT_VARIABLE turmell_qm_files)
qt_add_resources(turmell_report turmell_translations
  PREFIX /i18n
  BASE "${CMAKE_CURRENT_BINARY_DIR}"
  FILES ${turmell_qm_files})
# The same .qm files are installed (cmake/TurmellPackaging.cmake).
set_property(GLOBAL APPEND PROPERTY TURMELL_QM_FILES ${turmell_qm_files})
