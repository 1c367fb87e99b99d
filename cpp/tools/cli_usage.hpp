#pragma once
// The usage side of a command-line tool behind a ./plocrl verb: a bad call
// prints "plocrl TOOL: MESSAGE" and the usage text on stderr and exits with
// status 2; --help or -h, wherever it stands, prints the usage text on stdout
// and exits with status 0.

#include "cli_number.hpp"

#include <cstdlib>
#include <iostream>
#include <string>
#include <utility>

namespace plocrl {

class ToolUsage {
 public:
  // tool: the verb's name in messages ("segment"); print: writes the usage text.
  ToolUsage(std::string tool, void (*print)(std::ostream&)) : tool_(std::move(tool)), print_(print) {}

  [[noreturn]] void error(const std::string& message) const {
    std::cerr << "plocrl " << tool_ << ": " << message << "\n";
    print_(std::cerr);
    std::exit(2);
  }

  // Help wins wherever it stands, so it is looked for before any other
  // argument is checked.
  void exit_on_help(int argc, char** argv) const {
    for (int i = 1; i < argc; ++i) {
      const std::string arg = argv[i];
      if (arg == "-h" || arg == "--help") {
        print_(std::cout);
        std::exit(0);
      }
    }
  }

  // The value of the option at argv[i]: the next argument, i moves onto it.
  std::string value(int argc, char** argv, int& i) const {
    if (i + 1 >= argc) error(std::string(argv[i]) + " needs a value");
    return argv[++i];
  }

  double number(const std::string& option, const std::string& text) const {
    if (const auto value = parse_cli_number(text)) return *value;
    error(option + " needs a number, not '" + text + "'");
  }

 private:
  std::string tool_;
  void (*print_)(std::ostream&);
};

}  // namespace plocrl
