#pragma once
// The papers uscal implements, by full citation (docs/references.md says what each gave
// the project). Comments and reports cite them by author and year; the printable report
// lists them in full at its end.
#include <string>
#include <vector>

namespace uscal {

struct Reference {
  std::string short_name;  // "Prager et al. 1998", as reports cite it
  std::string citation;    // authors, title, journal, volume, pages
};

const std::vector<Reference>& References();

// The "References" section of the HTML reports.
std::string ReferencesHtml();

}  // namespace uscal
