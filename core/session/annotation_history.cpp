#include "core/session/annotation_history.h"

#include <utility>

namespace uscal {

void AnnotationHistory::Set(FrameAnnotations* annotations, int frame,
                            const FrameAnnotation& annotation) {
  // Frames with nothing have no entry, so the session file lists only real work.
  if (annotation.empty()) {
    annotations->erase(frame);
  } else {
    (*annotations)[frame] = annotation;
  }
}

bool AnnotationHistory::Apply(FrameAnnotations* annotations, int frame,
                              const FrameAnnotation& after) {
  const auto it = annotations->find(frame);
  const FrameAnnotation before = it != annotations->end() ? it->second : FrameAnnotation();
  if (before == after) return false;
  commands_.resize(next_);
  commands_.push_back({frame, before, after});
  next_ = commands_.size();
  Set(annotations, frame, after);
  return true;
}

std::optional<int> AnnotationHistory::Undo(FrameAnnotations* annotations) {
  if (!CanUndo()) return std::nullopt;
  const Command& command = commands_[--next_];
  Set(annotations, command.frame, command.before);
  return command.frame;
}

std::optional<int> AnnotationHistory::Redo(FrameAnnotations* annotations) {
  if (!CanRedo()) return std::nullopt;
  const Command& command = commands_[next_++];
  Set(annotations, command.frame, command.after);
  return command.frame;
}

std::optional<AnnotationHistory> AnnotationHistory::Restore(std::vector<Command> commands,
                                                           size_t done) {
  if (done > commands.size()) return std::nullopt;
  AnnotationHistory history;
  history.commands_ = std::move(commands);
  history.next_ = done;
  return history;
}

bool AnnotationHistory::Fits(const FrameAnnotations& annotations) const {
  const auto holds = [](const FrameAnnotations& now, int frame, const FrameAnnotation& expected) {
    const auto it = now.find(frame);
    return it != now.end() ? it->second == expected : expected.empty();
  };
  FrameAnnotations walked = annotations;
  for (size_t i = next_; i-- > 0;) {
    if (!holds(walked, commands_[i].frame, commands_[i].after)) return false;
    Set(&walked, commands_[i].frame, commands_[i].before);
  }
  walked = annotations;
  for (size_t i = next_; i < commands_.size(); ++i) {
    if (!holds(walked, commands_[i].frame, commands_[i].before)) return false;
    Set(&walked, commands_[i].frame, commands_[i].after);
  }
  return true;
}

void AnnotationHistory::Clear() {
  commands_.clear();
  next_ = 0;
}

}  // namespace uscal
