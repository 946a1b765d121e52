// Time series (doc/inputs.md): the reader of two-column text files
// (time, value), its linear interpolation, and each error with its message
// naming the entry and the file; then, through the executable, Boundary
// conditions/Pressure source = time series: the applied_pressure column is
// the interpolated file, and a file that does not cover Time/End time (or a
// missing file, or a file without its source) stops the run with a
// non-zero exit and one message.
#include <sarcomere/utilities/input.h>
#include <sarcomere/utilities/time_series.h>

#include <cmath>
#include <filesystem>
#include <sstream>

#include "tests.h"

using namespace sarcomere;

namespace
{
  const std::string entry = "Boundary conditions/Pressure file";

  // The message of reading `content` as a series (or "no error").
  void
  read(const std::string &name,
       const std::string &content,
       const double       end_time = 1.)
  {
    write_file(name, content);
    try
      {
        const TimeSeries series(name, entry);
        series.check_covers(end_time, "Time/End time");
        deallog << name << ": no error" << std::endl;
      }
    catch (const std::exception &exc)
      {
        deallog << name << ": " << error_message(exc) << std::endl;
      }
  }

  // Runs the box with a time-series pressure and `settings`; logs the exit
  // status and (for a failed run) the output, without the working
  // directory.
  int
  run(const std::string &name, const std::string &settings)
  {
    write_file(name + ".prm",
               "subsection Mesh\n  set Subdivisions = 2, 1, 1\nend\n"
               "subsection Finite element\n  set Polynomial degree = 1\nend\n"
               "subsection Boundary conditions\n  set Dirichlet = 0: xyz\n"
               "  set Pressure boundary ids = 1\n" +
                 settings +
                 "end\n"
                 "subsection Time\n  set End time = 1\n"
                 "  set Time step = 0.25\nend\n"
                 "subsection Output\n  set Directory = " +
                 name +
                 "\n  set Write VTU = false\n  set Print timing = false\n"
                 "end\n");
    std::string output;
    const int   status = run_sarcomere(name + ".prm --quiet", output);
    deallog << name << ": exit status " << status << std::endl;
    if (status != 0)
      deallog << Utilities::trim(replace_all(
                   output, std::filesystem::current_path().string() + "/", ""))
              << std::endl;
    return status;
  }
} // namespace

int
main()
{
  LogInitializer log(6, /*with_mpi=*/false);

  // Interpolation: comments, blank lines, any spacing; linear between the
  // rows, the end values outside.
  write_file("good.txt",
             "# time [s]  pressure [Pa]\n"
             "0     0\n\n"
             "0.25\t1000   # rising\n"
             "  0.5 1500\n"
             "1e0  -500\n");
  const TimeSeries series("good.txt", entry);
  series.check_covers(1., "Time/End time");
  for (const double t : {-1., 0., 0.1, 0.25, 0.3, 0.5, 0.75, 1., 2.})
    deallog << "p(" << t << ") = " << series.value(t) << std::endl;

  // Linear data are reproduced to round-off between irregular rows.
  std::ostringstream linear;
  linear << std::setprecision(17);
  for (double t = 0; t < 1.05; t += 0.013 + 0.01 * std::sin(t * 7))
    linear << t << ' ' << 3. - 2. * t << '\n';
  linear << 1.2 << ' ' << 3. - 2.4 << '\n';
  write_file("linear.txt", linear.str());
  const TimeSeries line("linear.txt", entry);
  double           error = 0;
  for (double t = 0; t <= 1; t += 1e-3)
    error = std::max(error, std::abs(line.value(t) - (3. - 2. * t)));
  deallog << "linear data reproduced to 1e-14: "
          << (error < 1e-14 ? "yes" : "NO") << std::endl;

  // Each error.
  try
    {
      const TimeSeries missing("missing.txt", entry);
    }
  catch (const std::exception &exc)
    {
      deallog << "missing.txt: " << error_message(exc) << std::endl;
    }
  std::filesystem::create_directories("a_directory.txt");
  try
    {
      const TimeSeries directory("a_directory.txt", entry);
    }
  catch (const std::exception &exc)
    {
      deallog << "a_directory.txt: " << error_message(exc) << std::endl;
    }
  read("word.txt", "0 0\n0.5 high\n1 0\n");
  read("nan.txt", "0 0\n0.5 nan\n1 0\n");
  read("three.txt", "0 0\n0.5 1 2\n1 0\n");
  read("one.txt", "0 0\n0.5\n1 0\n");
  read("equal.txt", "0 0\n0.5 1\n0.5 2\n1 0\n");
  read("decreasing.txt", "0 0\n0.5 1\n0.4 2\n1 0\n");
  read("empty.txt", "# nothing but a comment\n\n");
  read("single.txt", "0 1\n");
  read("short.txt", "0 0\n0.8 1\n");
  read("late.txt", "0.1 0\n1 1\n");
  read("exact.txt", "0 0\n1 1\n");

  // Through the scene: p from good.txt at t = 0, 0.25, ..., 1.
  if (run("series",
          "  set Pressure source = time series\n"
          "  set Pressure file = good.txt\n") == 0)
    {
      std::istringstream in(read_file("series/statistics.csv"));
      std::string        header, row;
      std::getline(in, header);
      std::size_t column = 0;
      {
        std::istringstream names(header);
        for (std::string name;
             std::getline(names, name, ',') && name != "applied_pressure";)
          ++column;
      }
      bool same = true;
      while (std::getline(in, row))
        {
          std::istringstream  fields(row);
          std::string         field;
          std::vector<double> values;
          while (std::getline(fields, field, ','))
            values.push_back(std::stod(field));
          same = same && std::abs(values[column] - series.value(values[1])) <=
                           1e-9 * 1500;
        }
      deallog << "series: applied_pressure = the file at each row's time: "
              << (same ? "yes" : "NO") << std::endl;
    }
  run("series_short",
      "  set Pressure source = time series\n"
      "  set Pressure file = short.txt\n");
  run("series_missing",
      "  set Pressure source = time series\n"
      "  set Pressure file = missing.txt\n");
  run("series_no_file", "  set Pressure source = time series\n");
  run("series_no_source", "  set Pressure file = good.txt\n");
}
