#include <dlmfd/core/input_error.h>

#include <deal.II/base/utilities.h>

#include <fstream>
#include <sstream>

namespace dlmfd
{
  std::string one_line(const std::string &text)
  {
    std::string out;
    bool        space = false;
    for (const char c : text)
      {
        if (c == '\n' || c == '\t' || c == ' ' || c == '\r')
          space = !out.empty();
        else
          {
            if (space)
              out += ' ';
            out += c;
            space = false;
          }
      }
    return out;
  }

  unsigned int find_entry_line(const std::string              &file,
                               const std::vector<std::string> &subsections,
                               const std::string              &entry)
  {
    std::ifstream            in(file);
    std::string              line;
    std::vector<std::string> path;
    unsigned int             number = 0;
    while (std::getline(in, line))
      {
        ++number;
        std::string l = dealii::Utilities::trim(line.substr(0, line.find('#')));
        std::istringstream words(l);
        std::string        keyword;
        words >> keyword;
        if (keyword == "subsection")
          {
            std::string name;
            std::getline(words, name);
            path.push_back(dealii::Utilities::trim(name));
          }
        else if (keyword == "end" && !path.empty())
          path.pop_back();
        else if (keyword == "set" && path == subsections)
          {
            std::string rest;
            std::getline(words, rest);
            const auto eq = rest.find('=');
            if (eq != std::string::npos && dealii::Utilities::trim(rest.substr(0, eq)) == entry)
              return number;
          }
      }
    return 0;
  }
} // namespace dlmfd
