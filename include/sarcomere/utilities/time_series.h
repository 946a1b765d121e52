// A load's time course measured or computed elsewhere: a text file of two
// columns, time and value, interpolated linearly (doc/inputs.md, "Time
// series").
#ifndef sarcomere_utilities_time_series_h
#define sarcomere_utilities_time_series_h

#include <sarcomere/utilities/space_time_function.h>

#include <string>
#include <vector>

namespace sarcomere
{
  class TimeSeries : public TimeFunction
  {
  public:
    // Reads `file`: one (time, value) row per line, '#' starts a comment.
    // Every error names `entry` and the file: a file that cannot be read, a
    // token that is not a finite number, a row without exactly two numbers,
    // times that do not increase, fewer than two rows.
    TimeSeries(const std::string &file, const std::string &entry);

    // The value at t, linear between the rows; outside the file's times the
    // first or the last value (check_covers() keeps a run inside).
    double
    value(const double t) const override;

    // Throws, naming the entry, the file and `end_entry`, unless the file's
    // times cover [0, end_time].
    void
    check_covers(const double end_time, const std::string &end_entry) const;

    const std::vector<double> &
    get_times() const
    {
      return times;
    }

  private:
    std::string         file, entry;
    std::vector<double> times, values;
  };
} // namespace sarcomere

#endif
