// A scene: all parameters of one run, read from a .prm file (one subsection
// per concern, as in deal.II step-44), with command-line overrides.
#ifndef sarcomere_scene_h
#define sarcomere_scene_h

#include <deal.II/base/parameter_handler.h>

#include <sarcomere/activation/activation.h>
#include <sarcomere/active_laws/active_law.h>
#include <sarcomere/boundary_conditions/boundary_conditions.h>
#include <sarcomere/cavities/cavity.h>
#include <sarcomere/couplings/coupling.h>
#include <sarcomere/fibres/fibres.h>
#include <sarcomere/materials/material.h>
#include <sarcomere/mesh/mesh.h>
#include <sarcomere/output/output_parameters.h>
#include <sarcomere/solver/solver_parameters.h>
#include <sarcomere/utilities/input.h>

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace sarcomere
{
  using namespace dealii;

  struct Scene
  {
    MeshParameters          mesh;
    FiniteElementParameters finite_element;
    Material                materials;
    FibreParameters         fibres;
    std::string             active_law_name;
    // The law, immutable once parsed (laws keep no clock).
    std::unique_ptr<const ActiveLaw> active_law;
    ActivationParameters             activation;
    BoundaryConditionParameters      boundary_conditions;
    std::vector<Cavity>              cavities;
    // Circulation/Model: the parsed coupling of the cavities (nullptr for
    // none); each solver runs a copy of it (Coupling::clone).
    std::string                     coupling_name;
    std::unique_ptr<const Coupling> coupling;
    TimeParameters                  time;
    TimeIntegrationParameters       time_integration;
    NonlinearSolverParameters       nonlinear_solver;
    LinearSolverParameters          linear_solver;
    OutputParameters                output;

    Scene()              = default;
    Scene(const Scene &) = delete; // KINSOL's entries point into this object

    // Declares every entry (with default, pattern and documentation).
    void
    declare_parameters(ParameterHandler &prm);

    // Reads `file` (.prm), then applies `overrides` ("Subsection/Entry=value")
    // in order. Every error names the file, line or entry.
    void
    read(const std::string &file, const std::vector<std::string> &overrides);

    // The data files the run reads besides the scene (mesh, fibres, sheets,
    // Td, APD, pressure time series), as (what it is, path): the inputs a
    // run must not overwrite and a checkpoint fingerprints.
    std::vector<std::pair<std::string, std::string>>
    data_files() const;

    // The folder of the scene file: relative paths in it resolve against it.
    std::string directory;

    // Every entry as read, "Subsection/Entry" -> value, the overrides
    // applied (what a checkpoint compares, checkpoint.h).
    std::map<std::string, std::string> entries;
    // The declared default of every entry.
    std::map<std::string, std::string> defaults;
    // The scene as a .prm file: every entry as read that differs from its
    // default (the run writes it to Output/Directory/parameters.prm).
    std::string parameters_used;

  private:
    void
    parse_parameters(ParameterHandler &prm);
  };

} // namespace sarcomere

#endif
