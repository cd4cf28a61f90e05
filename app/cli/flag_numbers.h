#pragma once
// Numbers given to a flag as one comma-separated value ("--clip 27,27,766,562").
#include <string>
#include <vector>

namespace uscal::cli {

// Exactly `count` whole numbers separated by commas; InputError "FLAG: expected FORM ..." else.
std::vector<int> ParseWholeNumbers(const std::string& text, size_t count, const std::string& flag,
                                   const std::string& form);

}  // namespace uscal::cli
