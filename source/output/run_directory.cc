#include <sarcomere/output/run_directory.h>
#include <sarcomere/utilities/input.h>

#include <filesystem>
#include <regex>

namespace sarcomere
{
  // The files a run writes into Output/Directory, and the temporary names
  // it writes them under (write_file_atomically: NAME.tmp.PID): these names
  // exactly, so that a user's solution-mine.vtu or notes.tmp.txt is not
  // taken for one.
  bool
  is_result_file(const std::string &name)
  {
    static const std::regex written(
      "(statistics\\.csv|statistics_columns\\.csv|parameters\\.prm|"
      "summary\\.txt|solution\\.pvd|solution-[0-9]{5,}(\\.[0-9]{4,})?\\.vtu|"
      "solution-[0-9]{5,}\\.pvtu|checkpoint-[0-9]{5,}(-rank[0-9]{4,}of[0-9]{4,})?"
      "\\.bin)(\\.tmp\\.[0-9]+)?");
    return std::regex_match(name, written);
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
