// The one kind of error a user's input can cause: a one-line message that
// names the file, line and entry, printed by main() before exit code 1.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace dlmfd
{
  class InputError : public std::runtime_error
  {
  public:
    explicit InputError(const std::string &message)
      : std::runtime_error(message)
    {}
  };

  /// An error found while running (a diverging iteration, NaN, ...): also a
  /// one-line message and exit code 1, but not the user's input.
  class RunError : public std::runtime_error
  {
  public:
    explicit RunError(const std::string &message)
      : std::runtime_error(message)
    {}
  };

  /// Collapses a multi-line message (deal.II exceptions) into one line.
  std::string one_line(const std::string &text);

  /// The line (1-based) of @p file on which "set <entry>" occurs inside the
  /// subsection path @p subsections (e.g. {"time"}), or 0 if it does not.
  unsigned int find_entry_line(const std::string              &file,
                               const std::vector<std::string> &subsections,
                               const std::string              &entry);
} // namespace dlmfd
