#include "sweep/spec.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>

#include <toml++/toml.h>

#include "io/config.hpp"
#include "io/config_value.hpp"
#include "io/suggest.hpp"
#include "io/text_file.hpp"
#include "io/toml_text.hpp"

namespace boidloop::sweep {

namespace {

namespace fs = std::filesystem;
using io::ConfigError;

constexpr std::array<std::string_view, 4> kTables{"sweep", "base", "vary", "derived"};
constexpr std::array<std::string_view, 9> kSweepKeys{"name", "replicas",       "starts",
                                                     "seed", "trajectories",   "combine",
                                                     "base", "allow_unstable", "refine"};
constexpr auto& kBaseTables = kParamTables;
constexpr std::array<std::string_view, 4> kVaryForms{"values", "first", "log", "linear"};
// More values than this in one key, or runs in one sweep, is a typo, not a sweep.
constexpr double kMaxCount = 1e6;
constexpr double kMaxRuns = 1e7;

std::string str(std::string_view s) {
  return std::string(s);
}

// "; did you mean 'x'?" for the candidate nearest `name`, or "".
template <class Range>
std::string did_you_mean(std::string_view name, const Range& candidates) {
  const std::string best = io::closest_name(name, candidates);
  return best.empty() ? "" : "; did you mean '" + best + "'?";
}

std::string key_suggestion(std::string_view name) {
  const std::string s = io::suggest_key(name);
  return s.empty() ? "" : "; did you mean '" + s + "'?";
}

// Reads a sweep file's pieces, each error prefixed "source:line: ".
class SpecReader {
 public:
  explicit SpecReader(const std::string& source) : source_(source) {}

  [[noreturn]] void fail(std::uint32_t line, const std::string& what) const {
    throw ConfigError(at(line) + ": " + what);
  }

  std::string at(std::uint32_t line) const {
    return line == 0 ? source_ : source_ + ":" + std::to_string(line);
  }

  static std::uint32_t line_of(const toml::node& n) { return n.source().begin.line; }
  static std::uint32_t line_of(const toml::key& k) { return k.source().begin.line; }

  // The entries of `t` in file order (toml++ keeps tables sorted by name).
  static std::vector<std::pair<const toml::key*, const toml::node*>> ordered(const toml::table& t) {
    std::vector<std::pair<const toml::key*, const toml::node*>> out;
    for (auto&& [k, v] : t) out.emplace_back(&k, &v);
    std::stable_sort(out.begin(), out.end(), [](const auto& a, const auto& b) {
      const auto& pa = a.first->source().begin;
      const auto& pb = b.first->source().begin;
      return pa.line != pb.line ? pa.line < pb.line : pa.column < pb.column;
    });
    return out;
  }

  const toml::table& table(const toml::key& k, const toml::node& v, const std::string& name) const {
    const toml::table* t = v.as_table();
    if (t == nullptr) fail(line_of(k), "'" + name + "' must be a table, written [" + name + "]");
    return *t;
  }

  // A number that must be a whole count in [1, kMaxCount].
  int count(const std::string& what, const toml::node& n) const {
    const auto* i = n.as_integer();
    if (i == nullptr)
      fail(line_of(n), what + " = " + io::show_value(n) + ": must be an integer >= 1");
    if (i->get() < 1 || static_cast<double>(i->get()) > kMaxCount)
      fail(line_of(n), what + " = " + io::show_value(n) + ": must be an integer in [1, 1000000]");
    return static_cast<int>(i->get());
  }

  // [sweep] starts: a list of distinct spellings of the `start` key, as their indices.
  std::vector<int> starts(const std::string& what, const toml::node& n) const {
    const toml::array* a = n.as_array();
    const std::string_view choices = find_key("start")->choices;
    const std::string allowed = " (the starts are " + str(choices) + ")";
    if (a == nullptr || a->empty())
      fail(line_of(n), what + " = " + io::show_value(n) +
                           ": must be a non-empty list of starts, e.g. [\"rotating\", \"still\"]");
    std::vector<int> out;
    for (const toml::node& e : *a) {
      Params p;
      const auto* text = e.as_string();
      if (text == nullptr || set_choice(p, "start", text->get()))
        fail(line_of(e), what + " holds " + io::show_value(e) + ": not a start" + allowed);
      const int index = static_cast<int>(get_number(p, "start"));
      if (std::find(out.begin(), out.end(), index) != out.end())
        fail(line_of(e), what + " holds " + io::show_value(e) + " twice");
      out.push_back(index);
    }
    return out;
  }

