#include <deal.II/base/exceptions.h>

#include <sarcomere/postprocessing/statistics.h>
#include <sarcomere/utilities/output_file.h>

#include <fstream>
#include <iomanip>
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
  } // namespace

  void
  StatisticsFile::set_columns(const std::vector<std::string> &column_names)
  {
    names = column_names;
  }

  void
  StatisticsFile::start(const std::string &file_name)
  {
    file = file_name;
    rows = 0;
    write_file_atomically(file,
                          [&](std::ostream &out) { out << header(names); });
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
