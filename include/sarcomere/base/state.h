// The state a component saves into a checkpoint and loads from it, under
// names of its own (as ASPECT's plugins do): no component reads another's
// entries or counts offsets into them.
#ifndef sarcomere_base_state_h
#define sarcomere_base_state_h

#include <deal.II/base/exceptions.h>

#include <map>
#include <string>
#include <vector>

namespace sarcomere
{
  using StateMap = std::map<std::string, std::vector<double>>;

  // The entry `name` of `state`, which must have `size` values (any size if
  // size is -1); a missing or damaged entry names the checkpoint's owner.
  inline const std::vector<double> &
  state_entry(const StateMap    &state,
              const std::string &name,
              const std::size_t  size = static_cast<std::size_t>(-1))
  {
    const auto entry = state.find(name);
    AssertThrow(entry != state.end(),
                dealii::ExcMessage("--resume: the checkpoint has no entry '" +
                                   name +
                                   "': resume with the scene that wrote it."));
    AssertThrow(size == static_cast<std::size_t>(-1) ||
                  entry->second.size() == size,
                dealii::ExcMessage(
                  "--resume: the checkpoint's entry '" + name + "' has " +
                  std::to_string(entry->second.size()) +
                  " values where this scene has " + std::to_string(size) +
                  ": resume with the scene that wrote it."));
    return entry->second;
  }
} // namespace sarcomere

#endif
