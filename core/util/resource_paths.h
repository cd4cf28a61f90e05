#pragma once
// Where the programs find their resources (phantom definitions, the icon) at run time.
// Installed, they are in <prefix>/share/uscal beside <prefix>/bin; in a build tree, in the
// source tree's resources/ (the same layout). USCAL_RESOURCE_DIR, when set, wins.
#include <string>

namespace uscal {

// The folder holding phantoms/, icons/, ...; "" when none of the places exists.
std::string ResourceDirectory();

// ResourceDirectory() + "/" + relative; "" when there is no resource folder.
std::string ResourcePath(const std::string& relative);

// The built-in phantom definitions, by name ("n-wire": phantoms/n-wire.json), sorted.
std::string BuiltInPhantomDefinitionPath(const std::string& name);
std::string BuiltInPhantomDefinitionNames();  // "n-wire, three-wire"

}  // namespace uscal
