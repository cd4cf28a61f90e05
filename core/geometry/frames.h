#pragma once
// Coordinate frames, named as PLUS names them (architecture.md). Prager's names (Prager 1998,
// Fig. 2) in brackets: Image [P], Probe = the position sensor on the probe [R], Tracker =
// the transmitter [T], Phantom [C].
// Transforms are named target_from_source: tracker_from_image = tracker_from_probe *
// probe_from_image. PLUS's "ImageToProbe" spelling is used only at the file edge.
#include <string>

namespace uscal {

enum class Frame { kImage, kProbe, kTracker, kPhantom, kStylus, kStylusTip, kReference };

// "Image", "Probe", ... as in PLUS files.
const char* FrameName(Frame frame);

// A per-frame transform of a tracked sequence: maps points of `from` into `to`.
struct TransformName {
  std::string from;
  std::string to;
  // PLUS's field name, e.g. "ProbeToTracker" (the Seq_FrameNNNN_<name>Transform key).
  std::string PlusName() const { return from + "To" + to; }
  // Our spelling, e.g. "tracker_from_probe".
  std::string TargetFromSource() const;
  bool operator==(const TransformName& other) const {
    return from == other.from && to == other.to;
  }
};

// Parses "ProbeToTracker" (with or without a trailing "Transform"); false if it is not of that form.
bool ParsePlusTransformName(const std::string& text, TransformName* name);

inline const TransformName kTrackerFromProbe{"Probe", "Tracker"};
inline const TransformName kTrackerFromPhantom{"Phantom", "Tracker"};
inline const TransformName kTrackerFromStylus{"Stylus", "Tracker"};
inline const TransformName kTrackerFromReference{"Reference", "Tracker"};

}  // namespace uscal
