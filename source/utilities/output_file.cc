#include <deal.II/base/exceptions.h>

#include <sarcomere/utilities/output_file.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

namespace sarcomere
{
  using namespace dealii;

  namespace
  {
    std::string
    system_error()
    {
      return errno != 0 ? std::string(": ") + std::strerror(errno) :
                          std::string();
    }

    // Flushes the file (or folder) `path` to the disk.
    bool
    sync(const std::string &path)
    {
      const int fd = ::open(path.c_str(), O_RDONLY);
      if (fd < 0)
        return false;
      const bool ok = ::fsync(fd) == 0;
      ::close(fd);
      return ok;
    }
  } // namespace

  void
  write_file_atomically(const std::string                         &path,
                        const std::function<void(std::ostream &)> &write)
  {
    // A name of this process alone: concurrent writers never share it.
    const std::string temporary = path + ".tmp." + std::to_string(::getpid());
    errno                       = 0;
    bool ok                     = false;
    try
      {
        std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
        if (out.good())
          {
            write(out); // deal.II's writers throw on a failed stream
            out.flush();
            ok = out.good();
            out.close();
            ok = ok && !out.fail();
          }
      }
    catch (...)
      {
        // A writer that throws (deal.II's on a failed stream, Boost's
        // archives through the stream's locale) is a failed write.
        ok = false;
      }
    ok = ok && sync(temporary) &&
         std::rename(temporary.c_str(), path.c_str()) == 0;
    if (!ok)
      {
        const std::string reason = system_error();
        std::remove(temporary.c_str());
        AssertThrow(false,
                    ExcMessage("Cannot write " + path + reason +
                               " (is the disk full?); the earlier file, if "
                               "any, is unchanged."));
      }
    const std::string folder =
      std::filesystem::path(path).parent_path().string();
    sync(folder.empty() ? "." : folder);
  }

  void
  append_to_file(const std::string &path, const std::string &text)
  {
    std::error_code   error;
    const std::size_t size_before = std::filesystem::file_size(path, error);
    errno                         = 0;
    std::ofstream out(path, std::ios::binary | std::ios::app);
    out << text;
    out.flush();
    if (!out.good())
      {
        const std::string reason = system_error();
        out.close();
        // No torn line: the file goes back to its last complete row.
        if (!error)
          std::filesystem::resize_file(path, size_before, error);
        AssertThrow(false,
                    ExcMessage("Cannot write " + path + reason +
                               " (is the disk full?); its earlier rows are "
                               "unchanged."));
      }
  }

  DirectoryLock::DirectoryLock(const std::string &directory)
  {
    const std::string path = directory + "/.sarcomere.lock";
    descriptor             = ::open(path.c_str(), O_RDWR | O_CREAT, 0644);
    AssertThrow(descriptor >= 0,
                ExcMessage("Cannot write into Output/Directory " + directory +
                           system_error() + "."));
    if (::flock(descriptor, LOCK_EX | LOCK_NB) != 0)
      {
        ::close(descriptor);
        descriptor = -1;
        AssertThrow(false,
                    ExcMessage("Another run is writing into Output/Directory " +
                               directory +
                               ": choose another folder or wait "
                               "for it to end."));
      }
  }

  DirectoryLock::~DirectoryLock()
  {
    if (descriptor >= 0)
      ::close(descriptor);
  }
} // namespace sarcomere
