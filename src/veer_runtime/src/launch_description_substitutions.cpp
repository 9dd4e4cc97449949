// The $(...) substitutions of launch files: a small recursive-descent reader.
#include "launch_description_substitutions.hpp"

#include <cstdlib>
#include <vector>

#include "veer_runtime/error.hpp"

namespace veer::detail {
namespace {

constexpr const char* kKnown = "var, env, dirname, find-pkg-share";

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n'; }

class SubstitutionReader {
 public:
  SubstitutionReader(const std::string& text, const SubstitutionContext& context)
      : text_(text), context_(context) {}

  std::string read_all() {
    std::string out;
    while (pos_ < text_.size()) {
      if (at_substitution()) {
        out += read_substitution();
      } else {
        out += text_[pos_++];
      }
    }
    return out;
  }

 private:
  bool at_substitution() const { return text_.compare(pos_, 2, "$(") == 0; }

  [[noreturn]] void unterminated() const { throw Error("unterminated '$(' in '" + text_ + "'"); }

  void skip_spaces() {
    while (pos_ < text_.size() && is_space(text_[pos_])) ++pos_;
  }

  // Reads "$(name arg...)" from 'pos_' and returns its value.
  std::string read_substitution() {
    pos_ += 2;
    skip_spaces();
    std::string name;
    while (pos_ < text_.size() && !is_space(text_[pos_]) && text_[pos_] != ')') {
      name += text_[pos_++];
    }
    std::vector<std::string> args;
    while (true) {
      skip_spaces();
      if (pos_ >= text_.size()) unterminated();
      if (text_[pos_] == ')') {
        ++pos_;
        break;
      }
      args.push_back(read_argument());
    }
    return evaluate(name, args);
  }

  // Reads one argument: a quoted string, or text up to a space or ')', with nested $(...).
  std::string read_argument() {
    std::string out;
    if (text_[pos_] == '\'' || text_[pos_] == '"') {
      const char quote = text_[pos_++];
      while (pos_ < text_.size() && text_[pos_] != quote) {
        out += at_substitution() ? read_substitution() : std::string(1, text_[pos_++]);
      }
      if (pos_ >= text_.size()) unterminated();
      ++pos_;
      return out;
    }
    while (pos_ < text_.size() && !is_space(text_[pos_]) && text_[pos_] != ')') {
      out += at_substitution() ? read_substitution() : std::string(1, text_[pos_++]);
    }
    return out;
  }

  static void expect_arguments(const std::string& name, const std::vector<std::string>& args,
                               size_t least, size_t most, const std::string& usage) {
    if (args.size() < least || args.size() > most) {
      throw Error("$(" + name + ") takes " + usage + ", got " + std::to_string(args.size()) +
                  " argument" + (args.size() == 1 ? "" : "s"));
    }
  }

  std::string evaluate(const std::string& name, const std::vector<std::string>& args) const {
    if (name == "var") {
      expect_arguments(name, args, 1, 1, "one argument: $(var NAME)");
      const auto it = context_.variables.find(args[0]);
      if (it == context_.variables.end()) {
        throw Error("launch argument or variable '" + args[0] +
                    "' is not set here: declare it with 'arg' or 'let' before it is used");
      }
      return it->second;
    }
    if (name == "env") {
      expect_arguments(name, args, 1, 2, "one or two arguments: $(env NAME [DEFAULT])");
      const auto it = context_.environment.find(args[0]);
      if (it != context_.environment.end()) return it->second;
      if (const char* value = std::getenv(args[0].c_str())) return value;
      if (args.size() == 2) return args[1];
      throw Error("environment variable '" + args[0] + "' is not set (give a default: $(env " +
                  args[0] + " DEFAULT))");
    }
    if (name == "dirname") {
      expect_arguments(name, args, 0, 0, "no arguments");
      return context_.dirname;
    }
    if (name == "find-pkg-share") {
      expect_arguments(name, args, 1, 1, "one argument: $(find-pkg-share PACKAGE)");
      if (!context_.find_package_share) {
        throw Error("cannot resolve $(find-pkg-share " + args[0] + "): no package index given");
      }
      std::string share = context_.find_package_share(args[0]);
      if (share.empty()) throw Error("package '" + args[0] + "' not found");
      return share;
    }
    throw Error("unknown substitution '$(" + name + ")' (known: " + kKnown + ")");
  }

  const std::string& text_;
  const SubstitutionContext& context_;
  size_t pos_ = 0;
};

}  // namespace

bool has_substitution(const std::string& text) { return text.find("$(") != std::string::npos; }

std::string substitute(const std::string& text, const SubstitutionContext& context) {
  return SubstitutionReader(text, context).read_all();
}

}  // namespace veer::detail
