#pragma once
/// @file
/// `--help` laid out so that no two texts run together: an option's "Needs" and "Excludes"
/// are said in its description ("with --realtime", "not with --pace"), not between its name and
/// the description, where CLI11 puts them and where a short option name leaves them one space
/// from the text that follows; a name just short of the column goes on a line of its own.

#include <sstream>
#include <string>

#include <CLI/CLI.hpp>

namespace aerocosim {

class HelpFormatter : public CLI::Formatter {
 public:
  std::string make_option(const CLI::Option* opt, bool is_positional) const override {
    std::ostringstream out;
    std::string name = make_option_name(opt, is_positional) + make_option_opts(opt);
    // CLI11 indents by two and pads to the column; a name one short of it would leave a single
    // space before the description: such a name gets a line of its own, as a longer one does.
    if (name.size() + 3 == column_width_) name += ' ';
    CLI::detail::format_help(out, name, make_option_desc(opt), column_width_);
    return out.str();
  }

  std::string make_option_opts(const CLI::Option* opt) const override {
    std::ostringstream out;
    if (!opt->get_option_text().empty()) return " " + opt->get_option_text();
    if (opt->get_type_size() != 0) {
      if (!opt->get_type_name().empty()) out << " " << get_label(opt->get_type_name());
      if (!opt->get_default_str().empty()) out << "=" << opt->get_default_str();
      if (opt->get_expected_max() == CLI::detail::expected_max_vector_size)
        out << " ...";
      else if (opt->get_expected_min() > 1)
        out << " x " << opt->get_expected();
      if (opt->get_required()) out << " " << get_label("REQUIRED");
    }
    return out.str();
  }

  std::string make_option_desc(const CLI::Option* opt) const override {
    std::string desc = opt->get_description();
    std::string also;
    const auto names = [](const auto& options) {
      std::string text;
      for (const CLI::Option* o : options) text += (text.empty() ? "" : ", ") + o->get_name();
      return text;
    };
    if (!opt->get_needs().empty()) also += "with " + names(opt->get_needs());
    if (!opt->get_excludes().empty()) also += (also.empty() ? "" : "; ") + ("not with " + names(opt->get_excludes()));
    return also.empty() ? desc : desc + " (" + also + ")";
  }
};

}  // namespace aerocosim
