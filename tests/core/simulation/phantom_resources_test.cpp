// The phantom definitions shipped in resources/phantoms parse, and the three-wire one is the
// built-in definition.
#include <gtest/gtest.h>

#include "core/io/phantom_json.h"
#include "core/data/phantom_definition.h"

namespace uscal {
namespace {

TEST(PhantomResources, ThreeWireMatchesTheBuiltInDefinition) {
  const PhantomDefinition file =
      ReadPhantomDefinition(std::string(USCAL_SOURCE_DIR) + "/resources/phantoms/three-wire.json");
  const PhantomDefinition built_in = BuiltInThreeWirePhantom();
  EXPECT_EQ(file.name, built_in.name);
  ASSERT_EQ(file.wires.size(), built_in.wires.size());
  for (size_t i = 0; i < file.wires.size(); ++i) {
    EXPECT_EQ(file.wires[i].name, built_in.wires[i].name);
    EXPECT_EQ(file.wires[i].from, built_in.wires[i].from);
    EXPECT_EQ(file.wires[i].to, built_in.wires[i].to);
  }
}

TEST(PhantomResources, NWireParses) {
  const PhantomDefinition file =
      ReadPhantomDefinition(std::string(USCAL_SOURCE_DIR) + "/resources/phantoms/n-wire.json");
  EXPECT_EQ(file.name, "n-wire");
  EXPECT_EQ(file.wires.size(), 6u);
}

}  // namespace
}  // namespace uscal
