#pragma once
// Errors of the core. A bad input throws InputError naming the file, the
// reason and its kind; callers (the tools, the foreign library) turn it into
// an exit status or an ISO error term by the kind, never by the text.
// what() reads "FILE: reason".

#include <stdexcept>
#include <string>

namespace plocrl {

class InputError : public std::runtime_error {
 public:
  // missing: no such file; unreadable: it exists but cannot be opened;
  // malformed: its content is not what it should be.
  enum class Kind { missing, unreadable, malformed };

  InputError(std::string file, std::string reason, Kind kind = Kind::malformed)
      : std::runtime_error(file + ": " + reason), file_(std::move(file)), reason_(std::move(reason)), kind_(kind) {}
  static InputError missing(std::string file) { return InputError(std::move(file), "no such file", Kind::missing); }
  static InputError unreadable(std::string file, std::string reason) {
    return InputError(std::move(file), std::move(reason), Kind::unreadable);
  }
  const std::string& file() const { return file_; }
  const std::string& reason() const { return reason_; }
  Kind kind() const { return kind_; }

 private:
  std::string file_;
  std::string reason_;
  Kind kind_;
};

}  // namespace plocrl
