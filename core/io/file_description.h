#pragma once
// `uscal info FILE` (cli.md): a description of any file uscal reads, chosen by extension and
// content: sequence metafiles, points CSV, lines CSV, IGSTK and PLUS calibration XML, ITK .tfm,
// phantom definition JSON.
#include <string>

namespace uscal {

// Several "key: value" lines. Throws InputError when the file is of no known kind or its
// reader refuses it.
std::string DescribeFile(const std::string& path);

}  // namespace uscal
