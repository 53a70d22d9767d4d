# Files: safe output paths, atomic private writes; the one CSV reader and writer; C3D files.
target_sources(turmell_core PRIVATE
  ${PROJECT_SOURCE_DIR}/core/include/turmell/io/SafeFile.h
  SafeFile.cpp
  ${PROJECT_SOURCE_DIR}/core/include/turmell/io/Text.h
  Text.cpp
  ${PROJECT_SOURCE_DIR}/core/include/turmell/io/Csv.h
  Csv.cpp
  ${PROJECT_SOURCE_DIR}/core/include/turmell/io/C3dWriter.h
  C3dWriter.cpp)
