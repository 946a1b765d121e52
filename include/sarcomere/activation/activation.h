// Electrical activation: nodal depolarisation times Td (from an expression
// of x, a text, .vtu or .xdmf file of vertex values, or the arrival of a front
// from a stimulus) and action-potential durations APD (expression or file),
// and the heart period (doc/equations.md, section 6).
#ifndef sarcomere_activation_activation_h
#define sarcomere_activation_activation_h

#include <deal.II/base/parameter_handler.h>
#include <deal.II/grid/tria.h>

#include <sarcomere/activation/eikonal.h>

#include <string>
#include <vector>

namespace sarcomere
{
  using namespace dealii;

  // Where Td comes from: Activation/Depolarization time source.
  enum class DepolarizationSource
  {
    expression, // Activation/Depolarization time
    file,       // Activation/Depolarization time file
    eikonal     // Activation/Eikonal
  };

  struct ActivationParameters
  {
    DepolarizationSource depolarization_source =
      DepolarizationSource::expression;
    std::string       depolarization_time;       // Td(x, y, z) expression
    std::string       depolarization_time_file;  // or a file, absolute
    std::string       depolarization_time_array; // its array (.vtu, .xdmf)
    EikonalParameters eikonal;                   // or the arrival of a front
    std::string       action_potential_duration; // APD(x, y, z) expression
    std::string       action_potential_duration_file;  // or a file, absolute
    std::string       action_potential_duration_array; // its array
    double            heart_period;
    bool              cell_centre; // SOFA's tetrahedron-centre average

    static void
    declare_parameters(ParameterHandler &prm);
    void
    parse_parameters(ParameterHandler &prm, const std::string &scene_directory);
  };

  // Values at the vertices of `triangulation`: the expression evaluated at
  // each vertex, or, if `file` is not empty, the point data `array` of a
  // .vtu or .xdmf file matched to the vertices by coordinates
  // (read_mesh_field()), or the numbers of a text file (whitespace
  // separated, '#' starts a comment) in vertex order. A file whose length
  // differs from the number of vertices, or an expression that is not
  // finite at a vertex, is an error naming `entry` (and the file or the
  // vertex).
  std::vector<double>
  vertex_field(const Triangulation<3> &triangulation,
               const std::string      &expression,
               const std::string      &file,
               const std::string      &array,
               const unsigned int      values_per_vertex,
               const std::string      &entry);

  // Td at the vertices of `triangulation` from the source the parameters
  // name: vertex_field() of the expression or the file, or
  // eikonal_depolarization_times(). Errors name the entry.
  std::vector<double>
  depolarization_times(const Triangulation<3>     &triangulation,
                       const ActivationParameters &parameters);

  // APD at the vertices of `triangulation`: vertex_field() of the
  // expression or the file the parameters name.
  std::vector<double>
  action_potential_durations(const Triangulation<3>     &triangulation,
                             const ActivationParameters &parameters);

} // namespace sarcomere

#endif
