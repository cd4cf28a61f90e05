#pragma once
// Strict parsing and exact printing of the numbers and words in text formats (metafile
// headers, CSV, XML). Strict: a token is a number only if all of it is one, and only a
// finite one; nothing is silently read as 0 the way atof() would.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace uscal {

// Without leading and trailing blanks (space, tab, CR, LF, vertical tab, form feed).
std::string_view Trim(std::string_view text);

// The blank-separated tokens of `text`.
std::vector<std::string_view> SplitBlanks(std::string_view text);

// nullopt unless all of `token` is a finite decimal number ("1", "-8.43482e-005", "1e3").
std::optional<double> ParseFiniteDouble(std::string_view token);

// nullopt unless all of `token` is a decimal integer that fits a long long.
std::optional<long long> ParseInteger(std::string_view token);

// 1-based line of byte `offset` in `text`, for messages of parsers that report offsets.
int LineOfOffset(std::string_view text, std::ptrdiff_t offset);

// Shortest text that reads back as exactly `value` (std::to_chars), e.g. "0.0378701", "7417.7313".
std::string FormatShortest(double value);

// FormatShortest for a finite value; throws InputError "<path>: <what> is not finite" else.
std::string FormatFinite(double value, const std::string& path, const std::string& what);

}  // namespace uscal
