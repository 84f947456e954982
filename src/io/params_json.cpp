#include "io/params_json.hpp"

#include <cmath>

#include "core/params_toml.hpp"

namespace boidloop::io {

namespace {

std::string_view type_name(KeyType t) {
  switch (t) {
    case KeyType::integer:
      return "integer";
    case KeyType::real:
      return "real";
    case KeyType::choice:
      return "choice";
    case KeyType::text:
      return "text";
  }
  return "";
}

nlohmann::json choices_json(const KeySpec& spec) {
  nlohmann::json out = nlohmann::json::array();
  for (const std::string_view c : choice_list(spec)) out.push_back(std::string(c));
  return out;
}

// A bound as JSON: integers as integers, and no bound (null) where the range is open-ended.
nlohmann::json bound_json(const KeySpec& spec, double v) {
  if (!std::isfinite(v)) return nullptr;
  if (spec.type == KeyType::integer) return static_cast<long long>(v);
  return v;
}

nlohmann::json key_schema(const KeySpec& spec) {
  nlohmann::json k;
  const std::string symbol = symbol_with_unit(spec);
  k["description"] = (symbol.empty() ? "" : symbol + ": ") + meaning_with_equation(spec) + "; " +
                     describe_range(spec);
  k["default"] = key_value_json(Params{}, spec);
  if (spec.type == KeyType::choice) {
    k["type"] = "string";
    k["enum"] = choices_json(spec);
    return k;
  }
  if (spec.type == KeyType::text) {  // a string, or one number per node
    k["oneOf"] = {{{"type", "string"}, {"maxLength", kMaxTextValue}},
                  {{"type", "array"}, {"items", {{"type", "number"}}}, {"minItems", 1}}};
    return k;
  }
  k["type"] = spec.type == KeyType::integer ? "integer" : "number";
  k[spec.min_inclusive ? "minimum" : "exclusiveMinimum"] = bound_json(spec, spec.min);
  if (std::isfinite(spec.max))
    k[spec.max_inclusive ? "maximum" : "exclusiveMaximum"] = bound_json(spec, spec.max);
  return k;
}

}  // namespace

nlohmann::json key_value_json(const Params& p, const KeySpec& spec) {
  switch (spec.type) {
    case KeyType::integer:
      return static_cast<long long>(spec.get(p));
    case KeyType::choice:
    case KeyType::text:
      return get_text(p, spec);
    case KeyType::real:
      break;
  }
  return spec.get(p);
}

nlohmann::json params_json(const Params& p) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& spec : key_specs()) j[std::string(spec.name)] = key_value_json(p, spec);
  return j;
}

nlohmann::json keys_json() {
  nlohmann::json out = nlohmann::json::array();
  for (const KeySpec& spec : key_specs()) {
    nlohmann::json k;
    k["name"] = spec.name;
    k["table"] = spec.table;
    k["symbol"] = spec.symbol;
    k["unit"] = spec.unit;
    k["meaning"] = spec.meaning;
    k["equation"] = spec.equation;
    k["type"] = type_name(spec.type);
    k["default"] = key_value_json(Params{}, spec);
    k["range"] = describe_range(spec);
    if (spec.type == KeyType::choice) {
      k["choices"] = choices_json(spec);
    } else if (spec.type == KeyType::text) {
      k["max_length"] = kMaxTextValue;
    } else {
      k["min"] = bound_json(spec, spec.min);
      k["max"] = bound_json(spec, spec.max);
      k["min_inclusive"] = spec.min_inclusive;
      k["max_inclusive"] = spec.max_inclusive;
    }
    k["needs_reset"] = spec.needs_reset;
    out.push_back(std::move(k));
  }
  return out;
}

nlohmann::json config_schema() {
  nlohmann::json schema;
  schema["$schema"] = "https://json-schema.org/draft/2020-12/schema";
  schema["title"] = "boidloop config file";
  schema["description"] =
      "The [model], [run] and [analysis] tables of a boidloop config, in the paper's "
      "dimensionless units (R = v0 = M_boids = 1). Written by `boidloop info --schema`.";
  schema["type"] = "object";
  schema["additionalProperties"] = false;
  nlohmann::json tables = nlohmann::json::object();
  for (const std::string_view table : kParamTables) {
    nlohmann::json t;
    t["type"] = "object";
    t["additionalProperties"] = false;
    t["properties"] = nlohmann::json::object();
    for (const KeySpec& spec : key_specs())
      if (spec.table == table) t["properties"][std::string(spec.name)] = key_schema(spec);
    tables[std::string(table)] = std::move(t);
  }
  schema["properties"] = std::move(tables);
  return schema;
}

}  // namespace boidloop::io
