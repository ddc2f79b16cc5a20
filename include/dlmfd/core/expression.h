// Functions of (x, y, t) given as expressions in the .prm file.
#pragma once

#include <dlmfd/core/input_error.h>

#include <deal.II/base/function_parser.h>

#include <memory>
#include <sstream>
#include <string>

namespace dlmfd
{
  /// Parses @p expression (components separated by ';') into a function of
  /// x, y (, z), t with @p n_components components. A syntax error or a
  /// wrong number of components is an InputError naming @p entry.
  template <int dim>
  std::unique_ptr<dealii::FunctionParser<dim>>
  make_function(const std::string &expression, const unsigned int n_components,
                const std::string &entry)
  {
    auto        f         = std::make_unique<dealii::FunctionParser<dim>>(n_components);
    std::string variables = dim == 2 ? "x,y,t" : "x,y,z,t";
    try
      {
        f->initialize(variables, expression, {{"pi", M_PI}}, /*time_dependent=*/true);
      }
    catch (const dealii::ExceptionBase &e)
      {
        std::ostringstream s;
        e.print_info(s);
        throw InputError("entry <" + entry + "> = <" + expression + ">: " + one_line(s.str()));
      }
    return f;
  }
} // namespace dlmfd
