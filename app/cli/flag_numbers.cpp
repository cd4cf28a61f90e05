#include "app/cli/flag_numbers.h"

#include <cstdlib>
#include <sstream>

#include "core/io/text_fields.h"
#include "core/util/errors.h"

namespace uscal::cli {

std::vector<int> ParseWholeNumbers(const std::string& text, size_t count, const std::string& flag,
                                   const std::string& form) {
  std::vector<int> numbers;
  std::stringstream items(text);
  std::string item;
  while (std::getline(items, item, ',')) {
    const std::optional<long long> number = ParseInteger(Trim(item));
    if (!number || std::abs(*number) > 1000000) {
      throw InputError(flag + ": expected " + form + " (whole numbers), '" + item + "' in '" +
                       text + "' is not");
    }
    numbers.push_back(static_cast<int>(*number));
  }
  if (numbers.size() != count || (!text.empty() && text.back() == ',')) {
    throw InputError(flag + ": expected " + form + " (" + std::to_string(count) +
                     " numbers), got '" + text + "'");
  }
  return numbers;
}

}  // namespace uscal::cli