  // [sweep] refine = { key = "KEY", until_factor = F }; the key is checked against [vary] later.
  RefineSpec refine(const std::string& what, const toml::node& n) const {
    const toml::table* t = n.as_table();
    const std::string form = " (refine = { key = \"d_align\", until_factor = 1.25 })";
    if (t == nullptr)
      fail(line_of(n), what + " = " + io::show_value(n) + ": must be a table" + form);
    RefineSpec r;
    for (const auto& [k, v] : ordered(*t)) {
      const std::string name = str(k->str());
      if (name == "key") {
        if (!v->is_string())
          fail(line_of(*v), what + ".key = " + io::show_value(*v) + ": must be a key's name");
        r.key = v->as_string()->get();
      } else if (name == "until_factor") {
        r.until_factor = real(what + ".until_factor", *v);
        if (!(r.until_factor > 1) || r.until_factor > 1e6)
          fail(line_of(*v), what + ".until_factor = " + io::show_value(*v) +
                                ": must be a factor in (1, 1000000]");
      } else {
        fail(line_of(*k), "unknown key '" + name + "' in " + what + form);
      }
    }
    if (r.key.empty()) fail(line_of(n), what + " has no key" + form);
    return r;
  }

  // The refined key is varied, positive (bisection is in log), and its rows are the other keys'
  // combinations.
  void check_refine(const SweepSpec& s) const {
    if (!s.refine.on()) return;
    const std::string what = "[sweep] refine.key = \"" + s.refine.key + "\"";
    const auto it = std::find_if(s.vary.begin(), s.vary.end(),
                                 [&](const VariedKey& v) { return v.key == s.refine.key; });
    if (it == s.vary.end()) fail(s.refine_line, what + ": not a [vary] key");
    const KeyType type = find_key(s.refine.key)->type;
    if (type == KeyType::choice || type == KeyType::text)
      fail(s.refine_line, what + ": a " + (type == KeyType::choice ? "choice" : "text") +
                              " key has nothing between its values");
    for (const double v : it->values)
      if (!(v > 0))
        fail(it->line, "[vary." + s.refine.key + "] holds " + io::show_real(v) +
                           ": refinement bisects in log and needs values > 0");
    if (s.combine == Combine::zip && s.vary.size() > 1)
      fail(s.refine_line, what +
                              ": refinement needs combine = \"product\" (rows of the other "
                              "keys' combinations)");
  }

  double real(const std::string& what, const toml::node& n) const {
    double x = 0;
    if (const auto* f = n.as_floating_point())
      x = f->get();
    else if (const auto* i = n.as_integer())
      x = static_cast<double>(i->get());
    else
      fail(line_of(n), what + " = " + io::show_value(n) + ": wrong type, expected a number");
    if (!std::isfinite(x)) fail(line_of(n), what + " = " + io::show_value(n) + ": must be finite");
    return x;
  }

