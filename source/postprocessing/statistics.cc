#include <deal.II/base/exceptions.h>

#include <sarcomere/postprocessing/statistics.h>

#include <cstdio>
#include <fstream>
#include <iomanip>

namespace sarcomere
{
  void
  StatisticsFile::set_columns(const std::vector<std::string> &column_names)
  {
    names = column_names;
    rows.clear();
  }

  void
  StatisticsFile::add_row(const std::vector<double> &values,
                          const std::string         &file)
  {
    AssertDimension(values.size(), names.size());
    rows.push_back(values);
    const std::string temporary = file + ".tmp";
    {
      std::ofstream out(temporary);
      AssertThrow(out.good(),
                  dealii::ExcMessage("Cannot write " + temporary + "."));
      for (unsigned int c = 0; c < names.size(); ++c)
        out << (c ? "," : "") << names[c];
      out << '\n' << std::setprecision(10);
      for (const auto &row : rows)
        {
          for (unsigned int c = 0; c < row.size(); ++c)
            out << (c ? "," : "") << row[c];
          out << '\n';
        }
    }
    AssertThrow(std::rename(temporary.c_str(), file.c_str()) == 0,
                dealii::ExcMessage("Cannot write " + file + "."));
  }
} // namespace sarcomere
