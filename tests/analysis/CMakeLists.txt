turmell_add_test(analysis_tests
  SOURCES
    PosesTest.cpp
    CircleFitTest.cpp
    TwoAxisModelTest.cpp
    AxisFitTest.cpp
    MonteCarloTest.cpp
    ManifoldTest.cpp
    TrialQualityTest.cpp
    PoeResidualTest.cpp
    SerialCorrelationTest.cpp
  LIBS Turmell::core Ceres::ceres
  TIMEOUT 300)
# PoeResidualTest and SerialCorrelationTest check the area's private parts (core/src/analysis).
target_include_directories(analysis_tests PRIVATE "${PROJECT_SOURCE_DIR}/core/src")

# Issue 8: anatomical registration (reference tip, eqs. 42–45, attachment check).
turmell_add_test(analysis_registration_tests
  SOURCES RegistrationTest.cpp
  LIBS Turmell::core)

# Identifiability rule and robust default: seeded Monte-Carlo over the hard conditions.
turmell_add_test(analysis_identifiability_tests
  SOURCES IdentifiabilityTest.cpp
  LIBS Turmell::core
  TIMEOUT 600)

# Anatomical axis angles: the exact inverse of the anthropometry's parametrisation, fk -> fit
# round trips on both sides, and the delta-method intervals' Monte-Carlo coverage; the optional
# anatomical prior (MAP fit) on weak-excitation and ordinary sessions.
turmell_add_test(analysis_anatomical_tests
  SOURCES AnatomicalAnglesTest.cpp AnatomicalPriorTest.cpp
  LIBS Turmell::core
  TIMEOUT 600)

# The clinician's numbers: mirrored left ankles from the simulator (fk -> fit of the angles and
# the ROM in the clinical sense), symmetry and progress arithmetic.
turmell_add_test(analysis_clinical_tests
  SOURCES ClinicalTest.cpp
  LIBS Turmell::core
  TIMEOUT 600)
