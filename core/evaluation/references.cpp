#include "core/evaluation/references.h"

#include "core/evaluation/html_text.h"

namespace uscal {

const std::vector<Reference>& References() {
  static const std::vector<Reference> references = {
      {"Prager et al. 1998",
       "Prager RW, Rohling RN, Gee AH, Berman L. Rapid calibration for 3-D freehand "
       "ultrasound. Ultrasound in Medicine and Biology 24(6):855-869, 1998."},
      {"Yaniv et al. 2011",
       "Yaniv Z, Foroughi P, Kang HJ, Boctor E. Ultrasound calibration framework for the "
       "Image-Guided Surgery Toolkit (IGSTK). Proc. SPIE 7964, Medical Imaging 2011: "
       "Visualization, Image-Guided Procedures, and Modeling, 79641N, 2011."},
      {"Detmer et al. 1994",
       "Detmer PR, Bashein G, Hodges T, Beach KW, Filer EP, Burns DH, Strandness DE Jr. 3D "
       "ultrasonic image feature localization based on magnetic scanhead tracking: in vitro "
       "calibration and validation. Ultrasound in Medicine and Biology 20(9):923-936, 1994."},
  };
  return references;
}

std::string ReferencesHtml() {
  std::string html = "<ol class=\"references\">\n";
  for (const Reference& reference : References()) {
    html += "<li><b>" + HtmlEscape(reference.short_name) + "</b>: " +
            HtmlEscape(reference.citation) + "</li>\n";
  }
  return HtmlSection("References", html + "</ol>\n");
}

}  // namespace uscal
