#include "core/io/phantom_json.h"

#include <gtest/gtest.h>

#include "tests/core/io/io_test_support.h"
#include "tests/test_support.h"

namespace uscal {
namespace {

using testing::ExpectInputError;

TEST(PhantomJsonTest, BuiltInThreeWirePhantomRoundTrips) {
  const std::string path = testing::TempDir("PhantomJsonRoundTrip") + "/three.json";
  const PhantomDefinition phantom = BuiltInThreeWirePhantom();
  WritePhantomDefinition(phantom, path);
  const PhantomDefinition read = ReadPhantomDefinition(path);
  EXPECT_EQ(read.name, "three-wire");
  EXPECT_EQ(read.units, "mm");
  ASSERT_EQ(read.wires.size(), 3u);
  for (size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(read.wires[i].name, phantom.wires[i].name);
    EXPECT_TRUE(read.wires[i].from == phantom.wires[i].from);
    EXPECT_TRUE(read.wires[i].to == phantom.wires[i].to);
  }
}

TEST(PhantomJsonTest, ReadsTheExampleOfTheContract) {
  const PhantomDefinition phantom = ParsePhantomDefinition(
      R"({ "name": "three-wire", "units": "mm",
           "wires": [ {"name": "x", "from": [0,0,0], "to": [100,0,0]},
                      {"name": "y", "from": [0,0,0], "to": [0,100.5,0]} ] })",
      "mem.json");
  ASSERT_EQ(phantom.wires.size(), 2u);
  EXPECT_EQ(phantom.wires[1].to.y(), 100.5);
  ASSERT_NE(phantom.FindWire("x"), nullptr);
}

TEST(PhantomJsonTest, BadInputNamesTheKey) {
  const std::string path = testing::TempDir("PhantomJsonBad") + "/bad.json";
  auto rejected = [&](const std::string& text, const std::string& words) {
    testing::WriteBytes(path, text);
    ExpectInputError([&] { ReadPhantomDefinition(path); }, path, words);
  };
  const std::string wire = R"({"name": "x", "from": [0,0,0], "to": [1,0,0]})";
  rejected(R"({"wires": [)" + wire + "]}", "missing key name");
  rejected(R"({"name": "p"})", "missing key wires");
  rejected(R"({"name": "p", "wires": []})", "wires: expected a non-empty list");
  rejected(R"({"name": "p", "wires": [{"name": "x", "to": [1,0,0]}]})", "missing key wires[0].from");
  rejected(R"({"name": "p", "wires": [{"name": "x", "from": [0,0], "to": [1,0,0]}]})",
           "wires[0].from: expected 3 numbers");
  rejected(R"({"name": "p", "wires": [{"name": "x", "from": [0,"a",0], "to": [1,0,0]}]})",
           "wires[0].from: expected 3 numbers");
  rejected(R"({"name": 5, "wires": [)" + wire + "]}", "name: expected a string");
  rejected(R"({"name": "p", "units": "inch", "wires": [)" + wire + "]}", "units: 'inch' is not supported");
  rejected(R"({"name": "p", "wires": [)" + wire + "," + wire + "]}", "wires[1].name: wire 'x' given twice");
  rejected(R"({"name": "p", "wires": [{"name": "x", "from": [1,0,0], "to": [1,0,0]}]})", "equals from");
  rejected(R"({"name": "p", "wires": [)" + wire.substr(0, 20), "not valid JSON");
  rejected("{\n\"name\": \"p\",\n\"wires\": [1 2]}", ":3: not valid JSON");
  rejected("[1, 2]", "expected a JSON object");
  rejected("", "not valid JSON");
}

}  // namespace
}  // namespace uscal
