#include "devices/simulated_ultrasound.h"

#include <stdexcept>

#include "core/simulation/simulator.h"

namespace uscal {

std::shared_ptr<SequencePlayback> MakeSimulatedUltrasound(const SimulationOptions& simulation,
                                                          const PlaybackOptions& playback) {
  std::string why;
  if (!simulation.IsValid(&why)) throw std::invalid_argument("simulation: " + why);
  const std::string name = std::string("simulated ") + PhantomName(simulation.phantom) + " scan";
  return std::make_shared<SequencePlayback>(
      name, "MF", [simulation] { return Simulate(simulation).sequence; }, playback);
}

}  // namespace uscal
