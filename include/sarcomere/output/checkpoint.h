// Checkpoints: everything a run needs to continue as if it had never
// stopped, in a Boost binary archive (doubles bit for bit). Written
// atomically every Output/Checkpoint interval steps; the newest two are
// kept, and resuming takes the newest one that reads back whole.
#ifndef sarcomere_output_checkpoint_h
#define sarcomere_output_checkpoint_h

#include <sarcomere/base/state.h>

#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace sarcomere
{
  struct Checkpoint
  {
    unsigned int                                step            = 0;
    double                                      time            = 0;
    unsigned int                                statistics_rows = 0;
    std::vector<std::pair<double, std::string>> pvd_records;
    // What each component of the run saved under its own names
    // (Solid::save): the solution and its history, the quadrature points,
    // the coupling, the kept Jacobian, the step control, ...
    StateMap state;
    // The scene that wrote it: every entry that can change the solution
    // (scene_fingerprint()).
    std::map<std::string, std::string> scene;
    // FNV-1a of everything above, bit for bit (checkpoint_checksum()).
    std::uint64_t checksum = 0;

    template <class Archive>
    void
    serialize(Archive &archive, const unsigned int /*version*/)
    {
      archive &step &time &statistics_rows &pvd_records &state &scene &checksum;
    }
  };

  // The entries of Scene::entries that a resumed run must share with the
  // run that wrote the checkpoint: all but Output/... and Time/End time;
  // and for each data file the run reads (Scene::data_files(): what it is,
  // its path) a digest of its contents (with the HDF5 files an XDMF file
  // names), so that a mesh or fibre file changed in place is noticed.
  std::map<std::string, std::string>
  scene_fingerprint(
    const std::map<std::string, std::string>               &entries,
    const std::vector<std::pair<std::string, std::string>> &data_files = {});

  // Empty if `saved` and `current` agree; else the entries that differ
  // (at most three), "Section/Entry = saved (checkpoint), current (now)".
  // An entry missing from `saved` (a program without it wrote the
  // checkpoint) agrees when it has its value of `defaults` now.
  std::string
  fingerprint_difference(const std::map<std::string, std::string> &saved,
                         const std::map<std::string, std::string> &current,
                         const std::map<std::string, std::string> &defaults);

  // FNV-1a over the step, time, rows, records, state and scene of `c`.
  std::uint64_t
  checkpoint_checksum(const Checkpoint &c);

  // ".bin" for a serial run, "-rankRRRRofNNNN.bin" for one rank's part of
  // a parallel run's checkpoint (the owned DoFs and quadrature points).
  std::string
  checkpoint_suffix(const unsigned int rank, const unsigned int n_ranks);

  // Writes directory/checkpoint-STEP<suffix> and removes all but the newest
  // two with that suffix.
  void
  write_checkpoint(const std::string &directory,
                   const Checkpoint  &checkpoint,
                   const std::string &suffix = ".bin");

  // The newest checkpoint in `directory` with `suffix` and a step not after
  // `max_step` that reads back whole; throws if there is none.
  Checkpoint
  read_newest_checkpoint(const std::string &directory,
                         const std::string &suffix   = ".bin",
                         const unsigned int max_step = -1);

  // The checkpoint files in `directory` with `suffix`, oldest first.
  std::vector<std::string>
  checkpoint_files(const std::string &directory,
                   const std::string &suffix = ".bin");
} // namespace sarcomere

#endif
