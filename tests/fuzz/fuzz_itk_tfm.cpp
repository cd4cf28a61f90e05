// libFuzzer target: the ITK .tfm reader (docs/formats.md 1.4) and the conversion to
// probe_from_image: an invertible affine with a translation within 10 m, or InputError.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "core/io/itk_tfm.h"
#include "core/io/value_checks.h"
#include "core/util/errors.h"
#include "tests/fuzz/fuzz_check.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  uscal::Matrix34 probe_from_image;
  try {
    const uscal::ItkAffineFile file = uscal::ParseItkTfm(text, "fuzz.tfm");
    probe_from_image = uscal::ProbeFromImageFromItkResampling(
        file.resampling, file.scene.value_or(uscal::SlicerScene::kPlus), "fuzz.tfm");
  } catch (const uscal::InputError&) {
    return 0;
  }
  Eigen::Matrix4d homogeneous = Eigen::Matrix4d::Identity();
  homogeneous.topRows<3>() = probe_from_image;
  USCAL_FUZZ_CHECK(uscal::AffineProblem(homogeneous).empty());
  return 0;
}
