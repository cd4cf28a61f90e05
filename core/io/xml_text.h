#pragma once
// Escaping of text and attribute values, shared by the XML writers.
#include <string>
#include <string_view>

namespace uscal {

// & < > " ' as entities, characters above 127 as numeric references (so that the text is
// ASCII and reads back the same under any declared encoding, e.g. IGSTK's ISO-8859-1). `text`
// is UTF-8; a byte that is not valid UTF-8 is written as the Latin-1 character of that byte.
std::string EscapeXml(std::string_view text);

}  // namespace uscal
