// Fibres from files: Land et al. 2015 Problem 3 (coarse) with its helix
// fibres read per vertex from a text file, from a VTU (inline base64, zlib,
// points in a permuted order) and from an XDMF file with HDF5 heavy data
// (tests/data, scripts/make_test_fields.py): the three runs give the same
// apex positions (statistics.csv) to 1e-10 mm.
#include <cmath>
#include <sstream>
#include <vector>

#include "tests.h"

namespace
{
  const std::string source = SARCOMERE_SOURCE_DIR;

  // The last row's values of the columns of statistics.csv whose names
  // start with `prefix`.
  std::vector<double>
  last_values(const std::string &csv, const std::string &prefix)
  {
    std::istringstream       in(csv);
    std::string              line, last;
    std::vector<std::string> names;
    std::getline(in, line);
    for (const std::string &name : Utilities::split_string_list(line, ','))
      names.push_back(name);
    while (std::getline(in, line))
      if (!Utilities::trim(line).empty())
        last = line;
    const auto          values = Utilities::split_string_list(last, ',');
    std::vector<double> result;
    for (unsigned int i = 0; i < names.size() && i < values.size(); ++i)
      if (names[i].rfind(prefix, 0) == 0)
        result.push_back(std::stod(values[i]));
    return result;
  }
} // namespace

int
main()
{
  LogInitializer log(6, /*with_mpi=*/false);

  const std::vector<std::pair<std::string, std::string>> files = {
    {"text", "problem3_fibres.txt"},
    {"vtu", "problem3_fibres.vtu"},
    {"xdmf", "problem3_fibres.xdmf"}};
  std::vector<std::vector<double>> apex;
  for (const auto &[name, file] : files)
    {
      std::string output;
      const int   status = run_sarcomere(
        source +
          "/tests/land2015_problem3_coarse.prm --set Fibres/Source=file"
            " --set \"Fibres/File name=" +
          source + "/tests/data/" + file + "\" --set Output/Directory=run_" +
          name,
        output);
      apex.push_back(
        last_values(read_file("run_" + name + "/statistics.csv"), "apex"));
      deallog << name << ": exit status " << status << ", "
              << apex.back().size() << " apex values:";
      for (const double x : apex.back())
        deallog << ' ' << (std::abs(x) < 1e-6 ? 0. : x);
      deallog << std::endl;
    }
  for (unsigned int r = 1; r < apex.size(); ++r)
    {
      double difference = apex[r].size() == apex[0].size() ? 0 : 1e300;
      for (unsigned int i = 0; i < apex[r].size() && i < apex[0].size(); ++i)
        difference = std::max(difference, std::abs(apex[r][i] - apex[0][i]));
      deallog << files[r].first << " against text: apex positions "
              << (!apex[0].empty() && difference <= 1e-10 ? "agree" : "DIFFER")
              << " to 1e-10 mm" << std::endl;
    }
}
