#include "core/calibration/calibration_data.h"

#include "core/util/errors.h"

namespace uscal {

CalibrationData AssembleCalibrationData(const CalibrationFeatures& features) {
  CalibrationData data;
  if (features.lines != nullptr && features.sequence != nullptr) {
    if (!IsPlanePhantom(features.phantom)) {
      throw InputError(std::string("the ") + PhantomName(features.phantom) +
                       " phantom calibrates from clicked points, not lines");
    }
    data.planes = PlaneObservationsFromLines(*features.sequence, *features.lines, features.source);
    return data;
  }
  if (features.points == nullptr) {
    throw InputError(features.source + ": no features to calibrate from");
  }
  data.points = *features.points;
  if (IsPlanePhantom(features.phantom)) {
    data.planes = PlaneObservationsFromPoints(data.points, features.source);
  }
  if (NeedsDefinition(features.phantom)) {
    const std::optional<PhantomDefinition> wires =
        DefinitionFor(features.phantom, features.definition);
    if (!wires) {
      throw InputError(std::string("the ") + PhantomName(features.phantom) +
                       " phantom needs its definition (its wires)");
    }
    data.phantom = *wires;
  }
  return data;
}

}  // namespace uscal
