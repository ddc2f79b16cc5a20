// The replicated part of a checkpoint (particles, multipliers, solid
// temperatures, output series, counters) as a sequence of named records in
// text:
//
//   <name> <kind> <count>
//   <values ...>
//   ...
//   end
//
// Doubles are written in hexadecimal floating point, so that a resumed run
// reads back exactly the bits it wrote. Records are read in the order they
// were written, each by name: a reader that expects another record, another
// size, or finds the file cut short stops with a RunError naming the file
// and the record, never with a silently wrong state.
#pragma once

#include <deal.II/base/tensor.h>
#include <deal.II/lac/vector.h>

#include <iosfwd>
#include <string>
#include <vector>

namespace dlmfd
{
  /// @p text with blanks replaced by '_': a record name.
  std::string record_name(std::string text);

  class StateWriter
  {
  public:
    explicit StateWriter(std::ostream &out);
    void write(const std::string &name, const std::vector<double> &values);
    void write(const std::string &name, const dealii::Vector<double> &values);
    void write(const std::string &name, double value);
    void write(const std::string &name, const std::vector<std::string> &values);
    template <int dim>
    void write(const std::string &name, const std::vector<dealii::Tensor<1, dim>> &values);
    /// The end marker: a file without it is incomplete.
    void finish();

  private:
    std::ostream &out;
  };

  class StateReader
  {
  public:
    /// Reads the whole file; throws RunError if it cannot be read.
    explicit StateReader(const std::string &file);
    /// The next record, which must be called @p name; with @p expected_size
    /// (unless -1) it must have that many values.
    std::vector<double>                 doubles(const std::string &name, long expected_size = -1);
    void                                read(const std::string &name, dealii::Vector<double> &values);
    double                              scalar(const std::string &name);
    std::vector<std::string>            strings(const std::string &name);
    template <int dim = 2>
    std::vector<dealii::Tensor<1, dim>> tensors(const std::string &name, long expected_size = -1);
    /// The end marker must come next.
    void finish();
    const std::string &file_name() const { return file; }

  private:
    /// The header of the next record: checks its name and kind, returns its count.
    std::size_t header(const std::string &name, const std::string &kind, long expected_size);
    [[noreturn]] void fail(const std::string &what) const;

    std::string              file;
    std::vector<std::string> lines;
    std::size_t              next = 0;
  };
} // namespace dlmfd
