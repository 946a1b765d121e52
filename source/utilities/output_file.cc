#include <deal.II/base/exceptions.h>

#include <sarcomere/utilities/output_file.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

#include <fcntl.h>
#include <stdio.h> // renameat2
#include <sys/file.h>
#include <sys/stat.h>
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
                        const std::function<void(std::ostream &)> &write,
                        const bool                                 replace)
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
    ok = ok && sync(temporary);
    if (ok && replace)
      ok = std::rename(temporary.c_str(), path.c_str()) == 0;
    else if (ok)
      {
        // Create only: the rename fails if `path` exists, whatever it is;
        // a file system without RENAME_NOREPLACE gets a hard link instead.
        ok = ::renameat2(AT_FDCWD,
                         temporary.c_str(),
                         AT_FDCWD,
                         path.c_str(),
                         RENAME_NOREPLACE) == 0;
        if (!ok && (errno == EINVAL || errno == ENOSYS))
          ok = ::link(temporary.c_str(), path.c_str()) == 0;
      }
    if (!ok)
      {
        const bool        exists = errno == EEXIST;
        const std::string reason = system_error();
        std::remove(temporary.c_str());
        AssertThrow(!exists,
                    ExcMessage("Cannot write " + path +
                               ": something of that name appeared meanwhile; "
                               "it is left as it was."));
        AssertThrow(false,
                    ExcMessage("Cannot write " + path + reason +
                               " (is the disk full?); the earlier file, if "
                               "any, is unchanged."));
      }
    std::remove(temporary.c_str()); // after a hard link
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
    // The lock file is this run's own: created new, or the regular file an
    // earlier run left; never a link (that would create a file anywhere),
    // a FIFO or a device.
    const std::string path = directory + "/.sarcomere.lock";
    const std::string name = "the lock file " + path + " (in Output/Directory)";
    const auto        fail = [&](const std::string &problem) {
      const int saved = errno;
      if (descriptor >= 0)
        ::close(descriptor);
      descriptor = -1;
      errno      = saved;
      AssertThrow(false, ExcMessage("Cannot use " + name + ": " + problem));
    };
    struct stat status;
    if (::lstat(path.c_str(), &status) == 0 && !S_ISREG(status.st_mode))
      fail(std::string(S_ISLNK(status.st_mode) ? "it is a symbolic link" :
                                                 "it is not a regular file") +
           "; sarcomere does not follow or replace it: remove it.");
    errno      = 0;
    descriptor = ::open(path.c_str(),
                        O_RDWR | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC,
                        0644);
    if (descriptor < 0 && errno == EEXIST)
      descriptor =
        ::open(path.c_str(), O_RDWR | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC);
    if (descriptor < 0)
      fail(errno == ELOOP ?
             "it is a symbolic link; sarcomere does not follow "
             "it: remove it." :
           errno == EACCES || errno == EPERM || errno == EROFS ?
             std::string("it cannot be created or opened for "
                         "writing") +
               system_error() + "." :
             std::string("it cannot be opened") + system_error() + ".");
    if (::fstat(descriptor, &status) != 0 || !S_ISREG(status.st_mode))
      fail("it is not a regular file: remove it.");
    if (::flock(descriptor, LOCK_EX | LOCK_NB) != 0)
      {
        if (errno == EWOULDBLOCK)
          {
            ::close(descriptor);
            descriptor = -1;
            AssertThrow(false,
                        ExcMessage("Another run is writing into "
                                   "Output/Directory " +
                                   directory +
                                   ": choose another folder or wait "
                                   "for it to end."));
          }
        fail("it cannot be locked" + system_error() + ".");
      }
  }

  DirectoryLock::~DirectoryLock()
  {
    if (descriptor >= 0)
      ::close(descriptor);
  }
} // namespace sarcomere
