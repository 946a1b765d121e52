#include <deal.II/base/exceptions.h>

#include <sarcomere/postprocessing/statistics.h>
#include <sarcomere/utilities/output_file.h>

#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <sstream>

namespace sarcomere
{
  namespace
  {
    std::string
    header(const std::vector<std::string> &names)
    {
      std::string line;
      for (unsigned int c = 0; c < names.size(); ++c)
        line += (c ? "," : "") + names[c];
      return line + '\n';
    }

    // A CSV field: quoted if it holds a comma or a quote.
    std::string
    csv_field(const std::string &text)
    {
      if (text.find_first_of(",\"") == std::string::npos)
        return text;
      std::string quoted = "\"";
      for (const char c : text)
        quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
      return quoted + '"';
    }
  } // namespace

  std::string
  unit_name(const Quantity quantity, const std::string &units)
  {
    // length, stress, time, force, volume, flow, energy
    static const std::map<std::string, std::vector<std::string>> systems = {
      {"SI", {"m", "Pa", "s", "N", "m^3", "m^3/s", "J"}},
      // kPa mm^2 = mN, kPa mm^3 = uJ
      {"mm-kPa-s", {"mm", "kPa", "s", "mN", "mm^3", "mm^3/s", "uJ"}},
      {"unspecified",
       {"length unit",
        "stress unit",
        "time unit",
        "stress unit*length unit^2",
        "length unit^3",
        "length unit^3/time unit",
        "stress unit*length unit^3"}}};
    const auto system = systems.find(units);
    AssertThrow(system != systems.end(),
                dealii::ExcMessage("Output/Units: unknown unit system '" +
                                   units + "'."));
    const auto &u = system->second;
    switch (quantity)
      {
        case Quantity::none:
          return "-";
        case Quantity::length:
          return u[0];
        case Quantity::stress:
          return u[1];
        case Quantity::time:
          return u[2];
        case Quantity::force:
          return u[3];
        case Quantity::volume:
          return u[4];
        case Quantity::flow:
          return u[5];
        case Quantity::energy:
          return u[6];
      }
    return "-";
  }

  void
  StatisticsFile::set_columns(const std::vector<StatisticsColumn> &columns,
                              const std::string                   &units)
  {
    names.clear();
    column_table = "column,unit,description\n";
    for (const StatisticsColumn &c : columns)
      {
        names.push_back(c.name);
        column_table += csv_field(c.name) + ',' +
                        csv_field(unit_name(c.quantity, units)) + ',' +
                        csv_field(c.description) + '\n';
      }
  }

  void
  StatisticsFile::write_column_table() const
  {
    const std::string path =
      (std::filesystem::path(file).parent_path() / "statistics_columns.csv")
        .string();
    write_file_atomically(path,
                          [&](std::ostream &out) { out << column_table; });
  }

  void
  StatisticsFile::start(const std::string &file_name)
  {
    file = file_name;
    rows = 0;
    write_file_atomically(file,
                          [&](std::ostream &out) { out << header(names); });
    write_column_table();
  }

  void
  StatisticsFile::resume(const std::string &file_name,
                         const unsigned int n_rows)
  {
    file = file_name;
    std::ifstream            in(file);
    std::vector<std::string> lines;
    std::string              line;
    while (lines.size() < n_rows + 1 && std::getline(in, line))
      lines.push_back(line + '\n');
    AssertThrow(lines.size() == n_rows + 1 && lines[0] == header(names),
                dealii::ExcMessage("Cannot resume: " + file +
                                   " does not hold the header and the " +
                                   std::to_string(n_rows) +
                                   " rows of the checkpoint."));
    write_file_atomically(file, [&](std::ostream &out) {
      for (const std::string &l : lines)
        out << l;
    });
    write_column_table();
    rows = n_rows;
  }

  void
  StatisticsFile::add_row(const std::vector<double> &values)
  {
    AssertDimension(values.size(), names.size());
    std::ostringstream line;
    line << std::setprecision(10);
    for (unsigned int c = 0; c < values.size(); ++c)
      line << (c ? "," : "") << values[c];
    line << '\n';
    append_to_file(file, line.str());
    ++rows;
  }
} // namespace sarcomere
