// libFuzzer target: the tool poses CSV reader (uscal pivot --poses): every pose it returns is
// rigid and within 10 m (value_checks.h), or it throws InputError.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "core/io/poses_csv.h"
#include "core/io/value_checks.h"
#include "core/util/errors.h"
#include "tests/fuzz/fuzz_check.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    for (const Eigen::Matrix4d& pose : uscal::ParsePosesCsv(text, "fuzz.csv")) {
      USCAL_FUZZ_CHECK(uscal::RigidPoseProblem(pose).empty());
    }
  } catch (const uscal::InputError&) {
  }
  return 0;
}
