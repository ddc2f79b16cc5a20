// Functions of (x, y, t) given as expressions in the .prm file.
#pragma once

#include <dlmfd/core/input_error.h>

#include <deal.II/base/function_parser.h>
#include <deal.II/lac/vector.h>

#include <iostream>
#include <memory>
#include <optional>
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
    // FunctionParser reports muParser's message on std::cerr before it
    // throws; catch that text to put it into the one-line error instead.
    std::ostringstream parser_messages;
    std::streambuf    *cerr_buffer = std::cerr.rdbuf(parser_messages.rdbuf());
    try
      {
        f->initialize(variables, expression, {{"pi", M_PI}}, /*time_dependent=*/true);
        // deal.II compiles the expression at its first evaluation: do it now
        dealii::Vector<double> values(n_components);
        f->vector_value(dealii::Point<dim>(), values);
        std::cerr.rdbuf(cerr_buffer);
      }
    catch (const dealii::ExceptionBase &e)
      {
        std::cerr.rdbuf(cerr_buffer);
        std::ostringstream s;
        e.print_info(s);
        throw InputError("entry <" + entry + "> = <" + expression + ">: " + one_line(parser_messages.str()) +
                         " " + one_line(s.str()));
      }
    return f;
  }

  /// The values of @p expression if every one of its @p n_components
  /// components is a plain number ("0; 0", "1.5e-3"): an assembly loop then
  /// uses them instead of evaluating the parser at every quadrature point.
  /// std::nullopt for anything else (a variable, a constant like pi).
  inline std::optional<dealii::Vector<double>> constant_value(const std::string &expression,
                                                              const unsigned int n_components)
  {
    dealii::Vector<double> values(n_components);
    std::istringstream     components(expression);
    std::string            component;
    unsigned int           c = 0;
    while (std::getline(components, component, ';'))
      {
        const auto first = component.find_first_not_of(" \t");
        const auto last  = component.find_last_not_of(" \t");
        if (first == std::string::npos || c == n_components)
          return std::nullopt;
        const std::string number = component.substr(first, last - first + 1);
        std::size_t       used   = 0;
        try
          {
            values[c++] = std::stod(number, &used);
          }
        catch (const std::exception &)
          {
            return std::nullopt;
          }
        if (used != number.size())
          return std::nullopt;
      }
    if (c != n_components)
      return std::nullopt;
    return values;
  }
} // namespace dlmfd
