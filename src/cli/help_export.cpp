#include "cli/help_export.hpp"

#include "cli/command_line_hint.hpp"

#include <sstream>
#include <vector>

namespace boidloop::cli {

namespace {

std::vector<CLI::App*> commands_of(CLI::App& app) {
  return app.get_subcommands([](CLI::App* c) { return !c->get_group().empty(); });
}

// Text as roff prints it: backslashes doubled, and a line that starts with '.' or '\'' escaped.
std::string roff(const std::string& text) {
  std::string out;
  bool line_start = true;
  for (const char c : text) {
    if (line_start && (c == '.' || c == '\'')) out += "\\&";
    if (c == '\\') out += '\\';
    out += c;
    line_start = c == '\n';
  }
  return out;
}

// "--out, -o DIR": the option's names and the type of its value.
std::string option_label(const CLI::Option& o) {
  std::string label;
  for (const std::string& l : o.get_lnames()) label += (label.empty() ? "--" : ", --") + l;
  for (const std::string& s : o.get_snames()) label += (label.empty() ? "-" : ", -") + s;
  if (label.empty()) label = o.get_name(true);  // a positional argument
  const std::string type = o.get_type_name();
  if (o.get_type_size() != 0 && !type.empty() && !o.get_positional()) label += " " + type;
  return label;
}

}  // namespace

std::string man_page(CLI::App& app) {
  std::ostringstream m;
  m << ".TH BOIDLOOP 1 \"\" \"boidloop " << BOIDLOOP_VERSION << "\" \"User Commands\"\n"
    << ".SH NAME\nboidloop \\- self-propelled particles inside a flexible loop\n"
    << ".SH SYNOPSIS\n.B boidloop\n.I COMMAND\n[\\fIOPTIONS\\fR]\n"
    << ".SH DESCRIPTION\n.nf\n"
    << roff(app.get_description()) << "\n.fi\n"
    << ".SH COMMANDS\n";
  for (CLI::App* cmd : commands_of(app)) {
    m << ".SS " << cmd->get_name() << "\n" << roff(cmd->get_description()) << "\n";
    for (const CLI::Option* o : cmd->get_options()) {
      m << ".TP\n.B " << roff(option_label(*o)) << "\n" << roff(o->get_description()) << "\n";
    }
    if (!cmd->get_footer().empty()) m << ".PP\n.nf\n" << roff(cmd->get_footer()) << "\n.fi\n";
  }
  m << ".SH EXIT STATUS\n.nf\n" << roff(app.get_footer()) << "\n.fi\n";
  return m.str();
}

std::string bash_completion(CLI::App& app) {
  std::ostringstream b;
  std::string names;
  for (CLI::App* cmd : commands_of(app)) names += (names.empty() ? "" : " ") + cmd->get_name();
  b << "# bash completion of boidloop, written by `boidloop --bash-completion`.\n"
    << "_boidloop() {\n"
    << "  local cur=\"${COMP_WORDS[COMP_CWORD]}\" command=\"\" i\n"
    << "  for ((i = 1; i < COMP_CWORD; i++)); do\n"
    << "    case \"${COMP_WORDS[i]}\" in -*) ;; *) command=\"${COMP_WORDS[i]}\"; break ;; esac\n"
    << "  done\n"
    << "  local words\n"
    << "  case \"$command\" in\n"
    << "    \"\") words=\"" << names << " --help --version\" ;;\n";
  for (CLI::App* cmd : commands_of(app)) {
    std::string words;
    for (const std::string& w : option_flags(*cmd)) words += (words.empty() ? "" : " ") + w;
    b << "    " << cmd->get_name() << ") words=\"" << words << "\" ;;\n";
  }
  b << "  esac\n"
    << "  if [[ \"$cur\" == -* || -z \"$command\" ]]; then\n"
    << "    COMPREPLY=($(compgen -W \"$words\" -- \"$cur\"))\n"
    << "  else\n"
    << "    COMPREPLY=($(compgen -f -- \"$cur\"))\n"
    << "  fi\n"
    << "}\n"
    << "complete -o filenames -F _boidloop boidloop\n";
  return b.str();
}

}  // namespace boidloop::cli
