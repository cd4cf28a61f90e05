#include "core/session/annotation_history.h"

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

void AnnotationHistory::Clear() {
  commands_.clear();
  next_ = 0;
}

}  // namespace uscal
