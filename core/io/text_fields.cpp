#include "core/io/text_fields.h"

#include <algorithm>
#include <charconv>
#include <cmath>

#include "core/util/errors.h"

namespace uscal {

namespace {
bool IsBlank(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\v' || c == '\f';
}
}  // namespace

std::string_view Trim(std::string_view text) {
  size_t begin = 0;
  size_t end = text.size();
  while (begin < end && IsBlank(text[begin])) ++begin;
  while (end > begin && IsBlank(text[end - 1])) --end;
  return text.substr(begin, end - begin);
}

std::vector<std::string_view> SplitBlanks(std::string_view text) {
  std::vector<std::string_view> tokens;
  size_t i = 0;
  while (i < text.size()) {
    while (i < text.size() && IsBlank(text[i])) ++i;
    const size_t start = i;
    while (i < text.size() && !IsBlank(text[i])) ++i;
    if (i > start) tokens.push_back(text.substr(start, i - start));
  }
  return tokens;
}

std::optional<double> ParseFiniteDouble(std::string_view token) {
  // from_chars rejects a leading '+', which some writers emit; accept it as the C locale does.
  if (token.size() > 1 && token[0] == '+' && token[1] != '-') token.remove_prefix(1);
  double value = 0;
  const char* end = token.data() + token.size();
  const auto [ptr, ec] = std::from_chars(token.data(), end, value, std::chars_format::general);
  if (token.empty() || ec != std::errc() || ptr != end || !std::isfinite(value)) {
    return std::nullopt;
  }
  return value;
}

std::optional<long long> ParseInteger(std::string_view token) {
  if (token.size() > 1 && token[0] == '+' && token[1] != '-') token.remove_prefix(1);
  long long value = 0;
  const char* end = token.data() + token.size();
  const auto [ptr, ec] = std::from_chars(token.data(), end, value);
  if (token.empty() || ec != std::errc() || ptr != end) return std::nullopt;
  return value;
}

int LineOfOffset(std::string_view text, std::ptrdiff_t offset) {
  const size_t end = std::min(text.size(), static_cast<size_t>(std::max<std::ptrdiff_t>(offset, 0)));
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + end, '\n'));
}

std::string FormatShortest(double value) {
  char buffer[32];  // the longest shortest form of a double has 24 characters
  // + 0.0 turns -0 into 0: a sign on zero means nothing in our files.
  char* end = std::to_chars(buffer, buffer + sizeof(buffer), value + 0.0).ptr;
  return std::string(buffer, end);
}

std::string FormatFinite(double value, const std::string& path, const std::string& what) {
  if (!std::isfinite(value)) ThrowInputError(path, 0, what + " is not finite");
  return FormatShortest(value);
}

}  // namespace uscal
