#pragma once
// Undo and redo of annotation edits (issue 8). Every edit changes one frame, so a command
// is that frame's annotation before and after; undoing puts "before" back, redoing "after".
// A new edit after an undo discards what could have been redone, as every editor does. The
// history is part of the session document and saved with it, so undo works after a reopen.
#include <cstddef>
#include <optional>
#include <vector>

#include "core/session/frame_annotation.h"

namespace uscal {

class AnnotationHistory {
 public:
  struct Command {
    int frame = 0;
    FrameAnnotation before, after;
  };

  // A history read back: the first `done` of `commands` applied, the rest undone. Nullopt
  // when `done` is past the end.
  static std::optional<AnnotationHistory> Restore(std::vector<Command> commands, size_t done);

  // Sets `frame` of `annotations` to `after` and records the change. Returns false (and
  // records nothing) when `after` equals what the frame has now.
  bool Apply(FrameAnnotations* annotations, int frame, const FrameAnnotation& after);
  // The frame changed back or again, or nullopt when there is nothing to undo / redo.
  std::optional<int> Undo(FrameAnnotations* annotations);
  std::optional<int> Redo(FrameAnnotations* annotations);
  bool CanUndo() const { return next_ > 0; }
  bool CanRedo() const { return next_ < commands_.size(); }
  void Clear();
  const std::vector<Command>& commands() const { return commands_; }
  size_t done() const { return next_; }
  // Whether the history fits `annotations`: undoing every done command, and redoing every
  // undone one, each finds its frame as the command expects it.
  bool Fits(const FrameAnnotations& annotations) const;

 private:
  static void Set(FrameAnnotations* annotations, int frame, const FrameAnnotation& annotation);

  std::vector<Command> commands_;
  size_t next_ = 0;  // commands_[0, next_) are done, the rest undone
};

}  // namespace uscal
