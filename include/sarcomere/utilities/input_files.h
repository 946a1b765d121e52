// Checks of input files before a parser sees them: the file is a regular
// file (a FIFO would block a reader, a directory reads as empty), its XML or
// JSON does not nest deeper than the recursive parsers can take, and the
// files a scene includes are regular files without cycles. Every error
// names the file and the entry, option or line.
#ifndef sarcomere_utilities_input_files_h
#define sarcomere_utilities_input_files_h

#include <deal.II/base/parameter_handler.h>

#include <string>
#include <string_view>
#include <vector>

namespace sarcomere
{
  // The deepest nesting of XML elements (or, with `json`, of JSON objects
  // and arrays) that a file may have: far above what any scene, VTU or XDMF
  // file uses, far below what overflows the stack of the recursive parsers.
  constexpr unsigned int max_nesting_depth = 200;

  // The bytes of `file` (empty if it cannot be read).
  std::string
  read_text(const std::string &file);

  // The extension of `file` in lower case, with its dot (".vtu").
  std::string
  file_extension(const std::string &file);

  // Throws unless `path` names a regular file (symbolic links followed):
  // "Cannot open PATH (ENTRY): it is a FIFO (named pipe), not a regular
  // file." `entry` names the entry or option that gave the path (none if
  // empty).
  void
  require_regular_file(const std::string &path, const std::string &entry);

  // Whether the elements of the XML `text` (with `json`, the objects and
  // arrays of the JSON `text`) nest deeper than max_nesting_depth: a linear
  // scan that needs no stack, to run before a recursive parser.
  bool
  nested_too_deep(std::string_view text, const bool json = false);

  // The scene file `file` and the files it includes ("include FILE" lines
  // of a .prm scene, recursively, relative to the working directory as
  // deal.II's ParameterHandler opens them), absolute and in the order met.
  // Refuses a scene that is not a regular .prm, .xml or .json file, XML or
  // JSON nested too deep, an include line naming a file that is missing or
  // not a regular file, and an include cycle, naming the file and line.
  std::vector<std::string>
  check_scene_files(const std::string &file);

  // Sets every entry of the .xml or .json scene `file` in `prm` (a
  // ParameterHandler with the scene's entries declared, to be thrown away)
  // and throws naming the file and the entry of the first value that is
  // refused, the first unknown entry or subsection: deal.II's own parser
  // of these formats names neither.
  void
  check_structured_scene(const std::string        &file,
                         dealii::ParameterHandler &prm);
} // namespace sarcomere

#endif
