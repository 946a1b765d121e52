// Bad .vtu and .xdmf field files: each case runs the sarcomere executable on
// Land Problem 3 (coarse) with Fibres/Source = file and must end with a
// non-zero exit and one clear message naming the file, the array or the
// entry and what is wrong.
#include <filesystem>

#include "tests.h"

namespace
{
  const std::string source = SARCOMERE_SOURCE_DIR;

  void
  run_case(const std::string &name,
           const std::string &file,
           const std::string &extra = "")
  {
    std::string output;
    const int   status = run_sarcomere(
      source +
        "/tests/land2015_problem3_coarse.prm --set Fibres/Source=file "
          "--set \"Fibres/File name=" +
        file + "\" --set Output/Directory=run " + extra,
      output);
    output =
      replace_all(output, std::filesystem::current_path().string() + "/", "");
    output = replace_all(output, source + "/", "");
    deallog << name << ": exit status " << status << std::endl
            << Utilities::trim(output) << std::endl;
  }
} // namespace

int
main()
{
  LogInitializer    log(6, /*with_mpi=*/false);
  const std::string data = source + "/tests/data/";

  run_case("missing array",
           data + "problem3_fibres.vtu",
           "--set \"Fibres/Array name=fibers\"");
  run_case("wrong number of components",
           data + "problem3_fibres.xdmf",
           "--set \"Fibres/Array name=depolarization_time\"");
  run_case("non-finite value", data + "bad/nan.vtu");
  run_case("array of the wrong size", data + "bad/short_array.vtu");
  run_case("truncated VTU", data + "bad/truncated.vtu");
  run_case("corrupt zlib data", data + "bad/corrupt_zlib.vtu");
  run_case("missing HDF5 file", data + "bad/missing_h5.xdmf");
  run_case("mesh vertex without a point in the file",
           data + "problem3_fibres.vtu",
           "--set \"Mesh/Ellipsoid epicardial radii=10.5, 20\"");
  write_file("not_xml.vtu", "solid 1 2 3\n");
  run_case("not a VTU file",
           std::filesystem::current_path().string() + "/not_xml.vtu");
  run_case("missing file", "no_such_file.xdmf");
}
