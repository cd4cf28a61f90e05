#include "devices/pedal_report.h"

#include <cstdlib>
#include <sstream>

namespace uscal {

const std::vector<PedalReportLayout>& KnownPedalLayouts() {
  using Kind = PedalReportLayout::Kind;
  static const std::vector<PedalReportLayout> layouts = {
      {"vec-infinity",
       "VEC / Infinity IN-USB-1, IN-USB-2 transcription pedal: HID buttons 1-3 (left, middle, "
       "right; evtest scan codes 90001-90003) in bits 0-2 of the first report byte",
       0x05f3, 0x00ff, Kind::kButtonBits, 0, {0x01, 0x02, 0x04}},
      {"xkeys-foot-pedal",
       "P.I. Engineering X-keys foot pedal (05f3:0268): left, middle, right pedal in bits 1-3 of "
       "the pedal byte (the vendor's byte 2, counted with the report ID first)",
       0x05f3, 0x0268, Kind::kButtonBits, 0, {0x02, 0x04, 0x08}},
      // Which key a FootSwitch sends is programmed into it; program a, b, c with
      // rgerganov/footswitch (`footswitch -1 -k a -2 -k b -3 -k c`) or pass other codes with
      // --pedal-layout keys:2:CODE,CODE,CODE.
      {"pcsensor-footswitch",
       "PCsensor / RDing FootSwitch (0c45:7403): a USB keyboard; pedals programmed to send a, b, "
       "c (HID usages 0x04-0x06), key codes from byte 2 of the boot report",
       0x0c45, 0x7403, Kind::kKeyboardKeys, 2, {0x04, 0x05, 0x06}},
      {"pcsensor-footswitch", "PCsensor FootSwitch 0c45:7404, as 0c45:7403", 0x0c45, 0x7404,
       Kind::kKeyboardKeys, 2, {0x04, 0x05, 0x06}},
      {"pcsensor-footswitch", "PCsensor FootSwitch 413d:2107, as 0c45:7403", 0x413d, 0x2107,
       Kind::kKeyboardKeys, 2, {0x04, 0x05, 0x06}},
      {"pcsensor-footswitch", "PCsensor FootSwitch 1a86:e026, as 0c45:7403", 0x1a86, 0xe026,
       Kind::kKeyboardKeys, 2, {0x04, 0x05, 0x06}},
      {"pcsensor-footswitch", "PCsensor FootSwitch 1a86:e02d, as 0c45:7403", 0x1a86, 0xe02d,
       Kind::kKeyboardKeys, 2, {0x04, 0x05, 0x06}},
  };
  return layouts;
}

const PedalReportLayout* FindPedalLayout(uint16_t vendor_id, uint16_t product_id) {
  for (const PedalReportLayout& layout : KnownPedalLayouts()) {
    if (layout.vendor_id == vendor_id && layout.product_id == product_id) return &layout;
  }
  return nullptr;
}

namespace {
bool ParseByte(const std::string& text, long max, long* value) {
  if (text.empty()) return false;
  char* end = nullptr;
  *value = std::strtol(text.c_str(), &end, 0);
  return *end == '\0' && *value >= 0 && *value <= max;
}
}  // namespace

std::optional<PedalReportLayout> ParsePedalLayout(const std::string& text, std::string* why) {
  auto fail = [&](const std::string& reason) -> std::optional<PedalReportLayout> {
    if (why != nullptr) *why = "pedal layout '" + text + "': " + reason;
    return std::nullopt;
  };
  const size_t first = text.find(':');
  const size_t second = first == std::string::npos ? first : text.find(':', first + 1);
  if (second == std::string::npos) return fail("expected bits:BYTE:MASK,... or keys:BYTE:CODE,...");
  PedalReportLayout layout;
  layout.name = "custom";
  layout.description = "given on the command line: " + text;
  const std::string kind = text.substr(0, first);
  if (kind == "bits") {
    layout.kind = PedalReportLayout::Kind::kButtonBits;
  } else if (kind == "keys") {
    layout.kind = PedalReportLayout::Kind::kKeyboardKeys;
  } else {
    return fail("the kind must be 'bits' or 'keys'");
  }
  long byte = 0;
  if (!ParseByte(text.substr(first + 1, second - first - 1), 63, &byte)) {
    return fail("BYTE must be 0 to 63");
  }
  layout.byte_index = static_cast<int>(byte);
  std::stringstream codes(text.substr(second + 1));
  std::string code;
  while (std::getline(codes, code, ',')) {
    long value = 0;
    if (!ParseByte(code, 255, &value) || value == 0) return fail("'" + code + "' is not 1 to 255");
    layout.codes.push_back(static_cast<uint8_t>(value));
  }
  if (layout.codes.empty() || layout.codes.size() > 32) return fail("give 1 to 32 codes");
  return layout;
}

uint32_t HeldButtons(const PedalReportLayout& layout, const unsigned char* report, size_t size) {
  const size_t index = static_cast<size_t>(layout.byte_index);
  if (index >= size) return 0;
  uint32_t held = 0;
  for (size_t b = 0; b < layout.codes.size(); ++b) {
    bool down = false;
    if (layout.kind == PedalReportLayout::Kind::kButtonBits) {
      down = (report[index] & layout.codes[b]) != 0;
    } else {
      for (size_t i = index; i < size && !down; ++i) down = report[i] == layout.codes[b];
    }
    if (down) held |= 1u << b;
  }
  return held;
}

std::vector<int> PedalPressDetector::Feed(uint32_t held) {
  std::vector<int> pressed;
  const uint32_t went_down = held & ~previous_;
  for (int b = 0; b < 32; ++b) {
    if (went_down & (1u << b)) pressed.push_back(b + 1);
  }
  previous_ = held;
  return pressed;
}

}  // namespace uscal
