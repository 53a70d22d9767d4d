turmell_add_area(geometry PUBLIC_LIBS Eigen3::Eigen)
target_sources(turmell_geometry PRIVATE
  ${PROJECT_SOURCE_DIR}/core/include/turmell/geometry/Units.h
  ${PROJECT_SOURCE_DIR}/core/include/turmell/geometry/Line.h
  ${PROJECT_SOURCE_DIR}/core/include/turmell/geometry/OrthographicView.h
  ${PROJECT_SOURCE_DIR}/core/include/turmell/geometry/TangentBasis.h
  Line.cpp)
