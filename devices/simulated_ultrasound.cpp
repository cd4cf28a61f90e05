#include "devices/simulated_ultrasound.h"

#include <stdexcept>
#include <utility>

#include "core/simulation/frame_simulator.h"
#include "core/simulation/simulator.h"

namespace uscal {

void SimulatedOperatorLink::Advise(std::vector<ProbeMotion> motions) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (advised_ && last_ == motions) return;
  advised_ = true;
  last_ = motions;
  pending_.push_back(std::move(motions));
}

std::vector<HeardAdvice> SimulatedOperatorLink::Heard() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return heard_;
}

std::vector<OperatorReaction> SimulatedOperatorLink::Reactions() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return reactions_;
}

void SimulatedOperatorLink::DeliverTo(AdviceFollowingOperator* person, double time_s) {
  std::lock_guard<std::mutex> lock(mutex_);
  for (std::vector<ProbeMotion>& motions : pending_) person->Hear({time_s, std::move(motions)});
  pending_.clear();
  heard_ = person->heard();
  reactions_ = person->reactions();
}

namespace {

// A scan made frame by frame as it is played, its operator hearing the link's advice.
class AdviceFollowingScan {
 public:
  AdviceFollowingScan(const SimulationOptions& options, std::shared_ptr<SimulatedOperatorLink> link)
      : person_(*OperatorFor(options.protocol, options.seed, options.operator_advice)),
        simulator_(options, &person_),
        link_(std::move(link)),
        width_(options.width),
        height_(options.height) {}

  bool Next(TrackedFrame* frame) {
    const int i = simulator_.next_frame();
    if (i >= simulator_.frame_count()) return false;
    if (link_) link_->DeliverTo(&person_, simulator_.FrameTime(i));
    FrameScene scene;
    simulator_.Next(frame, &scene);
    frame->image = GrayImage(width_, height_);
    simulator_.renderer().Render(scene, i, frame->image.mutable_data());
    return true;
  }

 private:
  AdviceFollowingOperator person_;
  FrameSimulator simulator_;  // after person_: its trajectory asks the operator
  std::shared_ptr<SimulatedOperatorLink> link_;
  int width_, height_;
};

}  // namespace

std::shared_ptr<SequencePlayback> MakeSimulatedUltrasound(
    const SimulationOptions& simulation, const PlaybackOptions& playback,
    std::shared_ptr<SimulatedOperatorLink> link) {
  std::string why;
  if (!simulation.IsValid(&why)) throw std::invalid_argument("simulation: " + why);
  const std::string name = std::string("simulated ") + PhantomName(simulation.phantom) + " scan";
  if (FollowsAdvice(simulation.protocol)) {
    return std::make_shared<SequencePlayback>(
        name, "MF",
        [simulation, link]() -> SequencePlayback::FrameStream {
          auto scan = std::make_shared<AdviceFollowingScan>(simulation, link);
          return [scan](TrackedFrame* frame) { return scan->Next(frame); };
        },
        playback);
  }
  return std::make_shared<SequencePlayback>(
      name, "MF", [simulation] { return Simulate(simulation).sequence; }, playback);
}

}  // namespace uscal
