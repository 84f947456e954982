#include "cli/config_options.hpp"

#include <charconv>

#include "io/config.hpp"
#include "io/loop_profile.hpp"

namespace boidloop::cli {

void add_config_options(CLI::App& app, ConfigOptions& o) {
  app.add_option("config", o.config,
                 "TOML file with [model], [run] and [analysis] tables (`boidloop info` lists every "
                 "key); "
                 "omitted: Table I defaults");
  app.add_option("--set", o.sets,
                 "override one key, e.g. --set d_align=0.5 --set start=still (repeatable; "
                 "applied after the file)")
      ->type_name("KEY=VALUE");
  app.add_option("--seed", o.seed, "seed of the initial conditions (same as --set seed=N)")
      ->type_name("N");
}

Params resolve_params(const ConfigOptions& o) {
  Params p = o.config.empty() ? Params{} : io::load_config(o.config);
  for (const auto& s : o.sets) io::apply_override(p, s);
  if (o.seed) {
    const std::string& text = *o.seed;
    std::uint64_t seed = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), seed);
    const auto err = ec == std::errc() && end == text.data() + text.size()
                         ? set_number(p, "seed", static_cast<double>(seed))
                         : std::optional<std::string>("not an integer");
    if (err || static_cast<std::uint64_t>(get_number(p, "seed")) != seed)
      throw io::ConfigError("--seed " + text + ": must be " + describe_range(*find_key("seed")));
  }
  // The file was validated, and its profiles evaluated, when it was read: what fails now was set
  // (or had its n_nodes changed) by --set or --seed.
  const std::string by = o.sets.empty() ? "--seed: " : "--set: ";
  if (auto err = validate(p)) throw io::ConfigError(by + *err);
  try {
    io::loop_profile(p);
  } catch (const io::ConfigError& e) {
    throw io::ConfigError(by + e.what());
  }
  return p;
}

}  // namespace boidloop::cli
