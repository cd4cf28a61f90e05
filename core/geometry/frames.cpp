#include "core/geometry/frames.h"

#include <cctype>

namespace uscal {

const char* FrameName(Frame frame) {
  switch (frame) {
    case Frame::kImage: return "Image";
    case Frame::kProbe: return "Probe";
    case Frame::kTracker: return "Tracker";
    case Frame::kPhantom: return "Phantom";
    case Frame::kStylus: return "Stylus";
    case Frame::kStylusTip: return "StylusTip";
    case Frame::kReference: return "Reference";
  }
  return "?";
}

namespace {
std::string SnakeCase(const std::string& name) {
  std::string out;
  for (size_t i = 0; i < name.size(); ++i) {
    const char c = name[i];
    if (std::isupper(static_cast<unsigned char>(c))) {
      if (i > 0) out += '_';
      out += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    } else {
      out += c;
    }
  }
  return out;
}
}  // namespace

std::string TransformName::TargetFromSource() const {
  return SnakeCase(to) + "_from_" + SnakeCase(from);
}

bool ParsePlusTransformName(const std::string& text, TransformName* name) {
  std::string body = text;
  const std::string suffix = "Transform";
  if (body.size() > suffix.size() && body.compare(body.size() - suffix.size(), suffix.size(), suffix) == 0) {
    body.resize(body.size() - suffix.size());
  }
  // Frame names start with an upper-case letter, so "To" followed by an upper-case letter
  // separates them ("StylusTipToStylus" splits at the second "To").
  for (size_t i = 1; i + 2 < body.size(); ++i) {
    if (body.compare(i, 2, "To") == 0 && std::isupper(static_cast<unsigned char>(body[i + 2]))) {
      name->from = body.substr(0, i);
      name->to = body.substr(i + 2);
      return true;
    }
  }
  return false;
}

}  // namespace uscal
