#include <deal.II/base/utilities.h>

#include <sarcomere/boundary_conditions/boundary_conditions.h>
#include <sarcomere/utilities/input.h>
#include <sarcomere/utilities/time_series.h>

namespace sarcomere
{
  namespace
  {
    using PressureSource = BoundaryConditionParameters::PressureSource;
    const NamedChoice<PressureSource> pressure_source_choice(
      {{"expression", PressureSource::expression},
       {"time series", PressureSource::time_series},
       {"benchmark 2025", PressureSource::benchmark_2025}});
  } // namespace

  void
  BoundaryConditionParameters::declare_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Boundary conditions");
    {
      prm.declare_entry(
        "Dirichlet",
        "",
        Patterns::List(Patterns::Anything(), 0, 1000, ";"),
        "Displacement constraints as 'id: components' pairs separated by "
        "';', e.g. '0: xyz; 2: x' holds boundary 0 in all directions and "
        "boundary 2 in x. Each id may appear once: write '0: xy', not "
        "'0: x; 0: y' (a repeated id is an error).");
      prm.declare_entry("Dirichlet displacement",
                        "0; 0; 0",
                        Patterns::Anything(),
                        "Prescribed displacement u_D(x, y, z, t) on the "
                        "constrained components, three expressions separated "
                        "by ';' [length unit].");
      prm.declare_entry("Pressure boundary ids",
                        "",
                        Patterns::List(Patterns::Integer(0, 255)),
                        "Boundary ids carrying the follower pressure.");
      prm.declare_entry("Pressure source",
                        "expression",
                        Patterns::Selection(pressure_source_choice.pattern()),
                        "Where the follower pressure comes from: the "
                        "expression Pressure, the time series Pressure file, "
                        "or benchmark 2025, the ODE of the 2025 cardiac "
                        "elastodynamics benchmark with the constants of the "
                        "subsection Benchmark 2025 (doc/benchmark_loads.md).");
      prm.declare_entry("Pressure",
                        "0",
                        Patterns::Anything(),
                        "Follower pressure p(x, y, z, t) on those ids, acting "
                        "against the outward normal [stress unit] (Pressure "
                        "source = expression).");
      prm.declare_entry("Pressure file",
                        "",
                        Patterns::Anything(),
                        "With Pressure source = time series: a text file of "
                        "two columns, time [time unit] and pressure [stress "
                        "unit], one row per line ('#' starts a comment), the "
                        "times increasing and covering [0, Time/End time]; "
                        "linear between the rows, the same on every "
                        "Pressure boundary id (doc/inputs.md).");
      prm.enter_subsection("Benchmark 2025");
      BenchmarkPressureParameters::declare_parameters(prm);
      prm.leave_subsection();
      const double max = Patterns::Double::max_double_value;
      prm.declare_entry("Robin normal boundary ids",
                        "",
                        Patterns::List(Patterns::Integer(0, 255)),
                        "Boundary ids on a normal spring-dashpot support "
                        "(e.g. the epicardium in the pericardium): traction "
                        "-(k u.N + c du/dt.N) N per reference area, N the "
                        "reference normal.");
      prm.declare_entry("Robin normal stiffness",
                        "0",
                        Patterns::Double(0, max),
                        "k of the normal support [stress unit/length unit].");
      prm.declare_entry("Robin normal damping",
                        "0",
                        Patterns::Double(0, max),
                        "c of the normal support [stress unit time/length "
                        "unit].");
      prm.declare_entry("Robin boundary ids",
                        "",
                        Patterns::List(Patterns::Integer(0, 255)),
                        "Boundary ids on a spring-dashpot support in all "
                        "directions (e.g. the base): traction -(k u + c "
                        "du/dt) per reference area.");
      prm.declare_entry("Robin stiffness",
                        "0",
                        Patterns::Double(0, max),
                        "k of that support [stress unit/length unit].");
      prm.declare_entry("Robin damping",
                        "0",
                        Patterns::Double(0, max),
                        "c of that support [stress unit time/length unit].");
    }
    prm.leave_subsection();
  }

  void
  BoundaryConditionParameters::parse_parameters(ParameterHandler  &prm,
                                                const std::string &directory)
  {
    prm.enter_subsection("Boundary conditions");
    {
      dirichlet.clear();
      for (const std::string &item :
           Utilities::split_string_list(prm.get("Dirichlet"), ';'))
        {
          const auto parts = Utilities::split_string_list(item, ':');
          AssertThrow(parts.size() == 2,
                      ExcMessage("Boundary conditions/Dirichlet: '" + item +
                                 "' is not of the form 'id: components'."));
          int id = -1;
          try
            {
              id = Utilities::string_to_int(parts[0]);
            }
          catch (...)
            {}
          AssertThrow(id >= 0 && id < 255,
                      ExcMessage("Boundary conditions/Dirichlet: '" + parts[0] +
                                 "' is not a boundary id."));
          std::array<bool, 3> mask = {{false, false, false}};
          for (const char c : parts[1])
            {
              AssertThrow(c == 'x' || c == 'y' || c == 'z',
                          ExcMessage("Boundary conditions/Dirichlet: '" +
                                     parts[1] +
                                     "' is not a set of components (x, y, "
                                     "z)."));
              mask[c - 'x'] = true;
            }
          AssertThrow(!parts[1].empty(),
                      ExcMessage("Boundary conditions/Dirichlet: '" + item +
                                 "' names no components (x, y, z)."));
          AssertThrow(dirichlet.count(id) == 0,
                      ExcMessage("Boundary conditions/Dirichlet names boundary "
                                 "id " +
                                 std::to_string(id) +
                                 " twice: give all its components in one "
                                 "entry, e.g. '" +
                                 std::to_string(id) + ": xyz'."));
          dirichlet[id] = mask;
        }
      dirichlet_displacement = prm.get("Dirichlet displacement");
      pressure_ids.clear();
      for (const int id : Utilities::string_to_int(
             Utilities::split_string_list(prm.get("Pressure boundary ids"))))
        pressure_ids.insert(id);
      pressure = prm.get("Pressure");
      pressure_source =
        pressure_source_choice(prm.get("Pressure source"),
                               "Boundary conditions/Pressure source");
      pressure_file = prm.get("Pressure file");
      prm.enter_subsection("Benchmark 2025");
      benchmark_pressure.parse_parameters(prm);
      prm.leave_subsection();
      pressure_time_function.reset();
      switch (pressure_source)
        {
          case PressureSource::expression:
            AssertThrow(pressure_file.empty(),
                        ExcMessage("Boundary conditions/Pressure file is "
                                   "given, but Pressure source = expression "
                                   "does not read it: set Pressure source = "
                                   "time series."));
            break;
          case PressureSource::time_series:
            AssertThrow(!pressure_file.empty(),
                        ExcMessage("Boundary conditions/Pressure source = "
                                   "time series needs Boundary "
                                   "conditions/Pressure file."));
            pressure_file = resolve_path(directory, pressure_file);
            pressure_time_function =
              std::make_shared<TimeSeries>(pressure_file,
                                           "Boundary conditions/Pressure file");
            break;
          case PressureSource::benchmark_2025:
            pressure_time_function = std::make_shared<BenchmarkPressure>(
              benchmark_pressure, "Boundary conditions/Benchmark 2025");
            break;
        }
      robin_normal_ids = boundary_id_list(prm, "Robin normal boundary ids");
      robin_normal_stiffness = prm.get_double("Robin normal stiffness");
      robin_normal_damping   = prm.get_double("Robin normal damping");
      robin_ids              = boundary_id_list(prm, "Robin boundary ids");
      robin_stiffness        = prm.get_double("Robin stiffness");
      robin_damping          = prm.get_double("Robin damping");
    }
    prm.leave_subsection();
  }

  void
  BoundaryConditionParameters::check_against(
    const Triangulation<3> &triangulation) const
  {
    const auto check = [&](const types::boundary_id id, const char *entry) {
      check_boundary_id(triangulation,
                        id,
                        "Boundary conditions/" + std::string(entry));
    };
    for (const auto &[id, mask] : dirichlet)
      check(id, "Dirichlet");
    for (const auto id : pressure_ids)
      check(id, "Pressure boundary ids");
    for (const auto id : robin_normal_ids)
      check(id, "Robin normal boundary ids");
    for (const auto id : robin_ids)
      check(id, "Robin boundary ids");

    // The expressions, where they act: u_D on each Dirichlet boundary (in
    // all components: the solver evaluates the whole vector, and a NaN in
    // a free component spoils the constrained ones too), p on the pressure
    // boundaries.
    const auto u_D =
      make_function_parser<3>(dirichlet_displacement,
                              3,
                              "x,y,z,t",
                              "Boundary conditions/Dirichlet displacement");
    for (const auto &[id, mask] : dirichlet)
      check_finite(
        *u_D,
        boundary_vertex_points(triangulation, {id}),
        check_times,
        "Boundary conditions/Dirichlet displacement (on boundary id " +
          std::to_string(id) + ")");
    if (!pressure_ids.empty() && !pressure_time_function)
      check_finite(*make_function_parser<3>(
                     pressure, 1, "x,y,z,t", "Boundary conditions/Pressure"),
                   boundary_vertex_points(triangulation, pressure_ids),
                   check_times,
                   "Boundary conditions/Pressure");
  }

  std::unique_ptr<SpaceTimeFunction>
  BoundaryConditionParameters::make_pressure() const
  {
    if (pressure_time_function)
      return std::make_unique<SpaceTimeFunction>(pressure_time_function);
    return std::make_unique<SpaceTimeFunction>(pressure,
                                               1,
                                               "Boundary conditions/Pressure");
  }

  void
  BoundaryConditionParameters::set_run_time(const double end_time,
                                            const double time_step)
  {
    check_times = sample_times(end_time, time_step);
    if (const auto *series =
          dynamic_cast<const TimeSeries *>(pressure_time_function.get()))
      series->check_covers(end_time, "Time/End time");
  }

  FollowerPressureResponse
  follower_pressure(const double        pressure,
                    const Tensor<2, 3> &F,
                    const Tensor<1, 3> &normal,
                    const bool          tangent)
  {
    const double             J       = determinant(F);
    const Tensor<2, 3>       F_inv_T = transpose(invert(F));
    FollowerPressureResponse response;
    response.traction = pressure * J * (F_inv_T * normal);
    if (tangent)
      for (unsigned int i = 0; i < 3; ++i)
        for (unsigned int k = 0; k < 3; ++k)
          for (unsigned int K = 0; K < 3; ++K)
            {
              double sum = 0;
              for (unsigned int I = 0; I < 3; ++I)
                sum += (F_inv_T[i][I] * F_inv_T[k][K] -
                        F_inv_T[i][K] * F_inv_T[k][I]) *
                       normal[I];
              response.dtraction_dF[i][k][K] = pressure * J * sum;
            }
    return response;
  }
} // namespace sarcomere
