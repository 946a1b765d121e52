#include <deal.II/base/exceptions.h>

#include <deal.II/base/utilities.h>

#include <sarcomere/output/checkpoint.h>
#include <sarcomere/utilities/input_files.h>
#include <sarcomere/utilities/output_file.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <regex>
#include <set>
#include <sstream>
#include <vector>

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

    struct FNV1a
    {
      std::uint64_t hash = 14695981039346656037ull;
      void
      add(const void *data, const std::size_t size)
      {
        const auto *bytes = static_cast<const unsigned char *>(data);
        for (std::size_t i = 0; i < size; ++i)
          hash = (hash ^ bytes[i]) * 1099511628211ull;
      }
      void
      add(const std::string &s)
      {
        const std::size_t size = s.size();
        add(&size, sizeof(size));
        add(s.data(), size);
      }
      void
      add(const double x)
      {
        add(&x, sizeof(x));
      }
    };
  } // namespace

  std::map<std::string, std::string>
  scene_fingerprint(
    const std::map<std::string, std::string>               &entries,
    const std::vector<std::pair<std::string, std::string>> &data_files)
  {
    std::map<std::string, std::string> result;
    for (const auto &[name, value] : entries)
      if (name.rfind("Output/", 0) != 0 && name != "Time/End time")
        result[name] = value;
    for (const auto &[what, path] : data_files)
      {
        std::vector<std::string> files = {path};
        const std::string        text  = read_text(path);
        if (std::filesystem::path(path).extension() == ".xdmf")
          {
            // Heavy data "name.h5:/dataset", relative to the XDMF file.
            const std::regex heavy(R"(([^\s<>"]+\.h5):)");
            const auto       folder = std::filesystem::path(path).parent_path();
            std::set<std::string> seen;
            for (auto m = std::sregex_iterator(text.begin(), text.end(), heavy);
                 m != std::sregex_iterator();
                 ++m)
              if (seen.insert((*m)[1]).second)
                files.push_back((folder / (*m)[1].str()).string());
          }
        std::string digest;
        for (const std::string &file : files)
          {
            FNV1a             hash;
            const std::string contents = file == path ? text : read_text(file);
            hash.add(contents);
            std::ostringstream out;
            out << std::hex << hash.hash << " (" << std::dec << contents.size()
                << " bytes)";
            digest += (digest.empty() ? "" : ", ") + out.str();
          }
        result["contents of " + what] = digest;
      }
    return result;
  }

  std::string
  fingerprint_difference(const std::map<std::string, std::string> &saved,
                         const std::map<std::string, std::string> &current,
                         const std::map<std::string, std::string> &defaults)
  {
    std::set<std::string> names;
    for (const auto &[name, value] : saved)
      names.insert(name);
    for (const auto &[name, value] : current)
      names.insert(name);
    std::string  result;
    unsigned int n = 0;
    for (const std::string &name : names)
      {
        const auto        a = saved.find(name), b = current.find(name);
        const std::string was = a == saved.end() ? "(absent)" : a->second;
        const std::string now = b == current.end() ? "(absent)" : b->second;
        // An entry that the program which wrote the checkpoint did not
        // have yet is the same scene if it has its default now.
        const auto d = defaults.find(name);
        if (was == now ||
            (a == saved.end() && d != defaults.end() && d->second == now))
          continue;
        if (n++ < 3)
          result += (result.empty() ? "" : "; ") + name + " = " + was +
                    " in the checkpoint, " + now + " now";
      }
    if (n > 3)
      result += "; and " + std::to_string(n - 3) + " more";
    return result;
  }

  std::uint64_t
  checkpoint_checksum(const Checkpoint &c)
  {
    FNV1a h;
    h.add(&c.step, sizeof(c.step));
    h.add(c.time);
    h.add(&c.statistics_rows, sizeof(c.statistics_rows));
    for (const auto &[t, file] : c.pvd_records)
      {
        h.add(t);
        h.add(file);
      }
    for (const auto &[name, values] : c.state)
      {
        h.add(name);
        const std::size_t size = values.size();
        h.add(&size, sizeof(size));
        for (const double x : values)
          h.add(x);
      }
    for (const auto &[name, value] : c.scene)
      {
        h.add(name);
        h.add(value);
      }
    return h.hash;
  }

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
    Checkpoint sealed = checkpoint;
    sealed.checksum   = checkpoint_checksum(sealed);
    write_file_atomically(file, [&](std::ostream &out) {
      boost::archive::binary_oarchive archive(out);
      archive << sealed << end_mark;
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
            // A checkpoint whose data changed after it was written is
            // unreadable, as a torn one is.
            const bool whole =
              mark == end_mark &&
              checkpoint.checksum == checkpoint_checksum(checkpoint);
            if (whole && checkpoint.step <= max_step)
              {
                // Newer ones that are torn or were changed are passed over,
                // but not in silence.
                if (!problems.empty())
                  std::cerr << "sarcomere: warning: --resume: the "
                               "checkpoints" +
                                 problems +
                                 " are unreadable (torn, or changed after "
                                 "they were written); resuming from " +
                                 *file + "."
                            << std::endl;
                return checkpoint;
              }
            if (whole)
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
