#include "cli/command_line_hint.hpp"

#include <algorithm>

#include "io/suggest.hpp"

namespace boidloop::cli {

std::vector<std::string> option_flags(const CLI::App& cmd) {
  std::vector<std::string> names;
  for (const CLI::Option* o : cmd.get_options()) {
    for (const std::string& l : o->get_lnames()) names.push_back("--" + l);
    for (const std::string& s : o->get_snames()) names.push_back("-" + s);
  }
  return names;
}

namespace {

std::string unknown_command(const std::string& word, const std::vector<CLI::App*>& commands) {
  std::vector<std::string> names;
  for (const CLI::App* c : commands) names.push_back(c->get_name());
  const std::string near = io::closest_name(word, names);
  std::string list;
  for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
  std::string out = "boidloop: unknown command '";
  out += word;
  out += "'";
  out += near.empty() ? "; the commands are " + list : "; did you mean '" + near + "'?";
  out += '\n';
  return out;
}

}  // namespace

std::string command_line_hint(CLI::App& app, const std::vector<std::string>& args) {
  const std::vector<CLI::App*> commands = app.get_subcommands([](CLI::App*) { return true; });
  const auto first_word =
      std::find_if(args.begin(), args.end(), [](const std::string& a) { return a[0] != '-'; });
  if (first_word == args.end()) return "";
  const auto command = std::find_if(commands.begin(), commands.end(), [&](const CLI::App* c) {
    return c->get_name() == *first_word;
  });
  if (command == commands.end()) return unknown_command(*first_word, commands);

  const std::vector<std::string> known = option_flags(**command);
  std::string out;
  for (auto it = first_word + 1; it != args.end(); ++it) {
    if (it->size() < 2 || (*it)[0] != '-' || *it == "--") continue;
    const std::string name = it->substr(0, it->find('='));
    if (std::find(known.begin(), known.end(), name) != known.end()) continue;
    if (name.size() > 1 && name[1] != '-' && !std::isalpha(static_cast<unsigned char>(name[1])))
      continue;  // a negative number, the value of an option
    const std::string near = io::closest_name(name, known);
    if (near.empty()) continue;
    out += "boidloop " + (*command)->get_name() + ": unknown option '" + name +
           "'; did you mean '" + near + "'?\n";
  }
  return out;
}

}  // namespace boidloop::cli
