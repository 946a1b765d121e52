// statistics.csv: a header row of column names, then one row per accepted
// step (and the initial state, step 0), appended and flushed as the run
// goes (a fault never loses the rows already written). Every column is
// declared once, with its quantity and meaning; statistics_columns.csv next
// to it lists them with their units (doc/output.md).
#ifndef sarcomere_postprocessing_statistics_h
#define sarcomere_postprocessing_statistics_h

#include <string>
#include <vector>

namespace sarcomere
{
  // What a column measures; its unit follows from the scene's Output/Units.
  enum class Quantity
  {
    none, // a count or a code: no unit
    time,
    length,
    stress, // also pressure
    force,
    volume,
    flow,  // volume per time
    energy // stress times volume
  };

  // The unit of `quantity` in the unit system `units` (Output/Units: SI,
  // mm-kPa-s or unspecified).
  std::string
  unit_name(const Quantity quantity, const std::string &units);

  struct StatisticsColumn
  {
    std::string name;
    Quantity    quantity;
    std::string description;
  };

  class StatisticsFile
  {
  public:
    void
    set_columns(const std::vector<StatisticsColumn> &columns,
                const std::string                   &units);
    const std::vector<std::string> &
    columns() const
    {
      return names;
    }

    // Starts the table in `file`: the header alone, and the column table
    // (statistics_columns.csv in the same folder).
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
    std::string              column_table; // statistics_columns.csv
    std::string              file;
    unsigned int             rows = 0;

    void
    write_column_table() const;
  };
} // namespace sarcomere

#endif
