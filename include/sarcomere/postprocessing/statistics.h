// statistics.csv: a header row, then one row per accepted step, appended and
// flushed as the run goes (a fault never loses the rows already written).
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

    // Starts the table in `file`: the header alone.
    void
    start(const std::string &file);

    // Continues the table of an interrupted run: keeps the header and its
    // first `n_rows` rows, drops any later ones.
    void
    resume(const std::string &file, const unsigned int n_rows);

    // Appends a row.
    void
    add_row(const std::vector<double> &values);

    unsigned int
    n_rows() const
    {
      return rows;
    }

  private:
    std::vector<std::string> names;
    std::string              file;
    unsigned int             rows = 0;
  };
} // namespace sarcomere

#endif
