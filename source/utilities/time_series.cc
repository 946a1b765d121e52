#include <deal.II/base/exceptions.h>

#include <sarcomere/utilities/input.h>
#include <sarcomere/utilities/time_series.h>

#include <algorithm>
#include <iomanip>
#include <sstream>

namespace sarcomere
{
  using namespace dealii;

  TimeSeries::TimeSeries(const std::string &file, const std::string &entry)
    : file(file)
    , entry(entry)
  {
    const std::string where = " of " + file + " (" + entry + "): ";
    for (const auto &[line, numbers] : read_number_rows(file, entry))
      {
        std::ostringstream message;
        message << std::setprecision(12) << "Line " << line << where;
        if (numbers.size() != 2)
          {
            message << numbers.size()
                    << (numbers.size() == 1 ? " number" : " numbers")
                    << "; a time series has two columns, the time and the "
                       "value.";
            AssertThrow(false, ExcMessage(message.str()));
          }
        if (!times.empty() && !(numbers[0] > times.back()))
          {
            message << "the time " << numbers[0] << " does not follow the time "
                    << times.back()
                    << " of the row before: the times must increase.";
            AssertThrow(false, ExcMessage(message.str()));
          }
        times.push_back(numbers[0]);
        values.push_back(numbers[1]);
      }
    AssertThrow(times.size() >= 2,
                ExcMessage(file + " (" + entry + ") has " +
                           (times.empty() ?
                              std::string("no (time, value) row") :
                              std::string("one (time, value) row")) +
                           "; a time series needs at least two."));
  }

  double
  TimeSeries::value(const double t) const
  {
    if (!(t > times.front()))
      return values.front();
    if (!(t < times.back()))
      return values.back();
    // times[i - 1] < t <= times[i]
    const std::size_t i =
      std::lower_bound(times.begin(), times.end(), t) - times.begin();
    const double s = (t - times[i - 1]) / (times[i] - times[i - 1]);
    return (1. - s) * values[i - 1] + s * values[i];
  }

  void
  TimeSeries::check_covers(const double       end_time,
                           const std::string &end_entry) const
  {
    std::ostringstream message;
    message << std::setprecision(12) << entry << ": " << file
            << " holds the times " << times.front() << " to " << times.back()
            << ", but the run goes from 0 to " << end_entry << " = " << end_time
            << ": the file must cover the whole run.";
    AssertThrow(times.front() <= 0 && times.back() >= end_time,
                ExcMessage(message.str()));
  }
} // namespace sarcomere
