#include "core/io/xml_text.h"

namespace uscal {

namespace {

// Decodes one UTF-8 sequence at text[*i]; returns the code point, or the byte itself when it
// does not start a valid sequence. Advances *i past what it used.
unsigned DecodeUtf8(std::string_view text, size_t* i) {
  const auto byte = [&](size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned lead = byte(*i);
  const int length = lead >= 0xF0 && lead <= 0xF4 ? 4 : lead >= 0xE0 ? 3 : lead >= 0xC2 ? 2 : 1;
  if (lead < 0x80 || length == 1 || *i + length > text.size()) {
    ++*i;
    return lead;
  }
  unsigned code = lead & (0x3F >> (length - 1));
  for (int k = 1; k < length; ++k) {
    const unsigned next = byte(*i + k);
    if ((next & 0xC0) != 0x80) {
      ++*i;
      return lead;
    }
    code = (code << 6) | (next & 0x3F);
  }
  *i += length;
  return code;
}

}  // namespace

std::string EscapeXml(std::string_view text) {
  std::string out;
  for (size_t i = 0; i < text.size();) {
    const char c = text[i];
    switch (c) {
      case '&': out += "&amp;"; ++i; continue;
      case '<': out += "&lt;"; ++i; continue;
      case '>': out += "&gt;"; ++i; continue;
      case '"': out += "&quot;"; ++i; continue;
      case '\'': out += "&apos;"; ++i; continue;
      default: break;
    }
    const unsigned code = DecodeUtf8(text, &i);
    if (code >= 0x80) {
      out += "&#" + std::to_string(code) + ";";
    } else if (code < 0x20 && code != '\t' && code != '\n' && code != '\r') {
      out += ' ';  // control characters are not allowed in XML 1.0
    } else {
      out += static_cast<char>(code);
    }
  }
  return out;
}


}  // namespace uscal
