#pragma once
// Text that came from outside (a network peer's device names and status strings) made safe
// to print: a byte outside printable ASCII would reach a terminal as an escape sequence
// (ESC ] 0 ; ... BEL retitles the window, ESC [ 2 J clears it), or a file or log as a broken
// line. Each such byte is written as \xNN, and a backslash as \\, so the text stays readable
// and unambiguous.
#include <string>
#include <string_view>

namespace uscal {

std::string EscapeUnprintable(std::string_view text);

}  // namespace uscal
