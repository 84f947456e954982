// The key table of core/params.cpp on every surface that reads a key: --set, a config file, a
// sweep file's [base.*], the TOML writer, `info --json` and `info --schema`. For every key, a
// value inside its range is taken and values just outside it are refused, each surface giving the
// same message (after its own location prefix). python/tests/test_params.py and
// web/tests/keys.test.js do the same for Python and the WebAssembly engine.

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cli/cli_test_support.hpp"
#include "core/number_text.hpp"
#include "core/params.hpp"
#include "core/params_toml.hpp"
#include "io/config.hpp"
#include "io/params_json.hpp"
#include "sweep/spec.hpp"

namespace boidloop::cli {
namespace {

using testing::CliTest;
using testing::contains;

// A value as TOML and the messages spell it: integers as integers, reals as their shortest text
// (no value used here reads differently as TOML integer and as real).
std::string text_of(const KeySpec& s, double v) {
  if (s.type == KeyType::integer) return std::to_string(static_cast<long long>(v));
  return shortest_text(v);
}

// A choice as TOML writes it (appended piece by piece: GCC 12 sees a false overlap in
// "\"" + std::string).
std::string quoted(std::string_view word) {
  std::string out(1, '"');
  out += word;
  out += '"';
  return out;
}

// The word inside quotes, as --set takes a choice, and the text itself, as --set takes a text
// key's (with the one escape used here, \u0009, turned into its tab).
std::string unquoted(const KeySpec& s, const std::string& value) {
  if (s.type == KeyType::choice) return value.substr(1, value.size() - 2);
  if (s.type != KeyType::text) return value;
  std::string text;  // built char by char: GCC 12 sees a false overlap in replace()
  for (std::size_t i = 1; i + 1 < value.size(); ++i) {
    if (value.compare(i, 6, "\\u0009") == 0) {
      text += '\t';
      i += 5;
    } else {
      text += value[i];
    }
  }
  return text;
}

// A value inside the key's range that differs from the default where the range allows, and
// passes the cross-key rules with every other key at its default.
std::string inside(const KeySpec& s) {
  if (s.type == KeyType::choice) return quoted(choice_text(s, 1));
  if (s.type == KeyType::text) return quoted("2 - s");
  if (s.type == KeyType::integer) {
    const double v = s.min + 1;
    return text_of(s, v == s.get(Params{}) ? v + 1 : v);
  }
  const double v = std::isfinite(s.max) ? 0.5 * (s.min + s.max) : s.min + 1;
  if (v != s.get(Params{})) return text_of(s, v);
  return text_of(s, std::isfinite(s.max) ? 0.5 * (v + s.max) : v + 1);
}

// Values just outside the range: below the lower end and above a finite upper end.
std::vector<std::string> outside(const KeySpec& s) {
  if (s.type == KeyType::choice) return {quoted("no_such_choice")};
  if (s.type == KeyType::text) return {quoted("2 -\\u0009s")};  // a control character
  const double step = s.type == KeyType::integer ? 1 : 0.5;
  std::vector<std::string> out{text_of(s, s.min_inclusive ? s.min - step : s.min)};
  if (std::isfinite(s.max)) out.push_back(text_of(s, s.max_inclusive ? s.max + step : s.max));
  return out;
}

std::string config_error(const std::string& text) {
  try {
    io::parse_config(text, "c.toml");
  } catch (const io::ConfigError& e) {
    return e.what();
  }
  return "";
}

std::string set_error(const std::string& assignment) {
  Params p;
  try {
    io::apply_override(p, assignment);
  } catch (const io::ConfigError& e) {
    return e.what();
  }
  return "";
}

std::string sweep_error(const std::string& text) {
  try {
    sweep::parse_sweep_spec(text, "s.toml");
  } catch (const io::ConfigError& e) {
    return e.what();
  }
  return "";
}

std::string table_text(const KeySpec& s, const std::string& value, const std::string& prefix) {
  return "[" + prefix + std::string(s.table) + "]\n" + std::string(s.name) + " = " + value + "\n";
}

TEST(ParamSurfaces, EveryKeyIsTakenInRangeAndRefusedOutsideWithOneMessage) {
  for (const KeySpec& s : key_specs()) {
    SCOPED_TRACE(std::string(s.name));
    const std::string name(s.name);
    const std::string good = inside(s);
    // The bare word form of --set for choices, as a user types it.
    const std::string bare = unquoted(s, good);

    Params from_set;
    io::apply_override(from_set, name + "=" + bare);
    const Params from_file = io::parse_config(table_text(s, good, ""), "c.toml");
    EXPECT_EQ(from_set, from_file);
    EXPECT_NE(get_text(from_file, s), get_text(Params{}, s)) << "the value is the default";
    // The writer's text reads back to the same Params, and spells the value as given (reals as
    // TOML floats).
    EXPECT_EQ(io::parse_config(params_toml(from_file), "written.toml"), from_file);
    const std::string written = s.type == KeyType::real ? toml_real(std::stod(good)) : good;
    EXPECT_TRUE(contains(params_toml(from_file), "\n" + name + " = " + written + " "));
    if (name != "seed") {  // a sweep sets each run's seed from [sweep] seed
      const sweep::SweepSpec spec = sweep::parse_sweep_spec(table_text(s, good, "base."), "s.toml");
      EXPECT_EQ(spec.base, from_file);
    } else {
      EXPECT_TRUE(contains(sweep_error(table_text(s, good, "base.")), "[sweep] seed"));
    }

    for (const std::string& bad : outside(s)) {
      SCOPED_TRACE(bad);
      const std::string message = range_error(s, bad);
      EXPECT_EQ(config_error(table_text(s, bad, "")), "c.toml:2: " + message);
      EXPECT_EQ(set_error(name + "=" + unquoted(s, bad)), "--set: " + message);
      if (name != "seed") {
        EXPECT_EQ(sweep_error(table_text(s, bad, "base.")),
                  "s.toml:2: [base." + std::string(s.table) + "] " + message);
      }
      if (s.type != KeyType::choice && s.type != KeyType::text) {
        Params p;
        EXPECT_EQ(set_number(p, name, std::stod(bad)).value_or(""), message);
      }
    }
  }
}

using ParamSurfacesCli = CliTest;

TEST_F(ParamSurfacesCli, InfoJsonAndSchemaDescribeEveryKeyAsTheTableDoes) {
  const auto json = run({"info", "--json"});
  ASSERT_EQ(json.exit_code, 0) << json;
  const auto schema_run = run({"info", "--schema"});
  ASSERT_EQ(schema_run.exit_code, 0) << schema_run;
  const nlohmann::json info = nlohmann::json::parse(json.out);
  const nlohmann::json schema = nlohmann::json::parse(schema_run.out);
  ASSERT_EQ(info["keys"].size(), key_specs().size());
  EXPECT_EQ(schema["additionalProperties"], false);
  std::size_t i = 0;
  for (const KeySpec& s : key_specs()) {
    SCOPED_TRACE(std::string(s.name));
    const std::string name(s.name);
    const nlohmann::json& k = info["keys"][i++];
    EXPECT_EQ(k["name"], name);  // in table order
    EXPECT_EQ(k["table"], std::string(s.table));
    EXPECT_EQ(k["range"], describe_range(s));
    EXPECT_EQ(k["needs_reset"], s.needs_reset);
    EXPECT_EQ(info["params"][name], k["default"]);
    const nlohmann::json& table = schema["properties"][std::string(s.table)];
    EXPECT_EQ(table["additionalProperties"], false);
    const nlohmann::json& prop = table["properties"][name];
    EXPECT_EQ(prop["default"], k["default"]);
    if (s.type == KeyType::choice) {
      EXPECT_EQ(prop["type"], "string");
      EXPECT_EQ(prop["enum"], k["choices"]);
      continue;
    }
    if (s.type == KeyType::text) {
      EXPECT_EQ(prop["oneOf"][0]["maxLength"], k["max_length"]);
      continue;
    }
    EXPECT_EQ(prop["type"], s.type == KeyType::integer ? "integer" : "number");
    const char* lower = s.min_inclusive ? "minimum" : "exclusiveMinimum";
    EXPECT_EQ(prop[lower].get<double>(), s.min);
    EXPECT_EQ(k["min"].get<double>(), s.min);
    if (std::isfinite(s.max)) {
      EXPECT_EQ(prop[s.max_inclusive ? "maximum" : "exclusiveMaximum"].get<double>(), s.max);
      EXPECT_EQ(k["max"].get<double>(), s.max);
    } else {
      EXPECT_FALSE(prop.contains("maximum"));
      EXPECT_TRUE(k["max"].is_null());
    }
  }
}

TEST_F(ParamSurfacesCli, InfoTakesEveryKeyInRangeAndRefusesItOutside) {
  for (const KeySpec& s : key_specs()) {
    SCOPED_TRACE(std::string(s.name));
    const std::string name(s.name);
    const std::string good = unquoted(s, inside(s));
    const auto ok = run({"info", "--json", "--set", name + "=" + good});
    ASSERT_EQ(ok.exit_code, 0) << ok;
    const nlohmann::json params = nlohmann::json::parse(ok.out)["params"];
    Params expected;
    io::apply_override(expected, name + "=" + good);
    EXPECT_EQ(params[name], io::key_value_json(expected, s));
    EXPECT_NE(params[name], io::key_value_json(Params{}, s));
    const std::string bad = outside(s).front();
    const auto refused = run({"info", "--set", name + "=" + unquoted(s, bad)});
    EXPECT_EQ(refused.exit_code, 2) << refused;
    EXPECT_TRUE(contains(refused.err, "--set: " + range_error(s, bad))) << refused;
  }
}

}  // namespace
}  // namespace boidloop::cli