  void read_sweep_table(const toml::table& t, SweepSpec& s, std::string& base_path) const {
    for (const auto& [k, v] : ordered(t)) {
      const std::string key = str(k->str());
      const std::string what = "[sweep] " + key;
      const std::uint32_t line = line_of(*k);
      auto wrong = [&](const std::string& expected) {
        fail(line, what + " = " + io::show_value(*v) + ": wrong type, expected " + expected);
      };
      if (key == "name") {
        if (!v->is_string()) wrong("a string");
        s.name = v->as_string()->get();
      } else if (key == "replicas") {
        if (!v->is_integer()) wrong("an integer >= 1");
        s.replicas = count(what, *v);
      } else if (key == "starts") {
        s.starts = starts(what, *v);
      } else if (key == "refine") {
        s.refine = refine(what, *v);
        s.refine_line = line;
      } else if (key == "seed") {
        const auto* i = v->as_integer();
        if (i == nullptr) wrong("an integer");
        if (i->get() < 0 || static_cast<double>(i->get()) > 9007199254740991.0)
          fail(line,
               what + " = " + io::show_value(*v) + ": must be an integer in [0, 9007199254740991]");
        s.seed = static_cast<std::uint64_t>(i->get());
      } else if (key == "trajectories") {
        if (!v->is_boolean()) wrong("true or false");
        s.trajectories = v->as_boolean()->get();
      } else if (key == "allow_unstable") {
        if (!v->is_boolean()) wrong("true or false");
        s.allow_unstable = v->as_boolean()->get();
      } else if (key == "combine") {
        const auto* c = v->as_string();
        if (c == nullptr || (c->get() != "product" && c->get() != "zip"))
          fail(line, what + " = " + io::show_value(*v) + ": must be \"product\" or \"zip\"");
        s.combine = c->get() == "zip" ? Combine::zip : Combine::product;
      } else if (key == "base") {
        if (!v->is_string()) wrong("a string (a config file, relative to the sweep file)");
        base_path = v->as_string()->get();
      } else {
        fail(line, "unknown key '" + key + "' in [sweep]" + did_you_mean(key, kSweepKeys) +
                       " (the keys are name, replicas, starts, seed, trajectories, combine, base, "
                       "allow_unstable and refine)");
      }
    }
  }

  // Sets `spec`'s key from a TOML value, as a config file would, with the config file's message.
  void assign(Params& p, const KeySpec& spec, const toml::node& n, const std::string& where) const {
    if (auto err = io::assign_value(p, spec, n)) fail(line_of(n), where + *err);
  }

  void read_base(const toml::key& bk, const toml::node& bv, SweepSpec& s) const {
    const toml::table& base = table(bk, bv, "base");
    for (const auto& [tk, tv] : ordered(base)) {
      const std::string tname = str(tk->str());
      if (std::find(kBaseTables.begin(), kBaseTables.end(), tname) == kBaseTables.end())
        fail(line_of(*tk), "unknown table [base." + tname + "]" + did_you_mean(tname, kBaseTables) +
                               " (the tables are [base.model], [base.run] and [base.analysis])");
      const toml::table& t = table(*tk, *tv, "base." + tname);
      for (const auto& [k, v] : ordered(t)) {
        const std::string key = str(k->str());
        const std::string what = "[base." + tname + "] " + key;
        const KeySpec* spec = find_key(key);
        if (spec == nullptr)
          fail(line_of(*k),
               "unknown key '" + key + "' in [base." + tname + "]" + key_suggestion(key));
        if (spec->table != tname)
          fail(line_of(*k), "key '" + key + "' belongs in [base." + str(spec->table) +
                                "], not [base." + tname + "]");
        if (key == "seed")
          fail(line_of(*k), what + ": a sweep sets each run's seed from [sweep] seed (see " +
                                "docs/sweeps.md); write seed = N in [sweep]");
        if (key == "start" && !s.starts.empty())
          fail(line_of(*k), what + ": [sweep] starts sets the start of every run");
        assign(s.base, *spec, *v, "[base." + tname + "] ");
        s.base_lines[key] = line_of(*k);
      }
    }
  }

