#include "lens4d_cli.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <sstream>

namespace L4 = CGAL::Lens4D;

namespace lens4d {

void check_lens_request(const Lens_request& r) {
  if (r.height_mm && r.height_rel) throw Usage_error("give --height or --height-mm, not both");
  if (r.magnification && (r.height_mm || r.height_rel))
    throw Usage_error(std::string("give --magnification or ") +
                      (r.height_mm ? "--height-mm" : "--height") +
                      ", not both (the height is searched for the zoom)");
}

Option_text parameter_text(const char* name, const std::string& extra, const char* default_here) {
  const Parameter_info* p = L4::internal::find_user_parameter(name);
  if (!p || p->flag[0] == '\0')
    throw std::logic_error(std::string("lens4d: no command-line row for parameter ") + name);
  Option_text o;
  o.names.push_back(p->flag);
  std::istringstream aliases(p->aliases);
  for (std::string a; aliases >> a;)
    o.names.push_back(a);
  o.value = p->value;
  std::string doc = p->doc;
  doc.erase(std::remove(doc.begin(), doc.end(), '`'), doc.end());
  o.help = doc + (extra.empty() ? "" : "; " + extra) + " (" + p->unit + "; " +
           (default_here ? default_here : p->help_default) + ")";
  o.parameter = p;
  return o;
}

namespace {

/// `text` as lines of at most `width` characters, the first after `first`, the others indented.
std::string wrapped(const std::string& first, const std::string& text, std::size_t width) {
  const std::size_t indent = 27;
  std::string out = first;
  if (out.size() + 1 > indent)
    out += "\n" + std::string(indent, ' ');
  else
    out += std::string(indent - out.size(), ' ');
  std::istringstream words(text);
  std::size_t column = indent;
  bool line_start = true;
  for (std::string w; words >> w;) {
    if (!line_start && column + 1 + w.size() > width) {
      out += "\n" + std::string(indent, ' ');
      column = indent;
      line_start = true;
    }
    if (!line_start) {
      out += ' ';
      ++column;
    }
    out += w;
    column += w.size();
    line_start = false;
  }
  return out + "\n";
}

} // namespace

std::string option_help(const Option_text& o) {
  std::string aliases;
  for (std::size_t i = 1; i < o.names.size(); ++i)
    if (o.names[i].rfind("--", 0) == 0) aliases += (aliases.empty() ? "" : ", ") + o.names[i];
  std::string names = o.names[0];
  // "-o, --output OUTDIR": a short name is shown with the long one
  if (names.rfind("--", 0) != 0 && o.names.size() > 1) {
    names += ", " + o.names[1];
    aliases.clear();
  }
  const std::string help =
      o.help + (aliases.empty() ? "" : (o.names.size() > 2 ? "; aliases " : "; alias ") + aliases);
  return wrapped("  " + names + (o.takes_value() ? " " + o.value : ""), help, 99);
}

// One CLI11 option per spelling, its callback run as it is read (so values are set and checked
// in the order given, and a message names the spelling given); --help is the caller's. CLI11's
// own errors (a missing value, an unknown option) are replaced by the program's messages.
Command_line read_command_line(const std::vector<Bound_option>& options,
                               const std::vector<std::string>& args) {
  CLI::App app("lens4d");
  app.set_help_flag();
  app.allow_extras();
  for (const Bound_option& o : options) {
    const auto set = o.set;
    CLI::Option* c = o.takes_value ? app.add_option_function<std::string>(o.name, set)
                                   : app.add_flag_callback(o.name, [set] { set(""); });
    c->trigger_on_parse()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  }
  Command_line line;
  app.add_option("POSITIONAL", line.positionals)->expected(0, -1);
  std::vector<std::string> reversed(args.rbegin(), args.rend()); // CLI11 reads from the back
  try {
    app.parse(reversed);
  } catch (const CLI::ArgumentMismatch&) { // only the last argument can lack its value
    throw Usage_error(args.back() + " needs a value");
  } catch (const CLI::ParseError& e) {
    throw Usage_error(e.what());
  }
  // what CLI11 left (unknown options) and positionals that look like options ("-5", after "--")
  std::vector<std::string> unknown = app.remaining();
  for (const std::string& a : line.positionals)
    if (!a.empty() && a[0] == '-') unknown.push_back(a);
  if (!unknown.empty()) line.unknown = unknown[0];
  return line;
}

} // namespace lens4d
