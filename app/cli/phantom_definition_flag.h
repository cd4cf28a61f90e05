#pragma once
// --phantom-def takes a phantom definition file (formats.md 2.3) or the name of one shipped
// with uscal ("n-wire": <resources>/phantoms/n-wire.json, core/util/resource_paths.h).
#include <string>

namespace uscal::cli {

// The file `value` names: itself when it exists or has a folder or an extension (or is
// empty: not given), else the built-in definition of that name; InputError when there is
// none of that name.
std::string PhantomDefinitionFile(const std::string& value);

}  // namespace uscal::cli
