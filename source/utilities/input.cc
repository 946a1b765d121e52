#include <deal.II/base/exceptions.h>
#include <deal.II/base/utilities.h>
#include <deal.II/lac/vector.h>

#include <sarcomere/utilities/input.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace sarcomere
{
  std::string
  resolve_path(const std::string &directory, const std::string &path)
  {
    const std::filesystem::path p(path);
    return p.is_absolute() ? path : (std::filesystem::path(directory) / p).string();
  }

  template <int dim>
  std::unique_ptr<FunctionParser<dim>>
  make_function_parser(const std::string &expression,
                       const unsigned int n_components,
                       const std::string &variables,
                       const std::string &entry)
  {
    const auto components = Utilities::split_string_list(expression, ';');
    AssertThrow(components.size() == n_components,
                ExcMessage(entry + " = '" + expression + "' must have " +
                           std::to_string(n_components) +
                           " expression(s) separated by ';', it has " +
                           std::to_string(components.size()) + "."));
    const bool time_dependent =
      Utilities::split_string_list(variables).size() == dim + 1;
    auto parser = std::make_unique<FunctionParser<dim>>(n_components);
    try
      {
        parser->initialize(variables,
                           components,
                           {{"pi", numbers::PI}},
                           time_dependent);
        // muParser parses lazily: evaluate once so that errors show here.
        Vector<double> values(n_components);
        parser->vector_value(Point<dim>(), values);
      }
    catch (const std::exception &exc)
      {
        AssertThrow(false,
                    ExcMessage(entry + " = '" + expression +
                               "' is not a valid expression of " + variables +
                               ": " + error_message(exc)));
      }
    return parser;
  }

  template std::unique_ptr<FunctionParser<3>>
  make_function_parser<3>(const std::string &,
                          const unsigned int,
                          const std::string &,
                          const std::string &);

  std::string
  error_message(const std::exception &exc)
  {
    if (const auto *deal_exc = dynamic_cast<const ExceptionBase *>(&exc))
      {
        std::ostringstream info;
        deal_exc->print_info(info);
        std::string message = Utilities::trim(info.str());
        // deal.II prefixes the additional information of some exceptions.
        const std::string prefix = "The violated condition was:";
        if (message.rfind("Additional information:", 0) == 0)
          message = Utilities::trim(message.substr(23));
        if (message.find(prefix) == 0)
          message = Utilities::trim(message.substr(message.find('\n') + 1));
        return message;
      }
    return exc.what();
  }

  std::vector<double>
  read_numbers(const std::string &file, const std::string &entry)
  {
    std::ifstream in(file);
    AssertThrow(in.good(),
                ExcMessage("Cannot open " + file + " (" + entry + ")."));
    std::vector<double> values;
    std::string         line;
    unsigned int        line_number = 0;
    while (std::getline(in, line))
      {
        ++line_number;
        line = line.substr(0, line.find('#'));
        std::istringstream words(line);
        std::string        word;
        while (words >> word)
          {
            std::size_t used  = 0;
            double      value = 0;
            try
              {
                value = std::stod(word, &used);
              }
            catch (...)
              {}
            AssertThrow(used == word.size() && std::isfinite(value),
                        ExcMessage("Line " + std::to_string(line_number) +
                                   " of " + file + " (" + entry + "): '" +
                                   word + "' is not a number."));
            values.push_back(value);
          }
      }
    return values;
  }
} // namespace sarcomere
