#pragma once
// Undo and redo of annotation edits (issue 8). Every edit changes one frame, so a command
// is that frame's annotation before and after; undoing puts "before" back, redoing "after".
// A new edit after an undo discards what could have been redone, as every editor does.
#include <cstddef>
#include <optional>
#include <vector>

#include "core/session/frame_annotation.h"

namespace uscal {

class AnnotationHistory {
 public:
  // Sets `frame` of `annotations` to `after` and records the change. Returns false (and
  // records nothing) when `after` equals what the frame has now.
  bool Apply(FrameAnnotations* annotations, int frame, const FrameAnnotation& after);
  // The frame changed back or again, or nullopt when there is nothing to undo / redo.
  std::optional<int> Undo(FrameAnnotations* annotations);
  std::optional<int> Redo(FrameAnnotations* annotations);
  bool CanUndo() const { return next_ > 0; }
  bool CanRedo() const { return next_ < commands_.size(); }
  void Clear();

 private:
  struct Command {
    int frame;
    FrameAnnotation before, after;
  };
  static void Set(FrameAnnotations* annotations, int frame, const FrameAnnotation& annotation);

  std::vector<Command> commands_;
  size_t next_ = 0;  // commands_[0, next_) are done, the rest undone
};

}  // namespace uscal
