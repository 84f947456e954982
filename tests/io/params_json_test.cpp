#include "io/params_json.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace boidloop::io {
namespace {

TEST(ParamsJson, HoldsEveryKeyInTableOrderWithItsValue) {
  Params p;
  p.n_boids = 123;
  p.d_align = 0.1 + 0.2;
  p.start = Start::still;
  p.mass_profile = "1 + \"s\"";
  const nlohmann::json j = params_json(p);
  ASSERT_EQ(j.size(), key_specs().size());
  for (const KeySpec& s : key_specs()) {
    ASSERT_TRUE(j.contains(std::string(s.name))) << s.name;
    const nlohmann::json& v = j[std::string(s.name)];
    switch (s.type) {
      case KeyType::integer:
        EXPECT_TRUE(v.is_number_integer()) << s.name;
        EXPECT_EQ(v.get<double>(), s.get(p)) << s.name;
        break;
      case KeyType::real:
        EXPECT_TRUE(v.is_number_float()) << s.name;
        EXPECT_EQ(v.get<double>(), s.get(p)) << s.name;
        break;
      case KeyType::choice:
      case KeyType::text:
        EXPECT_EQ(v.get<std::string>(), get_text(p, s)) << s.name;
        break;
    }
  }
  EXPECT_EQ(j["mass_profile"], "1 + \"s\"");
  EXPECT_EQ(j["n_boids"], 123);
  EXPECT_EQ(j["d_align"].get<double>(), 0.1 + 0.2);
  EXPECT_EQ(j["start"], "still");
}

TEST(ParamsJson, KeysDescribeTheirRangesAndChoices) {
  const nlohmann::json keys = keys_json();
  ASSERT_EQ(keys.size(), key_specs().size());
  for (std::size_t i = 0; i < keys.size(); ++i) {
    const KeySpec& s = key_specs()[i];
    const nlohmann::json& k = keys[i];
    EXPECT_EQ(k["name"], s.name);
    EXPECT_EQ(k["table"], s.table);
    EXPECT_EQ(k["range"], describe_range(s));
    EXPECT_EQ(k["needs_reset"], s.needs_reset);
    EXPECT_EQ(k["default"], key_value_json(Params{}, s));
    if (s.type == KeyType::choice) {
      EXPECT_EQ(k["choices"].size(), choice_list(s).size()) << s.name;
      EXPECT_FALSE(k.contains("min")) << s.name;
    } else if (s.type == KeyType::text) {
      EXPECT_EQ(k["type"], "text") << s.name;
      EXPECT_EQ(k["max_length"], kMaxTextValue) << s.name;
      EXPECT_FALSE(k.contains("min")) << s.name;
    } else {
      // An open end is null, never a JSON number that cannot be infinite.
      EXPECT_EQ(k["max"].is_null(), !std::isfinite(s.max)) << s.name;
      EXPECT_EQ(k["min_inclusive"], s.min_inclusive) << s.name;
    }
  }
}

TEST(ParamsJson, TheSchemaRefusesUnknownTablesAndKeysAndBoundsEachKey) {
  const nlohmann::json schema = config_schema();
  EXPECT_EQ(schema["additionalProperties"], false);
  for (const std::string_view table : kParamTables)
    EXPECT_EQ(schema["properties"][std::string(table)]["additionalProperties"], false) << table;
  for (const KeySpec& s : key_specs()) {
    const nlohmann::json& k = schema["properties"][std::string(s.table)]["properties"][s.name];
    ASSERT_TRUE(k.is_object()) << s.name;
    if (s.type == KeyType::choice) {
      EXPECT_EQ(k["type"], "string");
      continue;
    }
    if (s.type == KeyType::text) {  // a string, or an array of one number per node
      ASSERT_EQ(k["oneOf"].size(), 2u) << s.name;
      EXPECT_EQ(k["oneOf"][0]["type"], "string");
      EXPECT_EQ(k["oneOf"][1]["type"], "array");
      continue;
    }
    EXPECT_EQ(k["type"], s.type == KeyType::integer ? "integer" : "number") << s.name;
    const char* lower = s.min_inclusive ? "minimum" : "exclusiveMinimum";
    ASSERT_TRUE(k.contains(lower)) << s.name;
    if (std::isfinite(s.min)) {
      EXPECT_EQ(k[lower].get<double>(), s.min) << s.name;
    }
    EXPECT_EQ(k.contains(s.max_inclusive ? "maximum" : "exclusiveMaximum"), std::isfinite(s.max))
        << s.name;
  }
}

TEST(ParamsJson, IntegerBoundsAreIntegers) {
  const KeySpec* n = find_key("n_boids");
  ASSERT_NE(n, nullptr);
  const nlohmann::json schema = config_schema();
  const nlohmann::json& k = schema["properties"]["model"]["properties"]["n_boids"];
  EXPECT_TRUE(k[n->min_inclusive ? "minimum" : "exclusiveMinimum"].is_number_integer());
}

}  // namespace
}  // namespace boidloop::io
