#include <deal.II/base/exceptions.h>

#include <deal.II/base/utilities.h>

#include <sarcomere/solver/checkpoint.h>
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

  std::vector<std::string>
  checkpoint_files(const std::string &directory)
  {
    std::vector<std::string> files;
    if (!std::filesystem::is_directory(directory))
      return files;
    for (const auto &entry : std::filesystem::directory_iterator(directory))
      {
        const std::string name = entry.path().filename().string();
        if (name.rfind("checkpoint-", 0) == 0 && name.size() == 20 &&
            name.substr(16) == ".bin")
          files.push_back(entry.path().string());
      }
    std::sort(files.begin(), files.end()); // fixed-width step numbers
    return files;
  }

  void
  write_checkpoint(const std::string &directory, const Checkpoint &checkpoint)
  {
    const std::string file = directory + "/checkpoint-" +
                             Utilities::int_to_string(checkpoint.step, 5) +
                             ".bin";
    write_file_atomically(file, [&](std::ostream &out) {
      boost::archive::binary_oarchive archive(out);
      archive << checkpoint << end_mark;
    });
    std::vector<std::string> files = checkpoint_files(directory);
    for (unsigned int i = 0; i + 2 < files.size(); ++i)
      std::filesystem::remove(files[i]);
  }

  Checkpoint
  read_newest_checkpoint(const std::string &directory)
  {
    const std::vector<std::string> files = checkpoint_files(directory);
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
            if (mark == end_mark)
              return checkpoint;
          }
        catch (...)
          {}
        problems += " " + *file;
      }
    AssertThrow(false,
                ExcMessage(
                  "--resume: Output/Directory " + directory +
                  " holds no readable checkpoint" +
                  (problems.empty() ? "" : " (unreadable:" + problems + ")") +
                  "; set Output/Checkpoint interval > 0 to write them."));
    return {};
  }
} // namespace sarcomere
