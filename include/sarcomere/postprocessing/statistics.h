// statistics.csv: a header row, then one row per accepted step.
#ifndef sarcomere_postprocessing_statistics_h
#define sarcomere_postprocessing_statistics_h

#include <string>
#include <vector>

namespace sarcomere
{
  class StatisticsFile
  {
  public:
    void
    set_columns(const std::vector<std::string> &names);
    const std::vector<std::string> &
    columns() const
    {
      return names;
    }
    // Appends a row and rewrites `file` (written to a temporary file first
    // and renamed, so that an interrupted run leaves a complete table).
    void
    add_row(const std::vector<double> &values, const std::string &file);

  private:
    std::vector<std::string>         names;
    std::vector<std::vector<double>> rows;
  };
} // namespace sarcomere

#endif
