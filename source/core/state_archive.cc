#include <dlmfd/core/input_error.h>
#include <dlmfd/core/state_archive.h>

#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <ostream>
#include <sstream>

namespace dlmfd
{
  namespace
  {
    std::string hex(const double x)
    {
      char buffer[40];
      std::snprintf(buffer, sizeof(buffer), "%a", x);
      return buffer;
    }
  } // namespace

  std::string record_name(std::string text)
  {
    for (char &c : text)
      if (std::isspace(static_cast<unsigned char>(c)))
        c = '_';
    return text;
  }

  StateWriter::StateWriter(std::ostream &out)
    : out(out)
  {}

  void StateWriter::write(const std::string &name, const std::vector<double> &values)
  {
    AssertThrow(name == record_name(name), dealii::ExcMessage("a record name with a blank: " + name));
    out << name << " doubles " << values.size() << '\n';
    for (std::size_t i = 0; i < values.size(); ++i)
      out << hex(values[i]) << '\n';
  }

  void StateWriter::write(const std::string &name, const dealii::Vector<double> &values)
  {
    write(name, std::vector<double>(values.begin(), values.end()));
  }

  void StateWriter::write(const std::string &name, const double value)
  {
    write(name, std::vector<double>{value});
  }

  void StateWriter::write(const std::string &name, const std::vector<std::string> &values)
  {
    AssertThrow(name == record_name(name), dealii::ExcMessage("a record name with a blank: " + name));
    out << name << " strings " << values.size() << '\n';
    for (const auto &s : values)
      {
        AssertThrow(s.find('\n') == std::string::npos, dealii::ExcMessage("a state string with a line break"));
        out << s << '\n';
      }
  }

  template <int dim>
  void StateWriter::write(const std::string &name, const std::vector<dealii::Tensor<1, dim>> &values)
  {
    std::vector<double> flat;
    flat.reserve(dim * values.size());
    for (const auto &t : values)
      for (unsigned int d = 0; d < dim; ++d)
        flat.push_back(t[d]);
    write(name, flat);
  }
  template void StateWriter::write(const std::string &, const std::vector<dealii::Tensor<1, 2>> &);
  template void StateWriter::write(const std::string &, const std::vector<dealii::Tensor<1, 3>> &);

  void StateWriter::finish()
  {
    out << "end\n";
  }

  StateReader::StateReader(const std::string &file)
    : file(file)
  {
    std::ifstream in(file);
    if (!in)
      throw RunError(file + ": cannot open the checkpoint file");
    for (std::string line; std::getline(in, line);)
      lines.push_back(line);
  }

  void StateReader::fail(const std::string &what) const
  {
    throw RunError(file + ": " + what);
  }

  std::size_t StateReader::header(const std::string &name, const std::string &kind, const long expected_size)
  {
    if (next >= lines.size())
      fail("ends before the record <" + name + "> (a truncated checkpoint)");
    std::istringstream h(lines[next]);
    std::string        found_name, found_kind;
    long               count = -1;
    h >> found_name >> found_kind >> count;
    if (found_name != name)
      fail("line " + std::to_string(next + 1) + ": expected the record <" + name + ">, found <" + lines[next] + ">");
    if (found_kind != kind || count < 0)
      fail("line " + std::to_string(next + 1) + ": the record <" + name + "> is not a list of " + kind);
    if (expected_size >= 0 && count != expected_size)
      fail("the record <" + name + "> has " + std::to_string(count) + " values where this run has " +
           std::to_string(expected_size));
    if (next + 1 + count > lines.size())
      fail("ends inside the record <" + name + "> (a truncated checkpoint)");
    ++next;
    return count;
  }

  std::vector<double> StateReader::doubles(const std::string &name, const long expected_size)
  {
    const std::size_t   n = header(name, "doubles", expected_size);
    std::vector<double> values(n);
    for (std::size_t i = 0; i < n; ++i, ++next)
      {
        const char *text = lines[next].c_str();
        char       *end  = nullptr;
        errno            = 0;
        values[i]        = std::strtod(text, &end);
        if (end == text || *end != '\0' || errno == ERANGE)
          fail("line " + std::to_string(next + 1) + ": <" + lines[next] + "> in the record <" + name +
               "> is not a number");
      }
    return values;
  }

  void StateReader::read(const std::string &name, dealii::Vector<double> &values)
  {
    const auto v = doubles(name, values.size() > 0 ? static_cast<long>(values.size()) : -1);
    values.reinit(v.size());
    std::copy(v.begin(), v.end(), values.begin());
  }

  double StateReader::scalar(const std::string &name)
  {
    return doubles(name, 1)[0];
  }

  std::vector<std::string> StateReader::strings(const std::string &name)
  {
    const std::size_t        n = header(name, "strings", -1);
    std::vector<std::string> values(lines.begin() + next, lines.begin() + next + n);
    next += n;
    return values;
  }

  template <int dim>
  std::vector<dealii::Tensor<1, dim>> StateReader::tensors(const std::string &name, const long expected_size)
  {
    const auto flat = doubles(name, expected_size >= 0 ? dim * expected_size : -1);
    if (flat.size() % dim != 0)
      fail("the record <" + name + "> has " + std::to_string(flat.size()) + " values, not a multiple of " +
           std::to_string(dim));
    std::vector<dealii::Tensor<1, dim>> values(flat.size() / dim);
    for (std::size_t i = 0; i < values.size(); ++i)
      for (unsigned int d = 0; d < dim; ++d)
        values[i][d] = flat[dim * i + d];
    return values;
  }
  template std::vector<dealii::Tensor<1, 2>> StateReader::tensors(const std::string &, long);
  template std::vector<dealii::Tensor<1, 3>> StateReader::tensors(const std::string &, long);

  void StateReader::finish()
  {
    if (next >= lines.size() || lines[next] != "end")
      fail("no end marker after the last record (a truncated or foreign checkpoint)");
  }
} // namespace dlmfd
