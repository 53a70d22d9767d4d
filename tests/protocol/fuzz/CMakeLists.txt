# libFuzzer target for the decoder, built with clang (-fsanitize=fuzzer,address,undefined)
# whatever the project's compiler, and run by ctest for a bounded time over the saved corpus
# tests/data/protocol/corpus/. Without clang and its libFuzzer runtime the test is skipped.
set(TURMELL_FUZZ_SECONDS 30 CACHE STRING "How long ctest fuzzes the decoder")
find_program(TURMELL_FUZZ_CXX NAMES clang++-14 clang++)
set(fuzz_runtime_found FALSE)
if(TURMELL_FUZZ_CXX)
  execute_process(COMMAND "${TURMELL_FUZZ_CXX}" -print-file-name=libclang_rt.fuzzer-x86_64.a
                  OUTPUT_VARIABLE fuzz_runtime OUTPUT_STRIP_TRAILING_WHITESPACE)
  if(IS_ABSOLUTE "${fuzz_runtime}" AND EXISTS "${fuzz_runtime}")
    set(fuzz_runtime_found TRUE)
  else()
    execute_process(COMMAND "${TURMELL_FUZZ_CXX}" -print-resource-dir
                    OUTPUT_VARIABLE resource_dir OUTPUT_STRIP_TRAILING_WHITESPACE)
    if(EXISTS "${resource_dir}/lib/linux/libclang_rt.fuzzer-x86_64.a")
      set(fuzz_runtime_found TRUE)
    endif()
  endif()
endif()

if(NOT fuzz_runtime_found)
  add_test(NAME protocol_fuzz COMMAND sh -c
    "echo 'protocol_fuzz skipped: clang++ with libFuzzer not found (install clang-14 and libclang-rt-14-dev)'; exit 77")
  set_tests_properties(protocol_fuzz PROPERTIES SKIP_RETURN_CODE 77 LABELS fuzz)
  return()
endif()

set(fuzzer "${CMAKE_CURRENT_BINARY_DIR}/decoder-fuzzer")
set(fuzz_sources
  "${CMAKE_CURRENT_SOURCE_DIR}/DecoderFuzzer.cpp"
  "${PROJECT_SOURCE_DIR}/core/src/protocol/Decoder.cpp"
  "${PROJECT_SOURCE_DIR}/core/src/protocol/Encoder.cpp")
file(GLOB fuzz_headers "${PROJECT_SOURCE_DIR}/core/include/turmell/protocol/*.h")
add_custom_command(OUTPUT "${fuzzer}"
  COMMAND "${TURMELL_FUZZ_CXX}" -std=c++20 -g -O1 -fno-omit-frame-pointer
          -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
          "-I${PROJECT_SOURCE_DIR}/core/include" ${fuzz_sources} -o "${fuzzer}"
  DEPENDS ${fuzz_sources} ${fuzz_headers}
  COMMENT "Building the decoder fuzzer with ${TURMELL_FUZZ_CXX}"
  VERBATIM)
add_custom_target(protocol_decoder_fuzzer ALL DEPENDS "${fuzzer}")

add_test(NAME protocol_fuzz COMMAND "${CMAKE_COMMAND}"
  -DFUZZER=${fuzzer}
  -DSECONDS=${TURMELL_FUZZ_SECONDS}
  -DCORPUS=${PROJECT_SOURCE_DIR}/tests/data/protocol/corpus
  -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/fuzz-work
  -P "${CMAKE_CURRENT_SOURCE_DIR}/RunFuzzer.cmake")
set_tests_properties(protocol_fuzz PROPERTIES LABELS fuzz TIMEOUT 300)
