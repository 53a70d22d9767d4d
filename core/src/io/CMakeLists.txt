# Files: safe output paths, atomic private writes; the one CSV reader and writer; C3D files;
# where an installation keeps its data files.
turmell_add_area(io PUBLIC_LIBS Qt6::Core Eigen3::Eigen)
target_sources(turmell_io PRIVATE
  ${PROJECT_SOURCE_DIR}/core/include/turmell/io/SafeFile.h
  SafeFile.cpp
  ${PROJECT_SOURCE_DIR}/core/include/turmell/io/Text.h
  Text.cpp
  ${PROJECT_SOURCE_DIR}/core/include/turmell/io/Csv.h
  Csv.cpp
  ${PROJECT_SOURCE_DIR}/core/include/turmell/io/C3dWriter.h
  C3dWriter.cpp
  ${PROJECT_SOURCE_DIR}/core/include/turmell/io/InstalledData.h
  InstalledData.cpp)
