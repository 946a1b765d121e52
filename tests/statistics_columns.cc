// statistics.csv and statistics_columns.csv: the header names the columns
// that statistics_columns.csv lists (column,unit,description), in order,
// with the units of Output/Units; the first row is the initial state (step
// 0, t = 0, no Newton iterations); the prescribed loads are columns at each
// step's time: applied_pressure = Boundary conditions/Pressure (0.004 t on
// the pressure boundary), prescribed_tension = Ta (60 t) or the twitch
// T_max s(t - Td).
#include <cmath>
#include <functional>
#include <map>
#include <sstream>

#include "tests.h"

namespace
{
  const std::string beam = "subsection Mesh\n"
                           " set Upper corner = 10, 1, 1\n"
                           " set Subdivisions = 5, 1, 1\nend\n"
                           "subsection Fibres\n set Direction = 1; 0; 0\nend\n"
                           "subsection Boundary conditions\n"
                           " set Dirichlet = 0: xyz\nend\n"
                           "subsection Time\n set End time = 0.4\n"
                           " set Time step = 0.2\nend\n"
                           "subsection Output\n set Print timing = false\n"
                           " set Write VTU = false\nend\n"
                           "subsection Postprocessing\n"
                           " set Points = tip: 10, 0.5, 1\nend\n";

  std::vector<std::vector<std::string>>
  read_csv(const std::string &file)
  {
    std::vector<std::vector<std::string>> rows;
    std::istringstream                    in(read_file(file));
    for (std::string line; std::getline(in, line);)
      {
        std::vector<std::string> fields;
        std::string              field;
        bool                     quoted = false;
        for (const char c : line)
          if (c == '"')
            quoted = !quoted;
          else if (c == ',' && !quoted)
            {
              fields.push_back(field);
              field.clear();
            }
          else
            field += c;
        fields.push_back(field);
        rows.push_back(fields);
      }
    return rows;
  }

  // Runs the beam with `settings` into `directory`; prints the columns with
  // their units, checks the table against the header and returns the rows
  // of statistics.csv by column name.
  std::map<std::string, std::vector<double>>
  run(const std::string &directory, const std::string &settings)
  {
    std::string output;
    const int   status = run_sarcomere(
      "scene.prm --set Output/Directory=" + directory + " " + settings, output);
    const auto statistics = read_csv(directory + "/statistics.csv");
    const auto table      = read_csv(directory + "/statistics_columns.csv");
    deallog << directory << ": exit status " << status << ", "
            << statistics.size() - 1 << " rows" << std::endl;
    bool same =
      !statistics.empty() && !table.empty() &&
      table[0] == std::vector<std::string>{"column", "unit", "description"} &&
      table.size() == statistics[0].size() + 1;
    for (unsigned int c = 1; same && c < table.size(); ++c)
      {
        same = table[c].size() == 3 && table[c][0] == statistics[0][c - 1] &&
               !table[c][2].empty();
        deallog << "  " << table[c][0] << " [" << table[c][1] << "]"
                << std::endl;
      }
    deallog << "  statistics_columns.csv lists the header's columns in order, "
               "each described: "
            << (same ? "yes" : "NO") << std::endl;
    std::map<std::string, std::vector<double>> columns;
    for (unsigned int r = 1; r < statistics.size(); ++r)
      for (unsigned int c = 0; c < statistics[0].size(); ++c)
        columns[statistics[0][c]].push_back(std::stod(statistics[r][c]));
    return columns;
  }

  void
  check_initial_row(std::map<std::string, std::vector<double>> &columns)
  {
    deallog << "  row 0: step " << columns["step"][0] << ", time "
            << columns["time"][0] << ", Newton iterations "
            << columns["newton_iterations"][0] << ", tip "
            << columns["tip:x"][0] << ' ' << columns["tip:y"][0] << ' '
            << columns["tip:z"][0] << std::endl;
  }

  void
  check_load(std::map<std::string, std::vector<double>> &columns,
             const std::string                          &name,
             const std::function<double(double)>        &expected)
  {
    double deviation = columns[name].empty() ? 1 : 0;
    for (unsigned int r = 0; r < columns[name].size(); ++r)
      deviation =
        std::max(deviation,
                 std::abs(columns[name][r] - expected(columns["time"][r])) /
                   std::max(1., std::abs(expected(columns["time"][r]))));
    // statistics.csv holds 10 significant digits.
    deallog << "  " << name << " = the prescribed load at each row's time: "
            << (deviation < 1e-9 ? "yes" : "NO") << std::endl;
  }
} // namespace

int
main()
{
  LogInitializer log(6, /*with_mpi=*/false);
  write_file("scene.prm", beam);

  auto pressure = run("pressure",
                      "--set \"Output/Units=mm-kPa-s\" --set \"Boundary "
                      "conditions/Pressure boundary ids=4\" --set \"Boundary "
                      "conditions/Pressure=0.004 * t\"");
  check_initial_row(pressure);
  check_load(pressure, "applied_pressure", [](double t) { return 0.004 * t; });

  auto tension = run("tension",
                     "--set \"Output/Units=SI\" --set \"Active law/Type="
                     "prescribed tension\" --set \"Active law/prescribed "
                     "tension/Tension=60 * t\"");
  check_initial_row(tension);
  check_load(tension, "prescribed_tension", [](double t) { return 60 * t; });
  check_load(tension, "mean_active_stress", [](double t) { return 60 * t; });

  // The twitch at Td = 0: T_max (t / tau) exp(1 - t / tau), tau = 0.2.
  auto twitch = run("twitch",
                    "--set \"Active law/Type=twitch tension\" --set \"Active "
                    "law/twitch tension/Time to peak=0.2\" --set \"Active "
                    "law/twitch tension/Peak tension=5\" --set "
                    "\"Activation/Depolarization time=0\"");
  check_load(twitch, "prescribed_tension", [](double t) {
    return t > 0 ? 5 * t / 0.2 * std::exp(1 - t / 0.2) : 0.;
  });
}
