// Output and postprocessing parameters.
#ifndef sarcomere_output_output_parameters_h
#define sarcomere_output_output_parameters_h

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/point.h>
#include <deal.II/base/types.h>

#include <string>
#include <utility>
#include <vector>

namespace sarcomere
{
  using namespace dealii;

  struct OutputParameters
  {
    std::string  directory; // relative to the working directory
    bool         write_vtu;
    bool         deformed; // VTU points moved by u
    std::string  units;    // SI, mm-kPa-s or unspecified: labels only
    unsigned int interval; // write a VTU every `interval` steps
    bool         print_timing;
    unsigned int checkpoint_interval; // steps between checkpoints, 0: none
    std::vector<std::pair<std::string, Point<3>>> points; // labelled points
    bool point_displacement; // their columns hold u, not X + u

    static void
    declare_parameters(ParameterHandler &prm);
    void
    parse_parameters(ParameterHandler &prm);
  };
} // namespace sarcomere

#endif