  // The values of a geometric, log or linear form, rounded for integer keys.
  std::vector<double> grid(const std::string& what, const toml::table& t, const KeySpec& spec,
                           std::string_view form, std::uint32_t line) const {
    std::vector<double> out;
    if (form == "first") {
      for (const auto& [k, v] : t) {
        const std::string_view name = k.str();
        if (name != "first" && name != "factor" && name != "count")
          fail(line_of(k),
               "unknown key '" + str(name) + "' in " + what +
                   did_you_mean(name, std::array<std::string_view, 3>{"first", "factor", "count"}) +
                   " (a geometric series has first, factor and count)");
      }
      for (const char* need : {"factor", "count"})
        if (!t.contains(need))
          fail(line, what + ": a geometric series needs first, factor and count; '" + need +
                         "' is missing");
      const double first = real(what + " first", *t.get("first"));
      const double factor = real(what + " factor", *t.get("factor"));
      const int n = count(what + " count", *t.get("count"));
      if (factor <= 0)
        fail(line_of(*t.get("factor")),
             what + " factor = " + io::show_value(*t.get("factor")) + ": must be > 0");
      for (int i = 0; i < n; ++i) out.push_back(first * std::pow(factor, i));
    } else {
      const toml::node* node = t.get(form);
      const toml::table* g = node->as_table();
      if (g == nullptr)
        fail(line_of(*node), what + " " + str(form) + " = " + io::show_value(*node) +
                                 ": must be a table { min = ..., max = ..., count = ... }");
      for (const auto& [k, v] : *g) {
        const std::string_view name = k.str();
        if (name != "min" && name != "max" && name != "count")
          fail(line_of(k),
               "unknown key '" + str(name) + "' in " + what + " " + str(form) +
                   did_you_mean(name, std::array<std::string_view, 3>{"min", "max", "count"}) +
                   " (a grid has min, max and count)");
      }
      for (const char* need : {"min", "max", "count"})
        if (!g->contains(need))
          fail(line_of(*node), what + " " + str(form) + ": '" + need +
                                   "' is missing (a grid has min, max and count)");
      const std::string w = what + " " + str(form);
      const double lo = real(w + ".min", *g->get("min"));
      const double hi = real(w + ".max", *g->get("max"));
      const int n = count(w + ".count", *g->get("count"));
      if (lo > hi)
        fail(line_of(*node), w + ": min = " + io::show_real(lo) + " > max = " + io::show_real(hi) +
                                 ": min must be <= max");
      const bool log = form == "log";
      if (log && lo <= 0)
        fail(line_of(*node), w + ".min = " + io::show_real(lo) + ": a log grid needs min > 0");
      for (int i = 0; i < n; ++i) {
        const double f = n == 1 ? 0.0 : static_cast<double>(i) / (n - 1);
        double v = log ? lo * std::pow(hi / lo, f) : lo + (hi - lo) * f;
        if (i == n - 1 && n > 1) v = hi;  // both ends exactly
        out.push_back(v);
      }
    }
    if (spec.type == KeyType::integer)
      for (double& v : out) v = std::round(v);
    return out;
  }

  // A text key's list: each value a string or a list of numbers, as [base.*] takes it; whether a
  // profile evaluates on the point's loop is checked point by point.
  std::vector<std::string> texts(const std::string& what, const toml::node& node,
                                 const KeySpec& spec) const {
    const toml::array* a = node.as_array();
    if (a == nullptr || a->empty())
      fail(line_of(node), what + " values = " + io::show_value(node) +
                              ": must be a non-empty list of texts, e.g. [\"1\", \"s\"]");
    if (static_cast<double>(a->size()) > kMaxCount)
      fail(line_of(node), what + " values: more than 1000000 values");
    std::vector<std::string> out;
    for (const toml::node& v : *a) {
      Params scratch;
      assign(scratch, spec, v, what + " value: ");
      out.push_back(spec.get_string(scratch));
    }
    return out;
  }

  // A list form: numbers (integers for integer keys) or, for a choice key, its spellings.
  std::vector<double> list(const std::string& what, const toml::node& node,
                           const KeySpec& spec) const {
    const toml::array* a = node.as_array();
    if (a == nullptr)
      fail(line_of(node),
           what + " values = " + io::show_value(node) + ": must be a list, e.g. [1, 2, 3]");
    if (a->empty()) fail(line_of(node), what + " values = []: the list is empty");
    if (static_cast<double>(a->size()) > kMaxCount)
      fail(line_of(node), what + " values: more than 1000000 values");
    std::vector<double> out;
    for (const toml::node& v : *a) {
      Params scratch;
      assign(scratch, spec, v, what + " value: ");
      out.push_back(get_number(scratch, spec.name));
    }
    return out;
  }

