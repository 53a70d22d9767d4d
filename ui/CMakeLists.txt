# turmell_ui: Qt Widgets, Qt3D and Qt Charts views on top of turmell_core. It computes nothing
# itself: every number it shows comes from the core.
add_library(turmell_ui STATIC)
add_library(Turmell::ui ALIAS turmell_ui)
turmell_target_settings(turmell_ui)

target_include_directories(turmell_ui
  PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/include"
  PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/src")

# The rooms the views use (cmake/TurmellLayering.cmake); the report's document is shown in the
# report view and carries the translation.
set(TURMELL_UI_USES io geometry kinematics device acquisition analysis storage model session report)
turmell_check_uses(ui ${TURMELL_UI_USES})
list(TRANSFORM TURMELL_UI_USES PREPEND Turmell::)
target_link_libraries(turmell_ui
  PUBLIC ${TURMELL_UI_USES} Qt6::Widgets Qt6::Charts
  PRIVATE Qt6::3DCore Qt6::3DRender Qt6::3DExtras Qt6::3DInput Qt6::PrintSupport)

target_sources(turmell_ui PRIVATE
  include/turmell/ui/AppSettings.h
  include/turmell/ui/CalibrationSource.h
  include/turmell/ui/CalibrationWizard.h
  include/turmell/ui/CaptureView.h
  include/turmell/ui/ConnectionDialog.h
  include/turmell/ui/LivePlots.h
  include/turmell/ui/LiveView.h
  include/turmell/ui/MainWindow.h
  include/turmell/ui/ManifoldChart.h
  include/turmell/ui/ManifoldSurfaceView.h
  include/turmell/ui/NewSessionDialog.h
  include/turmell/ui/NoticeBar.h
  include/turmell/ui/NumberFormat.h
  include/turmell/ui/PatientDialog.h
  include/turmell/ui/PatientPanel.h
  include/turmell/ui/PlatformView.h
  include/turmell/ui/ProgressView.h
  include/turmell/ui/RegistrationWizard.h
  include/turmell/ui/TipPlacementPicture.h
  include/turmell/ui/ReportView.h
  include/turmell/ui/ResultsView.h
  include/turmell/ui/Scene3DWidget.h
  include/turmell/ui/SettingsDialog.h
  include/turmell/ui/SignInDialog.h
  include/turmell/ui/StatusBanner.h
  include/turmell/ui/TrialReviewDialog.h
  include/turmell/ui/ViewState.h
  src/AppSettings.cpp
  src/CalibrationWizard.cpp
  src/CalibrationIntroPage.h
  src/CalibrationWirePage.h
  src/CalibrationImuPage.h
  src/CalibrationVerifyPage.h
  src/CalibrationSummaryPage.h
  src/WizardParts.h
  src/CaptureView.cpp
  src/ClinicalBarDelegate.cpp
  src/ClinicalBarDelegate.h
  src/ConnectionDialog.cpp
  src/LivePlots.cpp
  src/LiveView.cpp
  src/MainWindow.cpp
  src/ManifoldChart.cpp
  src/ManifoldSurfaceView.cpp
  src/NewSessionDialog.cpp
  src/NoticeBar.cpp
  src/PatientDialog.cpp
  src/PatientPanel.cpp
  src/PlatformView.cpp
  src/ProgressView.cpp
  src/ReadOnlyTable.h
  src/RegistrationWizard.cpp
  src/TipPlacementPicture.cpp
  src/ReportView.cpp
  src/ResultsView.cpp
  src/Scene3D.cpp
  src/Scene3D.h
  src/Scene3DWidget.cpp
  src/SettingsDialog.cpp
  src/SignInDialog.cpp
  src/StatusBanner.cpp
  src/SteadyReadingPage.cpp
  src/TrialReviewDialog.cpp
  src/SteadyReadingPage.h)

# The Spanish translation, embedded as :/i18n/turmell_es.qm by turmell_report (the CLI's reports
# need it too); turmell_ui carries it by linking it. English is the source language.
set(TURMELL_TS_FILES "${PROJECT_SOURCE_DIR}/translations/turmell_es.ts")
set(TURMELL_TS_SOURCE_DIRS "${PROJECT_SOURCE_DIR}/ui" "${PROJECT_SOURCE_DIR}/app/gui"
    "${PROJECT_SOURCE_DIR}/core/src/report" "${PROJECT_SOURCE_DIR}/core/src/model")
set(TURMELL_TS_SOURCE_DIRS ${TURMELL_TS_SOURCE_DIRS} PARENT_SCOPE)
set(TURMELL_TS_INCLUDE_DIRS "${PROJECT_SOURCE_DIR}/core/include" PARENT_SCOPE)
find_program(TURMELL_LUPDATE lupdate HINTS /usr/lib/qt6/bin "${QT6_INSTALL_PREFIX}/lib/qt6/bin")
set(TURMELL_LUPDATE "${TURMELL_LUPDATE}" CACHE FILEPATH "lupdate of Qt 6")
# Regenerates the .ts from ui/, app/gui/, core/src/report/ and core/src/model/ (the sources with
# user-visible strings: the record models' column headers are shown by the GUI).
add_custom_target(turmell_update_translations
  COMMAND "${CMAKE_COMMAND}" -DLUPDATE=${TURMELL_LUPDATE} -DTS=${TURMELL_TS_FILES}
          "-DSOURCE_DIRS=${TURMELL_TS_SOURCE_DIRS}"
          "-DINCLUDE_DIRS=${PROJECT_SOURCE_DIR}/core/include" -DMODE=update
          -P "${PROJECT_SOURCE_DIR}/translations/CheckTranslations.cmake"
  COMMENT "Updating translations/turmell_es.ts"
  VERBATIM)
