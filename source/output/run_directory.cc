#include <sarcomere/output/run_directory.h>
#include <sarcomere/utilities/input.h>

#include <filesystem>

namespace sarcomere
{
  namespace
  {
    bool
    ends_with(const std::string &name, const std::string &end)
    {
      return name.size() >= end.size() &&
             name.compare(name.size() - end.size(), end.size(), end) == 0;
    }

    bool
    starts_with(const std::string &name, const std::string &start)
    {
      return name.rfind(start, 0) == 0;
    }
  } // namespace

  // The files a run writes into Output/Directory, and the temporary names
  // it writes them under (write_file_atomically: NAME.tmp.PID).
  bool
  is_result_file(const std::string &name)
  {
    const auto written = [](const std::string &file) {
      return file == "statistics.csv" || file == "statistics_columns.csv" ||
             file == "parameters.prm" || file == "summary.txt" ||
             file == "solution.pvd" ||
             (starts_with(file, "solution-") &&
              (ends_with(file, ".vtu") || ends_with(file, ".pvtu"))) ||
             (starts_with(file, "checkpoint-") && ends_with(file, ".bin"));
    };
    const auto tmp = name.find(".tmp.");
    return written(name) ||
           (tmp != std::string::npos && written(name.substr(0, tmp)));
  }

  void
  check_inputs_outside_results(
    const std::string                                      &directory,
    const std::vector<std::pair<std::string, std::string>> &inputs)
  {
    std::error_code code;
    for (const auto &[input, what] : inputs)
      {
        if (input.empty() || !std::filesystem::exists(input, code))
          continue;
        const std::filesystem::path path(input);
        const auto folder = path.has_parent_path() ? path.parent_path() :
                                                     std::filesystem::path(".");
        AssertThrow(!is_result_file(path.filename().string()) ||
                      !std::filesystem::exists(directory, code) ||
                      !std::filesystem::equivalent(folder, directory, code),
                    ExcMessage(
                      input + " (" + what +
                      ") is in Output/Directory = " + directory +
                      " under a name of the files a run writes there: "
                      "the run would delete or overwrite it. Move it, or "
                      "choose another Output/Directory."));
      }
  }

  RunDirectory::RunDirectory(const std::string &directory, const MPI_Comm comm)
    : directory(directory)
    , comm(comm)
    , rank(Utilities::MPI::this_mpi_process(comm))
    , suffix(checkpoint_suffix(rank, Utilities::MPI::n_mpi_processes(comm)))
  {
    if (rank == 0)
      {
        std::filesystem::create_directories(directory);
        lock = std::make_unique<DirectoryLock>(directory);
      }
    MPI_Barrier(comm);
  }

  std::string
  RunDirectory::path(const std::string &name) const
  {
    return directory + "/" + name;
  }

  void
  RunDirectory::clear_results() const
  {
    if (rank == 0)
      for (const auto &entry : std::filesystem::directory_iterator(directory))
        if (entry.is_regular_file() &&
            is_result_file(entry.path().filename().string()))
          std::filesystem::remove(entry.path());
    MPI_Barrier(comm);
  }

  void
  RunDirectory::write_checkpoint(const Checkpoint &checkpoint) const
  {
    sarcomere::write_checkpoint(directory, checkpoint, suffix);
  }

  Checkpoint
  RunDirectory::read_checkpoint() const
  {
    // Every rank takes the newest step that all ranks wrote whole.
    Checkpoint  c;
    std::string problem;
    try
      {
        c                         = read_newest_checkpoint(directory, suffix);
        const unsigned int common = Utilities::MPI::min(c.step, comm);
        if (c.step != common)
          c = read_newest_checkpoint(directory, suffix, common);
      }
    catch (const std::exception &exc)
      {
        problem = error_message(exc);
      }
    AssertThrow(!Utilities::MPI::logical_or(!problem.empty(), comm),
                ExcMessage(problem.empty() ?
                             "--resume: another rank has no readable "
                             "checkpoint." :
                             problem));
    return c;
  }
} // namespace sarcomere
