// boidloop.Params: the config keys of core/params.hpp as keyword arguments and attributes. Every
// check is the C++ one (set_number, set_choice, validate), so Python and config files give the
// same messages.

#include <pybind11/operators.h>
#include <pybind11/stl.h>

#include <string>

#include "bindings.hpp"
#include "core/model.hpp"
#include "core/params_toml.hpp"
#include "io/config.hpp"
#include "io/loop_profile.hpp"

namespace boidloop::python {

namespace {

// ParamsTypeError, made by bind_params; the module keeps it alive.
PyObject* params_type_error = nullptr;

// An unknown key or a value of the wrong type: a TypeError, as Python's own error for a bad
// keyword argument, and a ValueError, as every other bad parameter.
[[noreturn]] void throw_type_error(const std::string& msg) {
  PyErr_SetString(params_type_error, msg.c_str());
  throw py::error_already_set();
}

[[noreturn]] void unknown_key(const std::string& name) {
  std::string msg = "unknown key '" + name + "'";
  const std::string near = io::suggest_key(name);
  if (!near.empty()) msg += ": did you mean '" + near + "'?";
  msg += " (boidloop.Params.keys() lists every key)";
  throw_type_error(msg);
}

// The key's value as the Python type a config file would give it.
py::object get_key(const Params& p, const KeySpec& spec) {
  if (spec.type == KeyType::choice || spec.type == KeyType::text) return py::str(get_text(p, spec));
  // Every integer range ends below 2^53, so the double holds the integer exactly.
  if (spec.type == KeyType::integer) return py::int_(static_cast<long long>(spec.get(p)));
  return py::float_(spec.get(p));
}

std::string describe_value(const py::handle& value) {
  return py::str(py::repr(value)).cast<std::string>() + " (" +
         py::str(py::type::of(value).attr("__name__")).cast<std::string>() + ")";
}

// The value as a double; an int too large for one is out of every range.
double to_double(const std::string& name, const KeySpec& spec, const py::handle& value) {
  try {
    return value.cast<double>();
  } catch (const py::cast_error&) {
    throw py::value_error(name + " = " + py::str(value).cast<std::string>() + ": must be " +
                          describe_range(spec));
  }
}

py::dict to_dict(const Params& p) {
  py::dict d;
  for (const KeySpec& s : key_specs()) d[py::str(std::string(s.name))] = get_key(p, s);
  return d;
}

// "Params(n_boids=200, d_align=0.5)": the keys that differ from the defaults.
std::string repr(const Params& p) {
  const Params defaults;
  std::string out = "Params(";
  bool first = true;
  for (const KeySpec& s : key_specs()) {
    if (get_text(p, s.name) == get_text(defaults, s.name)) continue;
    if (!first) out += ", ";
    first = false;
    out += std::string(s.name) + "=";
    out += s.type == KeyType::choice || s.type == KeyType::text
               ? py::repr(py::str(get_text(p, s.name))).cast<std::string>()
               : get_text(p, s.name);
  }
  return out + ")";
}

py::dict key_table() {
  py::dict d;
  for (const KeySpec& s : key_specs()) {
    py::dict row;
    row["table"] = std::string(s.table);
    row["symbol"] = std::string(s.symbol);
    row["unit"] = std::string(s.unit);
    row["meaning"] = std::string(s.meaning);
    row["equation"] = std::string(s.equation);
    row["type"] = s.type == KeyType::integer ? "int" : s.type == KeyType::real ? "float" : "str";
    row["range"] = describe_range(s);
    row["default"] = get_key(Params{}, s);
    if (s.type == KeyType::choice) {
      py::list choices;
      for (const std::string_view c : choice_list(s)) choices.append(std::string(c));
      row["choices"] = choices;
    } else if (s.type == KeyType::text) {
      row["max_length"] = kMaxTextValue;
    } else {
      row["min"] = s.min;
      row["max"] = s.max;
      row["min_inclusive"] = s.min_inclusive;
      row["max_inclusive"] = s.max_inclusive;
    }
    row["needs_reset"] = s.needs_reset;
    d[py::str(std::string(s.name))] = row;
  }
  return d;
}

// Every constraint of core/model.hpp's check(), as `boidloop info` lists them.
py::list constraints(const Params& p) {
  py::list out;
  for (const Constraint& c : check(p, io::loop_profile(p))) {
    py::dict row;
    row["id"] = c.id;
    row["description"] = c.description;
    row["value"] = c.value;
    row["limit"] = c.limit;
    row["upper"] = c.upper;
    row["severity"] = c.severity == Severity::hard ? "hard" : "soft";
    row["ok"] = c.ok;
    out.append(row);
  }
  return out;
}

}  // namespace

void set_key(Params& p, const std::string& name, const py::handle& value) {
  const KeySpec* spec = find_key(name);
  if (spec == nullptr) unknown_key(name);
  std::optional<std::string> err;
  // bool is an int in Python; no key is a flag, so True is a mistake, not 1.
  const bool is_bool = py::isinstance<py::bool_>(value);
  if (spec->type == KeyType::choice) {
    if (!py::isinstance<py::str>(value))
      throw_type_error(name + " = " + describe_value(value) + ": must be " + describe_range(*spec) +
                       " (a str)");
    err = set_choice(p, name, value.cast<std::string>());
  } else if (spec->type == KeyType::text) {
    // A profile: an expression in s as a str, or one factor per node as a sequence of numbers.
    if (py::isinstance<py::str>(value)) {
      err = set_text(p, name, value.cast<std::string>());
    } else if (!is_bool && py::isinstance<py::sequence>(value) && py::len(value) > 0) {
      std::vector<double> factors;
      for (const py::handle x : value) factors.push_back(to_double(name, *spec, x));
      err = set_text(p, name, io::profile_list_text(factors));
    } else {
      throw_type_error(name + " = " + describe_value(value) + ": must be " + describe_range(*spec) +
                       " (a str) or a sequence of numbers");
    }
  } else if (spec->type == KeyType::integer) {
    // An int, or what has __index__ (numpy.int64 from numpy.arange); never 200.0.
    if (is_bool || !PyIndex_Check(value.ptr()))
      throw_type_error(name + " = " + describe_value(value) + ": must be " + describe_range(*spec));
    const auto exact = py::reinterpret_steal<py::object>(PyNumber_Index(value.ptr()));
    if (!exact) throw py::error_already_set();
    // Through a double: every integer range ends below 2^53, where doubles hold every integer,
    // and an int too large to be exact rounds to a double that is still out of range.
    err = set_number(p, name, to_double(name, *spec, exact));
  } else {
    if (is_bool || !(py::isinstance<py::float_>(value) || py::isinstance<py::int_>(value) ||
                     py::hasattr(value, "__float__")))
      throw_type_error(name + " = " + describe_value(value) + ": must be " + describe_range(*spec) +
                       " (a float)");
    err = set_number(p, name, to_double(name, *spec, value));
  }
  if (err) throw py::value_error(*err);
}

Params params_from_kwargs(const py::kwargs& kwargs, Params base) {
  for (const auto& [key, value] : kwargs) set_key(base, key.cast<std::string>(), value);
  if (auto err = validate(base)) throw py::value_error(*err);
  return base;
}

void bind_params(py::module_& m) {
  py::tuple bases = py::make_tuple(py::handle(PyExc_TypeError), py::handle(PyExc_ValueError));
  params_type_error = PyErr_NewExceptionWithDoc(
      "boidloop.ParamsTypeError",
      "An unknown key, or a value of the wrong type for its key: both a TypeError and a "
      "ValueError.",
      bases.ptr(), nullptr);
  if (params_type_error == nullptr) throw py::error_already_set();
  m.attr("ParamsTypeError") = py::handle(params_type_error);
  py::class_<Params> cls(m, "Params",
                         "Every input of the model (Table I, the [run] and [analysis] keys), in "
                         "the paper's dimensionless units R = v0 = M_boids = 1.\n\n"
                         "Params(**keys): the defaults with the given keys replaced, e.g. "
                         "Params(n_boids=200, d_align=0.5). A value out of range raises ValueError "
                         "with the key, the value and the range; an unknown key (naming the "
                         "closest one) or a value of the wrong type raises ParamsTypeError, both "
                         "a TypeError and a ValueError. Params.keys() describes every key.");
  cls.def(py::init([](const py::kwargs& kwargs) { return params_from_kwargs(kwargs); }));
  for (const KeySpec& s : key_specs()) {
    const std::string name(s.name);
    const std::string symbol = symbol_with_unit(s);
    const std::string doc =
        meaning_with_equation(s) + ".\n\n" +
        (symbol.empty() ? std::string() : "Paper symbol and unit: " + symbol + ". ") +
        "Allowed: " + describe_range(s) + ". Default: " + get_text(Params{}, s) +
        ". Config table: [" + std::string(s.table) + "]." +
        (s.needs_reset ? " Fixes the start: set before a run." : "");
    cls.def_property(
        name.c_str(), [spec = &s](const Params& p) { return get_key(p, *spec); },
        // One key at a time, then the cross-key rules, so a Params object is always valid.
        [name](Params& p, const py::handle& value) {
          Params changed = p;
          set_key(changed, name, value);
          if (auto err = validate(changed)) throw py::value_error(*err);
          p = changed;
        },
        doc.c_str());
  }
  cls.def("to_dict", &to_dict, "Every key and its value, in config-file order.");
  cls.def(
      "to_toml", [](const Params& p) { return params_toml(p); },
      "The config file of these parameters (what `boidloop run` writes as config.toml); "
      "Params.from_toml reads it back exactly.");
  cls.def(
      "replace",
      [](const Params& p, const py::kwargs& kwargs) { return params_from_kwargs(kwargs, p); },
      "A copy with the given keys replaced, checked like Params(**keys).");
  cls.def_static(
      "from_file", [](const std::string& path) { return io::load_config(path); }, py::arg("path"),
      "Reads a TOML config file (as `boidloop run CONFIG`); ConfigError (a ValueError) names the "
      "file, line, key, value and range.");
  cls.def_static(
      "from_toml",
      [](const std::string& text, const std::string& source) {
        return io::parse_config(text, source);
      },
      py::arg("text"), py::arg("source") = "<string>", "Parses config text (see from_file).");
  cls.def("constraints", &constraints,
          "The constraints of the Appendix (A3-A10) and the stability limits of the integrator, "
          "as `boidloop info` lists them: dicts with id, description, value, limit, upper (value "
          "must be < limit; else >=), severity ('hard': Simulation refuses unless "
          "allow_unstable=True; 'soft': a constraint of the paper) and ok.");
  cls.def_static(
      "keys", &key_table,
      "Every key: its table, paper symbol, unit, meaning, equation, Python type, allowed "
      "range, default and whether it fixes the start (needs_reset).");
  cls.def("__repr__", &repr);
  cls.def(py::self == py::self);
  cls.def("__copy__", [](const Params& p) { return p; });
  cls.def("__deepcopy__", [](const Params& p, const py::dict&) { return p; });
  // Pickled through its config text: boidloop/__init__.py sets __reduce__.
}

}  // namespace boidloop::python
