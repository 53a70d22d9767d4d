// Prints the undetected error patterns of weight ≤ 5 of CRC-32C over the largest frame (the
// claim "Hamming distance ≥ 6" in docs/protocol.md). A few seconds in a Release build; not a
// ctest test (the test suite checks weight ≤ 4 for it and weight ≤ 5 for the sample frame).
#include <cstdio>

#include "CrcDistance.h"

int main() {
  using namespace turmell::protocol;
  for (const std::size_t bytes : {kCalibrationPayloadBytes, kSamplePayloadBytes}) {
    const auto m = test::undetectedErrors(bytes, true);
    std::printf("payload %zu bytes, codeword %zu bits: undetected weight 3/5: %zu, weight 4: %zu\n",
                bytes, m.codewordBits, m.weight3or5, m.weight4);
  }
  return 0;
}
