// A scene with Activation/Depolarization time source = eikonal: the
// twitching beam of tests/beam_twitch_coarse.prm (expression Td = 0.01 +
// x / 0.5) for 0.1 s, once with that expression and once stimulated on its
// face x = 0 (boundary id 0) at t0 = 0.01 with v = 0.5. On a box the two
// fields agree to round-off, and so must every column of statistics.csv:
// on one process, and on two (where every rank computes Td on its copy of
// the whole mesh, artificial cells included).
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <vector>

#include "tests.h"

namespace
{
  // Runs the scene with the expression and with the eikonal source, both
  // started by `launcher`, into the folders NAME_expression and
  // NAME_eikonal, and compares their statistics.csv: every number
  // within 1e-9 relative, but the final Newton residual, which is round-off
  // itself: within 1e-10 absolute (the residuals are ~1e-3 at the start of
  // a step).
  void
  compare(const std::string &name, const std::string &launcher)
  {
    const std::string scene = launcher + SARCOMERE_EXECUTABLE + " " +
                              SARCOMERE_SOURCE_DIR +
                              "/tests/beam_twitch_coarse.prm "
                              "--set \"Time/End time=0.1\" ";
    const std::string quiet             = " > /dev/null 2>&1";
    const int         expression_status = std::system(
      (scene + "--set Output/Directory=" + name + "_expression" + quiet)
        .c_str());
    const int eikonal_status =
      std::system((scene + "--set Output/Directory=" + name +
                   "_eikonal "
                   "--set \"Activation/Depolarization time source=eikonal\" "
                   "--set \"Activation/Eikonal/Stimulus boundary ids=0\" "
                   "--set \"Activation/Eikonal/Stimulus time=0.01\" "
                   "--set \"Activation/Eikonal/Conduction velocity=0.5\"" +
                   quiet)
                    .c_str());
    deallog << name << ": exit status: expression " << expression_status
            << ", eikonal " << eikonal_status << std::endl;

    const auto expression =
      read_statistics(name + "_expression/statistics.csv");
    const auto  eikonal = read_statistics(name + "_eikonal/statistics.csv");
    std::size_t rows =
      expression.empty() ? 0 : expression.begin()->second.size();
    bool same_shape = !expression.empty() && rows > 0;
    for (const auto &[name, column] : expression)
      same_shape = same_shape && eikonal.count(name) != 0 &&
                   column.size() == rows && eikonal.at(name).size() == rows;
    same_shape = same_shape && eikonal.size() == expression.size();
    bool agree = same_shape;
    for (const auto &[column_name, a] : expression)
      for (unsigned int i = 0; same_shape && i < rows; ++i)
        {
          const double b = eikonal.at(column_name)[i];
          agree          = agree && (column_name == "final_residual" ?
                                       std::abs(a[i] - b) <= 1e-10 :
                                       std::abs(a[i] - b) <= 1e-9 * std::abs(a[i]));
        }
    deallog << name << ": statistics.csv: " << rows
            << " rows; the same rows and columns: "
            << (same_shape ? "yes" : "NO")
            << "; the same numbers: " << (same_shape && agree ? "yes" : "NO")
            << std::endl;
    if (same_shape)
      deallog << name << ": eikonal: tip x at t = " << eikonal.at("time").back()
              << ": " << eikonal.at("tip:x").back() << " (0.01 at rest)"
              << std::endl;
  }
} // namespace

int
main()
{
  // Not an MPI process: it starts mpirun itself.
  LogInitializer log(6, /*with_mpi=*/false);
  compare("np1", "");
  compare("np2", "mpirun -np 2 --oversubscribe ");
}