  void read_vary(const toml::key& vk, const toml::node& vv, SweepSpec& s) const {
    const toml::table& vary = table(vk, vv, "vary");
    for (const auto& [k, v] : ordered(vary)) {
      const std::string key = str(k->str());
      const std::string what = "[vary." + key + "]";
      const std::uint32_t line = line_of(*k);
      const KeySpec* spec = find_key(key);
      if (spec == nullptr) fail(line, "unknown key '" + key + "' in [vary]" + key_suggestion(key));
      if (key == "seed")
        fail(line, what +
                       ": seeds are derived per run from [sweep] seed; use [sweep] replicas "
                       "for several seeds per point");
      if (key == "start" && !s.starts.empty())
        fail(line, what + ": [sweep] starts sets the start of every run; vary one or the other");
      const toml::table* t = v->as_table();
      if (t == nullptr)
        fail(line, "[vary] " + key + " = " + io::show_value(*v) + ": must be a table, e.g. " +
                       what + " values = [...]");
      std::vector<std::string_view> forms;
      for (const std::string_view f : kVaryForms)
        if (t->contains(f)) forms.push_back(f);
      if (forms.size() != 1) {
        std::string unknown;
        for (auto&& [fk, fv] : *t) {
          const std::string_view n = fk.str();
          if (n != "values" && n != "first" && n != "factor" && n != "count" && n != "log" &&
              n != "linear")
            fail(line_of(fk),
                 "unknown key '" + str(n) + "' in " + what +
                     did_you_mean(n, std::array<std::string_view, 6>{"values", "first", "factor",
                                                                     "count", "log", "linear"}));
        }
        fail(line, what +
                       ": give exactly one of values = [...], first/factor/count, log = { min, "
                       "max, count } or linear = { min, max, count }" +
                       (forms.empty() ? std::string()
                                      : "; found " + str(forms[0]) + " and " + str(forms[1])));
      }
      VariedKey vk2{key, {}, line, {}};
      if (forms[0] == "values") {
        for (auto&& [fk, fv] : *t)
          if (fk.str() != "values")
            fail(line_of(fk),
                 "unknown key '" + str(fk.str()) + "' in " + what + " (a list has only values)");
        if (spec->type == KeyType::text) {
          vk2.texts = texts(what, *t->get("values"), *spec);
          for (std::size_t i = 0; i < vk2.texts.size(); ++i)
            vk2.values.push_back(static_cast<double>(i));
        } else {
          vk2.values = list(what, *t->get("values"), *spec);
        }
      } else {
        if (spec->type == KeyType::text)
          fail(line, what + ": " + key + " is a text (a profile along the loop); give its values " +
                         "as a list, e.g. values = [\"1\", \"1 - 0.9*(s < 0.25)\"]");
        if (spec->type == KeyType::choice)
          fail(line, what + ": " + key + " is a choice (" + describe_range(*spec) +
                         "); give its values as a list");
        vk2.values = grid(what, *t, *spec, forms[0], line);
      }
      // Each value in the key's own range; cross-key rules are checked per point.
      for (const double x : vk2.values) {
        Params scratch;
        if (spec->type != KeyType::real && spec->type != KeyType::integer)
          continue;  // spellings and texts were checked by list() and texts()
        if (auto err = set_number(scratch, key, x)) fail(line, what + ": value " + *err);
      }
      for (const auto& other : s.vary)
        if (other.key == key) fail(line, what + ": " + key + " is varied twice");
      s.vary.push_back(std::move(vk2));
    }
  }

  void read_derived(const toml::key& dk, const toml::node& dv, SweepSpec& s) const {
    const toml::table& derived = table(dk, dv, "derived");
    for (const auto& [k, v] : ordered(derived)) {
      const std::string key = str(k->str());
      const std::uint32_t line = line_of(*k);
      const std::string what = "[derived] " + key;
      const KeySpec* spec = find_key(key);
      if (spec == nullptr)
        fail(line, "unknown key '" + key + "' in [derived]" + key_suggestion(key));
      if (spec->type == KeyType::choice || spec->type == KeyType::text || key == "seed")
        fail(line, what + ": " + key + " cannot be derived (only numeric keys other than seed)");
      const auto* text = v->as_string();
      if (text == nullptr)
        fail(line, what + " = " + io::show_value(*v) +
                       ": wrong type, expected an expression in quotes, e.g. \"0.1 * "
                       "sqrt(n_boids / 400)\"");
      for (const auto& vk : s.vary)
        if (vk.key == key)
          fail(line, what + ": " + key + " is also varied in [vary." + key + "] (line " +
                         std::to_string(vk.line) + ")");
      io::Expression e;
      try {
        e = io::Expression::parse(text->get());
      } catch (const io::ExpressionError& err) {
        fail(line, what + " = " + io::show_value(*v) + ": " + err.what());
      }
      for (const std::string& name : e.names()) {
        const KeySpec* used = find_key(name);
        if (used == nullptr)
          fail(line, what + " = " + io::show_value(*v) + ": unknown key '" + name +
                         "' in the expression" + key_suggestion(name));
        if (used->type == KeyType::choice || used->type == KeyType::text)
          fail(line, what + " = " + io::show_value(*v) + ": '" + name + "' is a " +
                         (used->type == KeyType::choice ? "choice" : "text") + ", not a number");
        if (name == key)
          fail(line, what + " = " + io::show_value(*v) + ": " + key + " cannot depend on itself");
      }
      s.derived.push_back({key, text->get(), std::move(e), line});
    }
    // A derived key may use only those before it, so that file order is evaluation order.
    for (std::size_t i = 0; i < s.derived.size(); ++i)
      for (const std::string& name : s.derived[i].expression.names())
        for (std::size_t j = i + 1; j < s.derived.size(); ++j)
          if (s.derived[j].key == name)
            fail(s.derived[i].line, "[derived] " + s.derived[i].key + " uses " + name +
                                        ", which is derived after it (line " +
                                        std::to_string(s.derived[j].line) + "); put " + name +
                                        " first");
  }

