// Test support in the style of deal.II's own testsuite: deallog writes to a
// file named `output`, which ctest compares with NAME.output using numdiff.
#ifndef sarcomere_tests_h
#define sarcomere_tests_h

#include <deal.II/base/logstream.h>
#include <deal.II/base/mpi.h>
#include <deal.II/base/utilities.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

using namespace dealii;

// MPI (which the Trilinos linear algebra needs) for the life of a test.
struct MPIInitializer
{
  int                              argc = 0;
  char                           **argv = nullptr;
  Utilities::MPI::MPI_InitFinalize mpi{argc, argv};
};

// Initialises MPI (unless `with_mpi` is false: a test that starts mpirun
// itself must not be an MPI process), opens `output` and attaches deallog
// to it, without the time-dependent prefixes; numbers are printed with
// `digits` significant digits.
struct LogInitializer
{
  explicit LogInitializer(const unsigned int digits   = 6,
                          const bool         with_mpi = true)
    : mpi(with_mpi ? std::make_unique<MPIInitializer>() : nullptr)
    , file("output")
  {
    // As in the program: a failed assertion (Debug) throws.
    deal_II_exceptions::disable_abort_on_exception();
    deallog.precision(digits);
    deallog.attach(file, /*print_job_id=*/false);
    deallog.depth_console(0);
  }
  ~LogInitializer()
  {
    deallog.detach();
  }
  std::unique_ptr<MPIInitializer> mpi;
  std::ofstream                   file;
};

// Runs the installed `sarcomere` executable with the given arguments and
// returns its exit status; stdout and stderr go to `captured`.
inline int
run_sarcomere(const std::string &arguments, std::string &captured)
{
  const std::string command =
    std::string(SARCOMERE_EXECUTABLE) + " " + arguments + " 2>&1";
  FILE *pipe = popen(command.c_str(), "r");
  if (pipe == nullptr)
    return -1;
  std::array<char, 512> buffer;
  captured.clear();
  while (fgets(buffer.data(), buffer.size(), pipe) != nullptr)
    captured += buffer.data();
  const int status = pclose(pipe);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}


// The whole content of the file `name` (empty if it cannot be read).
inline std::string
read_file(const std::string &name)
{
  std::ifstream      in(name);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// The columns of a statistics.csv by name.
inline std::map<std::string, std::vector<double>>
read_statistics(const std::string &file)
{
  std::istringstream in(read_file(file));
  std::string        line;
  std::getline(in, line);
  std::vector<std::string> names;
  std::istringstream       header(line);
  for (std::string name; std::getline(header, name, ',');)
    names.push_back(name);
  std::map<std::string, std::vector<double>> columns;
  while (std::getline(in, line))
    {
      std::istringstream row(line);
      std::string        value;
      for (unsigned int c = 0;
           c < names.size() && std::getline(row, value, ',');
           ++c)
        columns[names[c]].push_back(std::stod(value));
    }
  return columns;
}

// Writes `content` to the file `name` in the working directory.
inline void
write_file(const std::string &name, const std::string &content)
{
  std::ofstream out(name);
  out << content;
}

// Replaces every occurrence of `from` in `text` by `to`.
inline std::string
replace_all(std::string text, const std::string &from, const std::string &to)
{
  for (std::size_t pos = text.find(from);
       !from.empty() && pos != std::string::npos;
       pos = text.find(from, pos + to.size()))
    text.replace(pos, from.size(), to);
  return text;
}

#endif
