// Files that survive faults: written under a temporary name, checked,
// flushed to disk and renamed over the target, so that a crash, a kill or a
// full disk never replaces good data by bad, and every write error names
// the file.
#ifndef sarcomere_utilities_output_file_h
#define sarcomere_utilities_output_file_h

#include <functional>
#include <ostream>
#include <string>

namespace sarcomere
{
  // Writes `path` with `write`; throws naming `path` if anything fails, and
  // then `path` is as it was before. Unless `replace`, an existing `path`
  // of any kind (a file, a link, a device) is never replaced: the write
  // fails instead.
  void
  write_file_atomically(const std::string                         &path,
                        const std::function<void(std::ostream &)> &write,
                        const bool replace = true);

  // Appends `text` to `path` and flushes it; throws naming `path` if the
  // write fails (the earlier content stays).
  void
  append_to_file(const std::string &path, const std::string &text);

  // Holds an exclusive lock on `directory` while it lives, so that two runs
  // cannot write into the same folder at once; throws if another process
  // holds it.
  class DirectoryLock
  {
  public:
    explicit DirectoryLock(const std::string &directory);
    ~DirectoryLock();
    DirectoryLock(const DirectoryLock &) = delete;
    DirectoryLock &
    operator=(const DirectoryLock &) = delete;

  private:
    int descriptor = -1;
  };
} // namespace sarcomere

#endif