  void check_sizes(const SweepSpec& s) const {
    double runs = s.replicas * static_cast<double>(std::max<std::size_t>(1, s.starts.size()));
    if (s.combine == Combine::zip) {
      for (const auto& v : s.vary)
        if (v.values.size() != s.vary.front().values.size())
          fail(v.line, "[vary." + v.key + "] has " + std::to_string(v.values.size()) +
                           " values but [vary." + s.vary.front().key + "] has " +
                           std::to_string(s.vary.front().values.size()) +
                           "; combine = \"zip\" needs the same count for every key");
      if (!s.vary.empty()) runs *= static_cast<double>(s.vary.front().values.size());
    } else {
      for (const auto& v : s.vary) runs *= static_cast<double>(v.values.size());
    }
    if (runs > kMaxRuns)
      fail(0, "the sweep has " + io::show_real(runs) + " runs; at most 10000000 are allowed");
  }

 private:
  std::string source_;
};

}  // namespace

SweepSpec parse_sweep_spec(std::string_view text, const std::string& source) {
  toml::table root;
  try {
    root = toml::parse(text, std::string_view(source));
  } catch (const toml::parse_error& e) {
    throw ConfigError(source + ":" + std::to_string(e.source().begin.line) +
                      ": malformed TOML: " + str(e.description()));
  }
  const SpecReader r(source);
  SweepSpec s;
  s.source = source;
  s.name = fs::path(source).stem().string();
  std::string base_path;
  const auto entries = SpecReader::ordered(root);
  // [sweep] first: its base config is what [base.*] applies on top of.
  for (const auto& [k, v] : entries) {
    const std::string key = str(k->str());
    if (std::find(kTables.begin(), kTables.end(), key) == kTables.end()) {
      if (v->is_table())
        r.fail(SpecReader::line_of(*k), "unknown table [" + key + "]" + did_you_mean(key, kTables) +
                                            " (the tables are [sweep], [base.*], [vary.*] and "
                                            "[derived])");
      r.fail(SpecReader::line_of(*k), "unknown key '" + key + "' at top level" +
                                          did_you_mean(key, kSweepKeys) +
                                          " (sweep settings go in [sweep])");
    }
    if (key == "sweep") r.read_sweep_table(r.table(*k, *v, "sweep"), s, base_path);
  }
  if (!base_path.empty()) {
    const fs::path p = fs::path(source).parent_path() / base_path;
    s.base = io::load_config(p.string());
  }
  for (const auto& [k, v] : entries) {
    const std::string_view key = k->str();
    if (key == "base") r.read_base(*k, *v, s);
  }
  for (const auto& [k, v] : entries)
    if (k->str() == "vary") r.read_vary(*k, *v, s);
  for (const auto& [k, v] : entries)
    if (k->str() == "derived") r.read_derived(*k, *v, s);
  r.check_sizes(s);
  r.check_refine(s);
  return s;
}

SweepSpec read_sweep_spec(const std::string& path) {
  return parse_sweep_spec(io::read_text<ConfigError>(path, "sweep file"), path);
}

}  // namespace boidloop::sweep
