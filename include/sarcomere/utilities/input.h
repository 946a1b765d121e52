// Small helpers for reading scenes: paths, expressions, number files, named
// choices and error messages. Nothing here knows the scene.
#ifndef sarcomere_utilities_input_h
#define sarcomere_utilities_input_h

#include <deal.II/base/exceptions.h>
#include <deal.II/base/function_parser.h>

#include <exception>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace sarcomere
{
  using namespace dealii;

  // `path` if absolute, else `directory`/`path`.
  std::string
  resolve_path(const std::string &directory, const std::string &path);

  // A FunctionParser of `n_components` ';'-separated expressions in
  // `variables` (e.g. "x,y,z" or "x,y,z,t", the last one being time). A
  // syntax error or a wrong number of components names `entry`.
  template <int dim>
  std::unique_ptr<FunctionParser<dim>>
  make_function_parser(const std::string &expression,
                       const unsigned int n_components,
                       const std::string &variables,
                       const std::string &entry);

  // The numbers of a text file ('#' starts a comment); an unreadable file or
  // a token that is not a finite number is an error naming `entry`.
  std::vector<double>
  read_numbers(const std::string &file, const std::string &entry);

  // The message of an exception without deal.II's file/line banner.
  std::string
  error_message(const std::exception &exc);

  // A choice of a .prm selection entry: the names and the values they stand
  // for, in one table, so that a name maps to exactly one value and the
  // pattern lists exactly the names that map.
  template <typename Value>
  class NamedChoice
  {
  public:
    NamedChoice(std::vector<std::pair<std::string, Value>> table)
      : table(std::move(table))
    {}

    // "a|b|c", for Patterns::Selection.
    std::string
    pattern() const
    {
      std::string names;
      for (const auto &[name, value] : table)
        names += (names.empty() ? "" : "|") + name;
      return names;
    }

    // The value of `name`; an unknown name is an error naming `entry`.
    Value
    operator()(const std::string &name, const std::string &entry) const
    {
      for (const auto &[known, value] : table)
        if (known == name)
          return value;
      AssertThrow(false,
                  ExcMessage(entry + " = '" + name + "' is not one of " +
                             pattern() + "."));
      return table.front().second;
    }

  private:
    std::vector<std::pair<std::string, Value>> table;
  };
} // namespace sarcomere

#endif
