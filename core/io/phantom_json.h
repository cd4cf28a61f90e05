#pragma once
// The phantom definition JSON (formats.md 2.3): wires in the Phantom frame, in mm, and
// optionally its N patterns ("patterns": [[3 wire names], ...]) and landmarks. The readers take a
// PLUS device-set configuration as well (its <PhantomDefinition>, core/io/plus_config.h).
#include <string>
#include <string_view>

#include "core/data/phantom_definition.h"

namespace uscal {

// Throws InputError naming the file and the key (e.g. "wires[2].from") on malformed JSON,
// missing keys, wrong types, units other than mm, duplicate wire names, a wire of zero length or
// a pattern that is not an N.
PhantomDefinition ReadPhantomDefinition(const std::string& path);
PhantomDefinition ParsePhantomDefinition(std::string_view text, const std::string& path);

// Atomic.
void WritePhantomDefinition(const PhantomDefinition& phantom, const std::string& path);
std::string PhantomDefinitionText(const PhantomDefinition& phantom, const std::string& path);

}  // namespace uscal
