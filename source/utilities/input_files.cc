#include <deal.II/base/exceptions.h>

#include <deal.II/base/utilities.h>

#include <sarcomere/utilities/input.h>
#include <sarcomere/utilities/input_files.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include <boost/property_tree/json_parser.hpp>
#include <boost/property_tree/ptree.hpp>
#include <boost/property_tree/xml_parser.hpp>
#include <sys/stat.h>

namespace sarcomere
{
  using namespace dealii;

  std::string
  read_text(const std::string &file)
  {
    std::ifstream      in(file, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
  }

  namespace
  {
    // The files a .prm scene includes, read as deal.II's ParameterHandler
    // reads them: lines ending in '\' continue on the next one, '#' starts
    // a comment, "include FILE" (or INCLUDE) opens FILE as given. `file`
    // is the name of stack.back() for messages; `stack` holds the files
    // being read (a cycle), `done` those read whole.
    void
    scan_includes(const std::string        &file,
                  std::vector<std::string> &stack,
                  std::set<std::string>    &done,
                  std::vector<std::string> &files)
    {
      std::istringstream in(read_text(stack.back()));
      std::string        line, logical;
      unsigned int       number = 0, first = 0;
      while (std::getline(in, line))
        {
          ++number;
          if (logical.empty())
            first = number;
          line = Utilities::trim(line);
          if (!line.empty() && line.back() == '\\')
            {
              logical += line.substr(0, line.size() - 1);
              continue;
            }
          logical += line;
          std::string statement = logical.substr(0, logical.find('#'));
          logical.clear();
          std::replace(statement.begin(), statement.end(), '\t', ' ');
          statement = Utilities::trim(statement);
          if (statement.rfind("include ", 0) != 0 &&
              statement.rfind("INCLUDE ", 0) != 0)
            continue;
          const std::string name  = Utilities::trim(statement.substr(8));
          const std::string where = "line " + std::to_string(first) + " of " +
                                    file + ": include " + name;
          require_regular_file(name, where);
          const std::string path =
            std::filesystem::weakly_canonical(name).string();
          if (std::find(stack.begin(), stack.end(), path) != stack.end())
            {
              std::string chain;
              for (auto f = std::find(stack.begin(), stack.end(), path);
                   f != stack.end();
                   ++f)
                chain += *f + " -> ";
              AssertThrow(false,
                          ExcMessage("Line " + std::to_string(first) + " of " +
                                     file + " includes " + name +
                                     ", which is already being read (" + chain +
                                     path +
                                     "): a scene must not include itself."));
            }
          if (done.count(path) > 0)
            continue;
          // deal.II reads an include inside the reading of its includer
          // (recursion on the stack): a chain of thousands overflows it.
          constexpr std::size_t max_include_depth = 64;
          AssertThrow(stack.size() < max_include_depth,
                      ExcMessage("Line " + std::to_string(first) + " of " +
                                 file + " includes " + name + ", " +
                                 std::to_string(stack.size()) +
                                 " includes deep from " + stack.front() +
                                 ": scenes may nest includes at most " +
                                 std::to_string(max_include_depth) + " deep."));
          files.push_back(path);
          stack.push_back(path);
          scan_includes(name, stack, done, files);
          stack.pop_back();
          done.insert(path);
        }
    }

    // deal.II's XML names: every character other than a letter or a digit
    // is written as '_' and two hex digits.
    std::string
    demangle(const std::string &name)
    {
      std::string out;
      for (std::size_t i = 0; i < name.size(); ++i)
        if (name[i] == '_' && i + 2 < name.size() &&
            std::isxdigit(static_cast<unsigned char>(name[i + 1])) &&
            std::isxdigit(static_cast<unsigned char>(name[i + 2])))
          {
            out +=
              static_cast<char>(std::stoi(name.substr(i + 1, 2), nullptr, 16));
            i += 2;
          }
        else
          out += name[i];
      return out;
    }

    // Sets the entries below `node`, in the subsection `path`, in `prm`.
    void
    set_entries(const boost::property_tree::ptree &node,
                const std::vector<std::string>    &path,
                const bool                         xml,
                const std::string                 &file,
                ParameterHandler                  &prm)
    {
      const auto join = [&](const std::string &last) {
        std::string text;
        for (const std::string &part : path)
          text += part + "/";
        return text + last;
      };
      for (const auto &[mangled, child] : node)
        {
          if (mangled == "<xmlattr>" || mangled == "<xmlcomment>")
            continue;
          const std::string name = xml ? demangle(mangled) : mangled;
          if (!child.get_child_optional("value"))
            {
              std::vector<std::string> subsection = path;
              subsection.push_back(name);
              AssertThrow(prm.subsection_path_exists(subsection),
                          ExcMessage("The scene file " + file +
                                     " has the subsection '" + join(name) +
                                     "', which does not exist (sarcomere "
                                     "--print-parameters lists them)."));
              set_entries(child, subsection, xml, file, prm);
              continue;
            }
          const std::string value   = child.get<std::string>("value");
          std::string       problem = "";
          for (const std::string &part : path)
            prm.enter_subsection(part);
          try
            {
              prm.set(name, value);
            }
          catch (const std::exception &exc)
            {
              problem = error_message(exc);
            }
          for (std::size_t i = 0; i < path.size(); ++i)
            prm.leave_subsection();
          AssertThrow(problem.empty(),
                      ExcMessage("The scene file " + file + ": " + join(name) +
                                 " = '" + value + "': " + problem));
        }
    }
  } // namespace

  void
  check_structured_scene(const std::string &file, ParameterHandler &prm)
  {
    const bool                  xml = file_extension(file) == ".xml";
    boost::property_tree::ptree tree;
    try
      {
        std::ifstream in(file);
        if (xml)
          boost::property_tree::read_xml(in, tree);
        else
          boost::property_tree::read_json(in, tree);
      }
    catch (const boost::property_tree::file_parser_error &exc)
      {
        AssertThrow(false,
                    ExcMessage("The scene file " + file + " is not valid " +
                               (xml ? "XML" : "JSON") + ": " + exc.message() +
                               " at line " + std::to_string(exc.line()) + "."));
      }
    // deal.II's XML scenes hold the entries in a ParameterHandler element.
    const auto root = xml ?
                        tree.get_child_optional("ParameterHandler") :
                        boost::optional<boost::property_tree::ptree &>(tree);
    AssertThrow(root,
                ExcMessage("The scene file " + file +
                           " has no ParameterHandler element: it is not a "
                           "scene of deal.II's XML format."));
    set_entries(*root, {}, xml, file, prm);
  }

  std::string
  file_extension(const std::string &file)
  {
    std::string e = std::filesystem::path(file).extension().string();
    std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) {
      return std::tolower(c);
    });
    return e;
  }

  void
  require_regular_file(const std::string &path, const std::string &entry)
  {
    struct stat status;
    std::string problem;
    if (path.empty())
      problem = "the file name is empty";
    else if (::stat(path.c_str(), &status) != 0)
      problem = errno == ENOENT ? std::string("it does not exist") :
                                  std::string(std::strerror(errno));
    else if (S_ISDIR(status.st_mode))
      problem = "it is a directory, not a file";
    else if (S_ISFIFO(status.st_mode))
      problem = "it is a FIFO (named pipe), not a regular file";
    else if (S_ISCHR(status.st_mode) || S_ISBLK(status.st_mode))
      problem = "it is a device, not a regular file";
    else if (!S_ISREG(status.st_mode))
      problem = "it is not a regular file";
    AssertThrow(problem.empty(),
                ExcMessage("Cannot open " + path +
                           (entry.empty() ? "" : " (" + entry + ")") + ": " +
                           problem + "."));
  }

  bool
  nested_too_deep(std::string_view text, const bool json)
  {
    unsigned int depth  = 0;
    const auto   deeper = [&]() { return ++depth > max_nesting_depth; };
    if (json)
      {
        bool in_string = false;
        for (std::size_t i = 0; i < text.size(); ++i)
          {
            const char c = text[i];
            if (in_string)
              {
                if (c == '\\')
                  ++i;
                else if (c == '"')
                  in_string = false;
              }
            else if (c == '"')
              in_string = true;
            else if ((c == '{' || c == '[') && deeper())
              return true;
            else if ((c == '}' || c == ']') && depth > 0)
              --depth;
          }
        return false;
      }
    const auto npos = std::string_view::npos;
    for (std::size_t i = text.find('<'); i != npos; i = text.find('<', i))
      {
        const std::string_view rest = text.substr(i);
        // Moves past the next `end`, or to the end of the text.
        const auto skip_past = [&](const std::string_view end) {
          const auto e = text.find(end, i + 1);
          i            = e == npos ? text.size() : e + end.size();
        };
        if (rest.rfind("<?", 0) == 0)
          skip_past("?>");
        else if (rest.rfind("<!--", 0) == 0)
          skip_past("-->");
        else if (rest.rfind("<![CDATA[", 0) == 0)
          skip_past("]]>");
        else if (rest.rfind("<!DOCTYPE", 0) == 0 && rest.size() > 9 &&
                 std::isspace(static_cast<unsigned char>(rest[9])))
          {
            // As the parser (rapidxml) reads it: the DOCTYPE ends at the
            // first '>' outside its brackets, which may nest.
            int brackets = 0;
            for (++i; i < text.size(); ++i)
              if (text[i] == '[')
                ++brackets;
              else if (text[i] == ']')
                --brackets;
              else if (text[i] == '>' && brackets == 0)
                break;
            ++i;
          }
        else if (rest.rfind("<!", 0) == 0)
          skip_past(">"); // any other '<!' node ends at its first '>'
        else if (rest.rfind("</", 0) == 0)
          {
            if (depth > 0)
              --depth;
            skip_past(">");
          }
        else
          {
            // A start tag ends at the first '>' outside quoted values.
            char        quote = 0;
            std::size_t j     = i + 1;
            for (; j < text.size(); ++j)
              if (quote != 0)
                quote = text[j] == quote ? 0 : quote;
              else if (text[j] == '"' || text[j] == '\'')
                quote = text[j];
              else if (text[j] == '>')
                break;
            if (j < text.size() && text[j - 1] != '/' && deeper())
              return true;
            i = j;
          }
      }
    return false;
  }

  std::vector<std::string>
  check_scene_files(const std::string &file)
  {
    AssertThrow(!file.empty(), ExcMessage("The scene file name is empty."));
    require_regular_file(file, "the scene file");
    const std::string extension = file_extension(file);
    AssertThrow(extension == ".prm" || extension == ".xml" ||
                  extension == ".json",
                ExcMessage("The scene file " + file + " has " +
                           (extension.empty() ?
                              std::string("no extension") :
                              "the extension '" + extension + "'") +
                           ": scenes are .prm files (or the .xml and .json "
                           "of deal.II's ParameterHandler)."));
    const std::string path = std::filesystem::weakly_canonical(file).string();
    std::vector<std::string> files = {path};
    if (extension == ".prm")
      {
        std::vector<std::string> stack = {path};
        std::set<std::string>    done;
        scan_includes(file, stack, done, files);
      }
    else
      AssertThrow(!nested_too_deep(read_text(file), extension == ".json"),
                  ExcMessage(
                    "The scene file " + file + " nests its " +
                    (extension == ".json" ? "objects and arrays" : "elements") +
                    " more than " + std::to_string(max_nesting_depth) +
                    " deep: it is not a scene."));
    return files;
  }
} // namespace sarcomere
