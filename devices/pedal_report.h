#pragma once
// Foot-pedal input reports: which buttons a HID report says are held, for the report layouts
// of common pedals, and the press edges that become "capture frame" triggers. Kept apart
// from hidapi so the parsing is tested on report bytes without hardware.
//
// Two kinds of layout cover the pedals in use:
//  - button bits: one byte whose bits are the buttons (VEC/Infinity transcription pedals,
//    X-keys foot pedals, game-controller style pedals);
//  - keyboard keys: the pedal is a USB keyboard whose boot report (modifiers, reserved, six
//    key codes) holds the key each button is programmed to send (PCsensor/RDing
//    FootSwitch and its many rebrands).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace uscal {

struct PedalReportLayout {
  enum class Kind { kButtonBits, kKeyboardKeys };
  std::string name;         // "vec-infinity", ...; a custom layout is named "custom"
  std::string description;  // where the layout comes from
  uint16_t vendor_id = 0;   // 0: not tied to a device
  uint16_t product_id = 0;
  Kind kind = Kind::kButtonBits;
  // Bits: the byte holding the button bits. Keys: the first key-code byte (2 in a boot
  // keyboard report; later bytes up to the report's end are key codes too).
  int byte_index = 0;
  // Bits: the mask of button 1, 2, ...; keys: the HID usage code of button 1, 2, ...
  std::vector<uint8_t> codes;
};

// The table of known pedals (docs/devices.md lists it with its sources).
const std::vector<PedalReportLayout>& KnownPedalLayouts();
// The known layout of a device, or nullptr.
const PedalReportLayout* FindPedalLayout(uint16_t vendor_id, uint16_t product_id);
// A custom layout from text: "bits:BYTE:MASK,MASK,..." or "keys:BYTE:CODE,CODE,..."
// (numbers decimal or 0x hex); nullopt and `why` when malformed.
std::optional<PedalReportLayout> ParsePedalLayout(const std::string& text, std::string* why);

// Bit b set: button b + 1 is held. A report too short for the layout holds no buttons.
uint32_t HeldButtons(const PedalReportLayout& layout, const unsigned char* report, size_t size);

// Turns the held-button state of successive reports into presses (a pedal reports again on
// release, and some repeat a held state: only the transition to held is a press).
class PedalPressDetector {
 public:
  // Buttons (1-based) that went from released to held with this report.
  std::vector<int> Feed(uint32_t held);

 private:
  uint32_t previous_ = 0;
};

}  // namespace uscal
