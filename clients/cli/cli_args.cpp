#include "cli_args.hpp"

#include <charconv>
#include <cmath>

#include "swingfree/api/input_error.hpp"

namespace swingfree::cli {

namespace {

using api::InputError;
namespace code = api::error_code;

const OptionSpec* find_option(const CommandSpec& spec, std::string_view name) {
  for (const OptionSpec& o : spec.options) {
    if (o.name == name) return &o;
  }
  return nullptr;
}

// Word-wraps text to lines of at most `width` characters, each continuation line indented.
std::string wrap(const std::string& text, std::size_t width, std::size_t indent) {
  std::string out, line;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find(' ', start);
    if (end == std::string::npos) end = text.size();
    const std::string word = text.substr(start, end - start);
    if (!line.empty() && line.size() + 1 + word.size() > width) {
      out += line + "\n" + std::string(indent, ' ');
      line.clear();
    }
    line += (line.empty() ? "" : " ") + word;
    start = end + 1;
  }
  return out + line;
}

constexpr std::size_t kHelpColumn = 28;
constexpr std::size_t kHelpWidth = 70;

}  // namespace

std::optional<std::string> ParsedArgs::get(std::string_view name) const {
  const auto it = values_.find(std::string(name));
  if (it == values_.end()) return std::nullopt;
  return it->second;
}

std::vector<std::string> ParsedArgs::get_list(std::string_view name) const {
  const auto it = lists_.find(std::string(name));
  return it == lists_.end() ? std::vector<std::string>{} : it->second;
}

ParsedArgs parse_args(const CommandSpec& spec, std::span<const std::string> args) {
  ParsedArgs parsed;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& arg = args[i];
    if (!spec.positional.empty() && arg.rfind("--", 0) != 0) {
      parsed.positional_.push_back(arg);
      continue;
    }
    if (arg.rfind("--", 0) != 0 || arg.size() == 2) {
      throw InputError(code::invalid_option,
                       "unexpected argument '" + arg + "' (options start with --; see --help)",
                       arg);
    }
    const std::size_t eq = arg.find('=');
    const std::string name = arg.substr(2, eq == std::string::npos ? std::string::npos : eq - 2);
    if (name == "help") {
      parsed.help_ = true;
      continue;
    }
    const OptionSpec* option = find_option(spec, name);
    const std::string flag = "--" + name;
    if (option == nullptr) {
      throw InputError(code::invalid_option,
                       "unknown option for 'swingfree " + spec.name + "' (see --help)", flag);
    }
    if (parsed.has(name)) throw InputError(code::invalid_option, "given more than once", flag);
    if (option->multiple) {
      std::vector<std::string>& list = parsed.lists_[name];
      if (eq != std::string::npos) list.push_back(arg.substr(eq + 1));
      while (i + 1 < args.size() && args[i + 1].rfind("--", 0) != 0) list.push_back(args[++i]);
      if (list.empty()) {
        throw InputError(code::invalid_option, "needs at least one " + option->value_name, flag);
      }
      parsed.values_[name] = list.front();
    } else if (option->value_name.empty()) {
      if (eq != std::string::npos) throw InputError(code::invalid_option, "takes no value", flag);
      parsed.values_[name] = "";
    } else if (eq != std::string::npos) {
      parsed.values_[name] = arg.substr(eq + 1);
    } else {
      // The next argument is the value, whatever it looks like (negative numbers, "-").
      if (i + 1 == args.size()) {
        throw InputError(code::invalid_option, "needs a value " + option->value_name, flag);
      }
      parsed.values_[name] = args[++i];
    }
  }
  if (!parsed.help_) {
    for (const OptionSpec& o : spec.options) {
      if (o.required && !parsed.has(o.name)) {
        throw InputError(code::invalid_option, "required option is missing (see --help)",
                         "--" + o.name);
      }
    }
  }
  return parsed;
}

std::string help_text(const CommandSpec& spec) {
  std::string text = "Usage: swingfree " + spec.name + " [options]" +
                     (spec.positional.empty() ? "" : " " + spec.positional + "...") + "\n\n" +
                     spec.summary + "\n\n";
  text += "Options:\n";
  for (const OptionSpec& o : spec.options) {
    std::string head = "  --" + o.name + (o.value_name.empty() ? "" : " " + o.value_name);
    if (head.size() < kHelpColumn) {
      head.resize(kHelpColumn, ' ');
    } else {
      head += "\n" + std::string(kHelpColumn, ' ');
    }
    text += head + wrap(o.help + (o.required ? " (required)" : ""), kHelpWidth, kHelpColumn) + "\n";
  }
  text += "  --help                    print this help and exit\n";
  if (!spec.details.empty()) text += "\n" + spec.details;
  return text;
}

double parse_number(std::string_view text, const std::string& option) {
  double v = 0.0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, v);
  if (text.empty() || ec != std::errc() || ptr != end) {
    throw InputError(code::invalid_option, "expected a number, got '" + std::string(text) + "'",
                     option);
  }
  if (!std::isfinite(v)) {
    throw InputError(code::not_finite, "expected a finite number, got '" + std::string(text) + "'",
                     option);
  }
  return v;
}

std::vector<double> parse_number_list(std::string_view text, std::size_t count,
                                      const std::string& option) {
  std::vector<double> values;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = text.find(',', start);
    values.push_back(parse_number(text.substr(start, comma - start), option));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  if (values.size() != count) {
    throw InputError(code::invalid_option,
                     "expected " + std::to_string(count) + " comma-separated numbers, got " +
                         std::to_string(values.size()),
                     option);
  }
  return values;
}

}  // namespace swingfree::cli
