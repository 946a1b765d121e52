#include <deal.II/base/exceptions.h>

#include <deal.II/base/utilities.h>

#include <sarcomere/output/checkpoint.h>
#include <sarcomere/utilities/output_file.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include <boost/archive/binary_iarchive.hpp>
#include <boost/archive/binary_oarchive.hpp>
#include <boost/serialization/map.hpp>
#include <boost/serialization/string.hpp>
#include <boost/serialization/utility.hpp>
#include <boost/serialization/vector.hpp>

namespace sarcomere
{
  using namespace dealii;

  namespace
  {
    // Marks a checkpoint that was written to its end.
    const std::string end_mark = "sarcomere checkpoint end";
  } // namespace

  std::string
  checkpoint_suffix(const unsigned int rank, const unsigned int n_ranks)
  {
    return n_ranks == 1 ? ".bin" :
                          "-rank" + Utilities::int_to_string(rank, 4) + "of" +
                            Utilities::int_to_string(n_ranks, 4) + ".bin";
  }

  std::vector<std::string>
  checkpoint_files(const std::string &directory, const std::string &suffix)
  {
    std::vector<std::string> files;
    if (!std::filesystem::is_directory(directory))
      return files;
    for (const auto &entry : std::filesystem::directory_iterator(directory))
      {
        const std::string name = entry.path().filename().string();
        if (name.rfind("checkpoint-", 0) == 0 &&
            name.size() == 16 + suffix.size() && name.substr(16) == suffix)
          files.push_back(entry.path().string());
      }
    std::sort(files.begin(), files.end()); // fixed-width step numbers
    return files;
  }

  void
  write_checkpoint(const std::string &directory,
                   const Checkpoint  &checkpoint,
                   const std::string &suffix)
  {
    const std::string file = directory + "/checkpoint-" +
                             Utilities::int_to_string(checkpoint.step, 5) +
                             suffix;
    write_file_atomically(file, [&](std::ostream &out) {
      boost::archive::binary_oarchive archive(out);
      archive << checkpoint << end_mark;
    });
    std::vector<std::string> files = checkpoint_files(directory, suffix);
    for (unsigned int i = 0; i + 2 < files.size(); ++i)
      std::filesystem::remove(files[i]);
  }

  Checkpoint
  read_newest_checkpoint(const std::string &directory,
                         const std::string &suffix,
                         const unsigned int max_step)
  {
    const std::vector<std::string> files = checkpoint_files(directory, suffix);
    std::string                    problems;
    for (auto file = files.rbegin(); file != files.rend(); ++file)
      {
        try
          {
            std::ifstream                   in(*file, std::ios::binary);
            boost::archive::binary_iarchive archive(in);
            Checkpoint                      checkpoint;
            std::string                     mark;
            archive >> checkpoint >> mark;
            if (mark == end_mark && checkpoint.step <= max_step)
              return checkpoint;
            if (mark == end_mark)
              continue;
          }
        catch (...)
          {}
        problems += " " + *file;
      }
    AssertThrow(false,
                ExcMessage(
                  "--resume: Output/Directory " + directory +
                  " holds no readable checkpoint" +
                  (suffix == ".bin" ?
                     std::string() :
                     " for this rank (checkpoint-NNNNN" + suffix + ")") +
                  (problems.empty() ? "" : " (unreadable:" + problems + ")") +
                  "; set Output/Checkpoint interval > 0 to write them, and "
                  "resume with the number of MPI ranks that wrote them."));
    return {};
  }
} // namespace sarcomere
