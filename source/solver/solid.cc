#include <deal.II/base/quadrature_lib.h>
#include <deal.II/base/work_stream.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_dgq.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_simplex_p.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping_fe.h>
#include <deal.II/fe/mapping_q.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/numerics/data_out.h>
#include <deal.II/numerics/vector_tools.h>
#include <deal.II/sundials/kinsol.h>

#include <sarcomere/activation/activation.h>
#include <sarcomere/boundary_conditions/boundary_conditions.h>
#include <sarcomere/materials/stress_response.h>
#include <sarcomere/mesh/mesh.h>
#include <sarcomere/solver/solid.h>

#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>

namespace sarcomere
{
  namespace
  {
    // The Dirichlet displacement as a function with the FE's components
    // (the pressure component, if any, is never constrained).
    class DirichletFunction : public Function<3>
    {
    public:
      DirichletFunction(const FunctionParser<3> &u_D,
                        const unsigned int       n_components)
        : Function<3>(n_components)
        , u_D(u_D)
      {}
      double
      value(const Point<3> &x, const unsigned int c) const override
      {
        return c < 3 ? u_D.value(x, c) : 0.;
      }

    private:
      const FunctionParser<3> &u_D;
    };
  } // namespace

  struct Solid::ScratchData
  {
    ScratchData(const Mapping<3>       &mapping,
                const FiniteElement<3> &fe,
                const Quadrature<3>    &quadrature,
                const Quadrature<2>    &face_quadrature)
      : fe_values(mapping,
                  fe,
                  quadrature,
                  update_values | update_gradients | update_JxW_values |
                    update_quadrature_points)
      , fe_face_values(mapping,
                       fe,
                       face_quadrature,
                       update_values | update_gradients |
                         update_normal_vectors | update_JxW_values |
                         update_quadrature_points)
      , displacement_gradients(quadrature.size())
      , pressure_values(quadrature.size())
      , face_displacement_gradients(face_quadrature.size())
    {}
    ScratchData(const ScratchData &other)
      : ScratchData(other.fe_values.get_mapping(),
                    other.fe_values.get_fe(),
                    other.fe_values.get_quadrature(),
                    other.fe_face_values.get_quadrature())
    {}

    FEValues<3>               fe_values;
    FEFaceValues<3>           fe_face_values;
    std::vector<Tensor<2, 3>> displacement_gradients;
    std::vector<double>       pressure_values;
    std::vector<Tensor<2, 3>> face_displacement_gradients;
  };

  struct Solid::CopyData
  {
    std::string                          failure; // empty if the cell succeeded
    FullMatrix<double>                   cell_matrix;
    Vector<double>                       cell_residual;
    std::vector<types::global_dof_index> dof_indices;
  };

  Solid::Solid(const Scene &scene)
    : scene(scene)
    , dof_handler(triangulation)
    , cell_data_dof_handler(triangulation)
    , mixed(scene.materials.incompressibility == Incompressibility::exact)
    , timer(std::cout,
            scene.output.print_timing ? TimerOutput::summary :
                                        TimerOutput::never,
            TimerOutput::wall_times)
  {
    dirichlet_displacement = make_function_parser<3>(
      scene.boundary_conditions.dirichlet_displacement,
      3,
      "x,y,z,t",
      "Boundary conditions/Dirichlet displacement");
    pressure = make_function_parser<3>(scene.boundary_conditions.pressure,
                                       1,
                                       "x,y,z,t",
                                       "Boundary conditions/Pressure");
    active_tension = make_function_parser<3>(scene.active_law.tension,
                                             1,
                                             "x,y,z,t",
                                             "Active law/Tension");
    if (scene.active_law.type == ActiveLawType::bcs)
      bcs_law = std::make_unique<BCSLaw>(scene.active_law.bcs, scene.active_law.scheme);

    // Cell averages of quadrature-point fields written to the VTU files.
    cell_field_names = {"fibre", "fibre", "fibre", "J", "fibre_strain", "fibre_stress"};
    if (bcs_law)
      for (const char *name : {"active_stiffness", "active_tension", "contractile_strain", "active_stress"})
        cell_field_names.emplace_back(name);
  }

  Solid::~Solid()
  {
    dof_handler.clear();
    cell_data_dof_handler.clear();
  }

  void
  Solid::make_finite_element()
  {
    const unsigned int k       = scene.finite_element.degree;
    const unsigned int n_gauss = k + 1 + scene.finite_element.extra_quadrature;
    if (triangulation.all_reference_cells_are_simplex())
      {
        mapping = std::make_unique<MappingFE<3>>(FE_SimplexP<3>(1));
        linear_fe = std::make_unique<FE_SimplexP<3>>(1);
        fe      = mixed ? std::make_unique<FESystem<3>>(FE_SimplexP<3>(k),
                                                   3,
                                                   FE_SimplexP<3>(k - 1),
                                                   1) :
                          std::make_unique<FESystem<3>>(FE_SimplexP<3>(k), 3);
        cell_data_fe    = std::make_unique<FESystem<3>>(FE_SimplexDGP<3>(0),
                                                     cell_field_names.size());
        quadrature      = QGaussSimplex<3>(std::min(n_gauss, 4u));
        face_quadrature = QGaussSimplex<2>(std::min(n_gauss, 4u));
        description     = std::string(mixed ? "P" : "P") +
                      std::to_string(k) + (mixed ? "/P" + std::to_string(k - 1) : "") +
                      " tetrahedra";
      }
    else
      {
        // Quadratic geometry on curved meshes (the ellipsoid) even for Q1.
        mapping = std::make_unique<MappingQ<3>>(
          scene.mesh.type == "truncated ellipsoid" ? std::max(k, 2u) : k);
        linear_fe = std::make_unique<FE_Q<3>>(1);
        fe = mixed ? std::make_unique<FESystem<3>>(FE_Q<3>(k), 3, FE_Q<3>(k - 1), 1) :
                     std::make_unique<FESystem<3>>(FE_Q<3>(k), 3);
        cell_data_fe    = std::make_unique<FESystem<3>>(FE_DGQ<3>(0),
                                                     cell_field_names.size());
        quadrature      = QGauss<3>(n_gauss);
        face_quadrature = QGauss<2>(n_gauss);
        description     = "Q" + std::to_string(k) +
                      (mixed ? "/Q" + std::to_string(k - 1) : "") +
                      " hexahedra";
      }
    if (scene.materials.incompressibility == Incompressibility::penalty)
      description += ", volumetric penalty";
  }

  void
  Solid::setup()
  {
    make_mesh(scene.mesh, triangulation);
    scene.boundary_conditions.check_against(triangulation);
    {
      const auto ids = triangulation.get_boundary_ids();
      for (const auto id : scene.output.cavity_ids)
        AssertThrow(std::find(ids.begin(), ids.end(), id) != ids.end(),
                    ExcMessage("Postprocessing/Cavity boundary ids names boundary id " +
                               std::to_string(id) + ", which the mesh does not have."));
    }
    make_finite_element();

    dof_handler.distribute_dofs(*fe);
    cell_data_dof_handler.distribute_dofs(*cell_data_fe);

    zero_constraints.clear();
    add_dirichlet_constraints(Functions::ZeroFunction<3>(fe->n_components()), zero_constraints);
    zero_constraints.close();

    DynamicSparsityPattern dsp(dof_handler.n_dofs());
    DoFTools::make_sparsity_pattern(dof_handler, dsp, zero_constraints, false);
    sparsity_pattern.copy_from(dsp);
    system_matrix.reinit(sparsity_pattern);
    solution.reinit(dof_handler.n_dofs());

    setup_quadrature_point_data();
    locate_points();

    std::vector<std::string> columns = {"step",
                                        "time",
                                        "newton_iterations",
                                        "initial_residual",
                                        "final_residual"};
    if (scene.active_law.type != ActiveLawType::none)
      for (const char *c : {"mean_active_stress", "max_active_stress"})
        columns.push_back(c);
    if (!scene.output.cavity_ids.empty())
      columns.push_back("cavity_volume");
    for (const auto &[label, x] : scene.output.points)
      for (const char *c : {":x", ":y", ":z"})
        columns.push_back(label + c);
    statistics.set_columns(columns);
  }

  void
  Solid::setup_quadrature_point_data()
  {
    fibres = std::make_unique<FibreField>(scene.fibres, triangulation, scene.mesh.ellipsoid);
    FEValues<3> linear_values(*mapping, *linear_fe, quadrature,
                              update_values | update_quadrature_points);
    quadrature_point_data.initialize(triangulation.begin_active(),
                                     triangulation.end(),
                                     quadrature.size());
    std::vector<Tensor<1, 3>> cell_fibres;
    for (const auto &cell : triangulation.active_cell_iterators())
      {
        linear_values.reinit(cell);
        fibres->at_quadrature_points(cell, linear_values, cell_fibres);
        const auto data = quadrature_point_data.get_data(cell);
        for (unsigned int q = 0; q < quadrature.size(); ++q)
          data[q]->fibre = cell_fibres[q];
      }
    if (!bcs_law)
      return;

    // Nodal Td, APD and initial (kc, tau_c), interpolated with the linear
    // element to the quadrature points, or averaged over the cell's vertices.
    const auto &a = scene.activation;
    const std::vector<double> Td = vertex_field(triangulation, a.depolarization_time,
      a.depolarization_time_file, 1, "Activation/Depolarization time");
    const std::vector<double> APD = vertex_field(triangulation, a.action_potential_duration,
      a.action_potential_duration_file, 1, "Activation/Action potential duration");
    const std::vector<double> initial = vertex_field(triangulation,
      scene.active_law.initial_condition, "", 2, "Active law/BCS/Initial condition");
    sarcomere_data.initialize(triangulation.begin_active(), triangulation.end(), quadrature.size());
    for (const auto &cell : triangulation.active_cell_iterators())
      {
        linear_values.reinit(cell);
        const auto data = sarcomere_data.get_data(cell);
        for (unsigned int q = 0; q < quadrature.size(); ++q)
          {
            std::array<double, 4> value = {{0, 0, 0, 0}}; // Td, APD, kc, tau_c
            for (const unsigned int v : cell->vertex_indices())
              {
                const double w = a.cell_centre ? 1.0 / cell->n_vertices() :
                                                 linear_values.shape_value(v, q);
                const unsigned int i = cell->vertex_index(v);
                value[0] += w * Td[i];
                value[1] += w * APD[i];
                value[2] += w * initial[2 * i];
                value[3] += w * initial[2 * i + 1];
              }
            try
              {
                check_activation(value[0], value[1], a.heart_period);
              }
            catch (const std::exception &exc)
              {
                AssertThrow(false, ExcMessage("Activation: " + error_message(exc)));
              }
            AssertThrow(value[2] >= 0,
                        ExcMessage("Active law/BCS/Initial condition: the active "
                                   "stiffness kc must be >= 0."));
            data[q]->depolarization_time       = value[0];
            data[q]->action_potential_duration = value[1];
            data[q]->state.stiffness           = value[2];
            data[q]->state.tension             = value[3];
            // At rest in the reference configuration e1D = ec = 0, so the
            // series element carries no stress: sigma1D = 0.
          }
      }
  }

  std::pair<double, double>
  Solid::active_fibre_stress(const SarcomerePoint *point,
                             const Point<3>       &x,
                             const double          e1D,
                             const double          t,
                             BCSState             *trial) const
  {
    if (!bcs_law)
      return {active_tension->value(x), 0.};

    const BCSState &old = point->state;
    // Before its first depolarisation a point with kc = tau_c = 0 carries no
    // active stress, and its Maxwell branch (relaxation time mu/Es) is taken
    // as relaxed, ec = e1D: such cells cost nothing beyond the passive law.
    if (t <= point->depolarization_time && old.stiffness == 0 && old.tension == 0)
      {
        if (trial)
          *trial = BCSState{0., 0., e1D, e1D};
        return {0., 0.};
      }
    const BCSParameters    &p       = scene.active_law.bcs;
    const ElectricalCommand command = electrical_command(time, t, point->depolarization_time,
                                                         point->action_potential_duration,
                                                         scene.activation.heart_period, p.katp, p.krs);
    const BCSResponse response = bcs_law->update(old, e1D, command, t - time);
    if (trial)
      *trial = response.state;
    return {response.stress, response.dstress_dstrain};
  }

  void
  Solid::commit_quadrature_point_state(const double t)
  {
    if (bcs_law)
      {
        FEValues<3> fe_values(*mapping, *fe, quadrature, update_gradients | update_quadrature_points);
        std::vector<Tensor<2, 3>> grad_u(quadrature.size());
        for (const auto &cell : dof_handler.active_cell_iterators())
          {
            fe_values.reinit(cell);
            fe_values[FEValuesExtractors::Vector(0)].get_function_gradients(solution, grad_u);
            const auto geometry = quadrature_point_data.get_data(cell);
            const auto points   = sarcomere_data.get_data(cell);
            for (unsigned int q = 0; q < quadrature.size(); ++q)
              {
                const Tensor<2, 3> F = unit_symmetric_tensor<3>() + grad_u[q];
                BCSState           trial;
                points[q]->stress = active_fibre_stress(points[q].get(),
                                                        fe_values.quadrature_point(q),
                                                        fibre_strain(F, geometry[q]->fibre),
                                                        t,
                                                        &trial)
                                      .first;
                points[q]->state = trial;
              }
          }
      }
    time = t;
  }

  std::vector<double>
  Solid::active_stresses() const
  {
    std::vector<double> stresses;
    if (bcs_law)
      for (const auto &cell : triangulation.active_cell_iterators())
        for (const auto &point : sarcomere_data.get_data(cell))
          stresses.push_back(point->stress);
    else if (scene.active_law.type == ActiveLawType::prescribed_tension)
      {
        active_tension->set_time(time);
        FEValues<3> fe_values(*mapping, *fe, quadrature, update_quadrature_points);
        for (const auto &cell : dof_handler.active_cell_iterators())
          {
            fe_values.reinit(cell);
            for (unsigned int q = 0; q < quadrature.size(); ++q)
              stresses.push_back(active_tension->value(fe_values.quadrature_point(q)));
          }
      }
    return stresses;
  }

  void
  Solid::locate_points()
  {
    located_points.clear();
    for (const auto &[label, x] : scene.output.points)
      {
        LocatedPoint located;
        bool         found_cell = false;
        try
          {
            const auto found =
              GridTools::find_active_cell_around_point(*mapping, triangulation, x);
            found_cell = found.first.state() == IteratorState::valid;
            if (found_cell)
              {
                located.cell = typename DoFHandler<3>::active_cell_iterator(
                  &triangulation, found.first->level(), found.first->index(), &dof_handler);
                located.reference_point = found.second;
              }
          }
        catch (...)
          {}
        std::ostringstream where;
        where << x;
        AssertThrow(found_cell,
                    ExcMessage("Postprocessing/Points: the point '" + label +
                               "' (" + where.str() + ") lies outside the mesh."));
        located_points.push_back(located);
      }
  }

  // V = -1/3 int_Gamma (x - x0) . cof(F) N dA over the cavity surface, whose
  // outward normal N points into the cavity; the closing plane through x0
  // adds nothing since (x - x0) . n = 0 on it.
  double
  Solid::cavity_volume() const
  {
    FEFaceValues<3> fe_face_values(*mapping, *fe, face_quadrature,
                                   update_values | update_gradients | update_normal_vectors |
                                     update_JxW_values | update_quadrature_points);
    std::vector<Tensor<2, 3>> grad_u(face_quadrature.size());
    std::vector<Tensor<1, 3>> u(face_quadrature.size());
    const auto               &ids    = scene.output.cavity_ids;
    double                    volume = 0;
    for (const auto &cell : dof_handler.active_cell_iterators())
      for (const unsigned int f : cell->face_indices())
        if (cell->face(f)->at_boundary() &&
            std::find(ids.begin(), ids.end(), cell->face(f)->boundary_id()) != ids.end())
          {
            fe_face_values.reinit(cell, f);
            fe_face_values[FEValuesExtractors::Vector(0)].get_function_gradients(solution, grad_u);
            fe_face_values[FEValuesExtractors::Vector(0)].get_function_values(solution, u);
            for (unsigned int q = 0; q < face_quadrature.size(); ++q)
              {
                const Tensor<2, 3> F = unit_symmetric_tensor<3>() + grad_u[q];
                const Tensor<1, 3> x =
                  fe_face_values.quadrature_point(q) + u[q] - scene.output.cavity_base_point;
                volume -= x * (determinant(F) * transpose(invert(F)) *
                               fe_face_values.normal_vector(q)) *
                          fe_face_values.JxW(q) / 3.;
              }
          }
    return volume;
  }

  std::vector<Point<3>>
  Solid::point_positions() const
  {
    std::vector<Point<3>> positions;
    for (const auto &located : located_points)
      {
        FEValues<3> fe_values(*mapping,
                              *fe,
                              Quadrature<3>(located.reference_point),
                              update_values | update_quadrature_points);
        fe_values.reinit(located.cell);
        std::vector<Tensor<1, 3>> u(1);
        fe_values[FEValuesExtractors::Vector(0)].get_function_values(solution, u);
        positions.push_back(fe_values.quadrature_point(0) + u[0]);
      }
    return positions;
  }

  AffineConstraints<double>
  Solid::dirichlet_constraints(const double t) const
  {
    dirichlet_displacement->set_time(t);
    const DirichletFunction u_D(*dirichlet_displacement, fe->n_components());
    AffineConstraints<double> constraints;
    add_dirichlet_constraints(u_D, constraints);
    constraints.close();
    return constraints;
  }

  void
  Solid::add_dirichlet_constraints(const Function<3> &values,
                                   AffineConstraints<double> &constraints) const
  {
    for (const auto &[id, mask] : scene.boundary_conditions.dirichlet)
      {
        std::vector<bool> component_mask(fe->n_components(), false);
        for (unsigned int d = 0; d < 3; ++d)
          component_mask[d] = mask[d];
        VectorTools::interpolate_boundary_values(
          *mapping, dof_handler, id, values, constraints, ComponentMask(component_mask));
      }
  }

  // Residual and tangent of one cell (doc/equations.md, eqs. 1.3 and 4.1):
  //   R_i = int P : grad N_i dV [+ int (J - 1) N^p_i dV]
  //         + int p cof(F) N . N_i dA,
  // with the derivative of P from the quadrature-point kernel.
  void
  Solid::local_assemble(const typename DoFHandler<3>::active_cell_iterator &cell,
                        ScratchData                                         &scratch,
                        CopyData                                            &copy,
                        const Vector<double>                                &u,
                        const double                                         t,
                        const bool tangent) const
  {
    const unsigned int dofs_per_cell = fe->n_dofs_per_cell();
    copy.cell_residual.reinit(dofs_per_cell);
    if (tangent)
      copy.cell_matrix.reinit(dofs_per_cell, dofs_per_cell);
    copy.dof_indices.resize(dofs_per_cell);
    cell->get_dof_indices(copy.dof_indices);

    const FEValuesExtractors::Vector displacement(0);
    const FEValuesExtractors::Scalar pressure_field(3);

    FEValues<3> &fe_values = scratch.fe_values;
    fe_values.reinit(cell);
    fe_values[displacement].get_function_gradients(u, scratch.displacement_gradients);
    if (mixed)
      fe_values[pressure_field].get_function_values(u, scratch.pressure_values);

    const auto qp_data = quadrature_point_data.get_data(cell);
    const bool active  = scene.active_law.type != ActiveLawType::none;
    std::vector<std::shared_ptr<const SarcomerePoint>> sarcomeres;
    if (bcs_law)
      sarcomeres = sarcomere_data.get_data(cell);
    else if (active)
      active_tension->set_time(t);

    StressResponse               response;
    std::vector<Tensor<2, 3>>    A_grad(dofs_per_cell); // g_i . A[c_i]
    for (unsigned int q = 0; q < quadrature.size(); ++q)
      {
        const Tensor<2, 3> F =
          unit_symmetric_tensor<3>() + scratch.displacement_gradients[q];
        const Tensor<1, 3> &fibre = qp_data[q]->fibre;
        passive_response(scene.materials,
                         F,
                         mixed ? scratch.pressure_values[q] : 0.,
                         fibre,
                         tangent,
                         response);
        if (active)
          {
            const auto [stress, dstress_dstrain] =
              active_fibre_stress(bcs_law ? sarcomeres[q].get() : nullptr,
                                  fe_values.quadrature_point(q),
                                  fibre_strain(F, fibre),
                                  t,
                                  nullptr);
            add_active_fibre_stress(F, fibre, stress, dstress_dstrain, tangent, response);
          }

        const double JxW = fe_values.JxW(q);
        for (unsigned int i = 0; i < dofs_per_cell; ++i)
          {
            const unsigned int c_i = fe->system_to_component_index(i).first;
            if (c_i < 3)
              copy.cell_residual(i) +=
                (response.P[c_i] * fe_values.shape_grad(i, q)) * JxW;
            else
              copy.cell_residual(i) +=
                response.constraint * fe_values.shape_value(i, q) * JxW;
          }
        if (!tangent)
          continue;

        for (unsigned int i = 0; i < dofs_per_cell; ++i)
          {
            const unsigned int c_i = fe->system_to_component_index(i).first;
            if (c_i < 3)
              {
                const Tensor<1, 3> g_i = fe_values.shape_grad(i, q);
                for (unsigned int k = 0; k < 3; ++k)
                  for (unsigned int L = 0; L < 3; ++L)
                    {
                      double sum = 0;
                      for (unsigned int J = 0; J < 3; ++J)
                        sum += g_i[J] * response.A[c_i][J][k][L];
                      A_grad[i][k][L] = sum * JxW;
                    }
              }
          }
        for (unsigned int i = 0; i < dofs_per_cell; ++i)
          {
            const unsigned int c_i = fe->system_to_component_index(i).first;
            for (unsigned int j = 0; j < dofs_per_cell; ++j)
              {
                const unsigned int c_j = fe->system_to_component_index(j).first;
                if (c_i < 3 && c_j < 3)
                  copy.cell_matrix(i, j) +=
                    A_grad[i][c_j] * fe_values.shape_grad(j, q);
                else if (c_i < 3)
                  copy.cell_matrix(i, j) +=
                    (response.dP_dp[c_i] * fe_values.shape_grad(i, q)) *
                    fe_values.shape_value(j, q) * JxW;
                else if (c_j < 3)
                  copy.cell_matrix(i, j) +=
                    (response.dP_dp[c_j] * fe_values.shape_grad(j, q)) *
                    fe_values.shape_value(i, q) * JxW;
              }
          }
      }

    // Follower pressure on the faces that carry it.
    if (scene.boundary_conditions.pressure_ids.empty() || !cell->at_boundary())
      return;
    pressure->set_time(t);
    for (const unsigned int f : cell->face_indices())
      {
        if (!cell->face(f)->at_boundary() ||
            scene.boundary_conditions.pressure_ids.count(
              cell->face(f)->boundary_id()) == 0)
          continue;
        FEFaceValues<3> &fe_face_values = scratch.fe_face_values;
        fe_face_values.reinit(cell, f);
        fe_face_values[displacement].get_function_gradients(
          u, scratch.face_displacement_gradients);
        for (unsigned int q = 0; q < face_quadrature.size(); ++q)
          {
            const Tensor<2, 3> F =
              unit_symmetric_tensor<3>() + scratch.face_displacement_gradients[q];
            const FollowerPressureResponse load =
              follower_pressure(pressure->value(fe_face_values.quadrature_point(q)),
                                F,
                                fe_face_values.normal_vector(q),
                                tangent);
            const double JxW = fe_face_values.JxW(q);
            for (unsigned int i = 0; i < dofs_per_cell; ++i)
              {
                const unsigned int c_i = fe->system_to_component_index(i).first;
                if (c_i >= 3)
                  continue;
                const double N_i = fe_face_values.shape_value(i, q) * JxW;
                copy.cell_residual(i) += load.traction[c_i] * N_i;
                if (tangent)
                  for (unsigned int j = 0; j < dofs_per_cell; ++j)
                    {
                      const unsigned int c_j =
                        fe->system_to_component_index(j).first;
                      if (c_j < 3)
                        copy.cell_matrix(i, j) +=
                          (load.dtraction_dF[c_i][c_j] *
                           fe_face_values.shape_grad(j, q)) *
                          N_i;
                    }
              }
          }
      }
  }

  void
  Solid::assemble(const Vector<double>            &u,
                  const double                     t,
                  Vector<double>                  *residual,
                  SparseMatrix<double>            *matrix,
                  const AffineConstraints<double> *constraints_in)
  {
    const AffineConstraints<double> &constraints =
      constraints_in ? *constraints_in : zero_constraints;
    TimerOutput::Scope timer_section(timer,
                                     matrix ? "Assemble Jacobian" :
                                              "Assemble residual");
    Vector<double> local_residual;
    Vector<double> &rhs = residual ? *residual : local_residual;
    rhs.reinit(dof_handler.n_dofs());
    if (matrix)
      *matrix = 0;
    force_scale = 0;

    const bool  tangent = matrix != nullptr;
    std::string failure;
    WorkStream::run(
      dof_handler.begin_active(),
      dof_handler.end(),
      [&](const typename DoFHandler<3>::active_cell_iterator &cell,
          ScratchData                                         &scratch,
          CopyData                                            &copy) {
        // Exceptions do not leave WorkStream's worker threads: a failing
        // cell (an inverted element, a failed local BCS solve) is reported
        // through its copy data and rethrown below on the calling thread.
        copy.failure.clear();
        try
          {
            local_assemble(cell, scratch, copy, u, t, tangent);
          }
        catch (const std::exception &exc)
          {
            copy.failure = error_message(exc);
          }
      },
      [&](const CopyData &copy) {
        if (!copy.failure.empty())
          {
            failure = copy.failure;
            return;
          }
        for (const double r : copy.cell_residual)
          force_scale = std::max(force_scale, std::abs(r));
        if (tangent)
          constraints.distribute_local_to_global(
            copy.cell_matrix, copy.cell_residual, copy.dof_indices, *matrix, rhs);
        else
          constraints.distribute_local_to_global(copy.cell_residual,
                                                 copy.dof_indices,
                                                 rhs);
      },
      ScratchData(*mapping, *fe, quadrature, face_quadrature),
      CopyData());
    AssertThrow(failure.empty(), ExcMessage(failure));
  }

  NewtonReport
  Solid::solve_time_step(const double t)
  {
    NewtonReport         report;
    const Vector<double> start = solution;
    Vector<double>       residual;

    // Predictor for a change of the Dirichlet values g: one linearised step
    //   K_ff du_f = -R_f - K_fc du_c,  du_c = g(t) - u_c,
    // which spreads the boundary increment into the interior (setting
    // only the boundary values could invert the boundary cells).
    {
      AffineConstraints<double> increment = dirichlet_constraints(t);
      double                    change    = 0;
      for (const auto &line : increment.get_lines())
        {
          // Store -du_c: the copier forms R_f - K_fc (-du_c).
          const double du_c = line.inhomogeneity - solution(line.index);
          increment.set_inhomogeneity(line.index, -du_c);
          change = std::max(change, std::abs(du_c));
        }
      if (change > 0)
        {
          assemble(solution, t, &residual, &system_matrix, &increment);
          Vector<double> minus_du(solution.size());
          jacobian_factorization.factorize(system_matrix);
          jacobian_factorization.vmult(minus_du, residual);
          increment.distribute(minus_du);
          solution -= minus_du;
        }
    }

    try
      {
        assemble(solution, t, &residual, nullptr);
      }
    catch (const std::exception &)
      {
        solution = start;
        report.residuals.push_back(std::numeric_limits<double>::quiet_NaN());
        return report;
      }
    const double initial_residual = residual.linfty_norm();
    // Below 1e3 machine epsilons of the largest cell contribution (the force
    // scale of the problem) a residual is round-off.
    const double tolerance =
      std::max({scene.nonlinear_solver.kinsol.function_tolerance,
                scene.nonlinear_solver.relative_tolerance * initial_residual,
                1e3 * std::numeric_limits<double>::epsilon() * force_scale});
    report.residuals.push_back(initial_residual);
    if (initial_residual <= tolerance)
      {
        report.converged = true;
        commit_quadrature_point_state(t);
        return report;
      }
    if (!std::isfinite(initial_residual))
      {
        solution = start;
        return report;
      }
    report.residuals.clear();

    auto data               = scene.nonlinear_solver.kinsol;
    data.function_tolerance = tolerance;
    SUNDIALS::KINSOL<Vector<double>> kinsol(data);
    kinsol.reinit_vector = [&](Vector<double> &v) { v.reinit(dof_handler.n_dofs()); };
    kinsol.residual = [&](const Vector<double> &u, Vector<double> &F) {
      try
        {
          assemble(u, t, &F, nullptr);
        }
      catch (const std::exception &)
        {
          return 1; // recoverable: e.g. an inverted element in a trial state
        }
      return 0;
    };
    // The 9.4 wrapper ignores the return value of setup_jacobian: a failed
    // set-up is remembered and reported by the linear solve instead.
    bool jacobian_failed = false;
    kinsol.setup_jacobian = [&](const Vector<double> &u, const Vector<double> &F) {
      report.residuals.push_back(F.linfty_norm());
      try
        {
          assemble(u, t, nullptr, &system_matrix);
          TimerOutput::Scope timer_section(timer, "Factorise (UMFPACK)");
          jacobian_factorization.factorize(system_matrix);
          jacobian_failed = false;
        }
      catch (const std::exception &)
        {
          jacobian_failed = true;
        }
      return 0;
    };
    kinsol.solve_with_jacobian =
      [&](const Vector<double> &rhs, Vector<double> &dst, const double) {
        if (jacobian_failed)
          {
            dst = 0;
            return 1;
          }
        TimerOutput::Scope timer_section(timer, "Solve (UMFPACK)");
        jacobian_factorization.vmult(dst, rhs);
        return 0;
      };

    try
      {
        report.iterations = kinsol.solve(solution);
        // Release builds of KINSOL do not report failure: check it here.
        assemble(solution, t, &residual, nullptr);
        const double final_residual = residual.linfty_norm();
        report.residuals.push_back(final_residual);
        report.converged = std::isfinite(final_residual) && final_residual <= tolerance;
      }
    catch (const std::exception &)
      {
        report.converged = false;
      }
    if (report.converged)
      commit_quadrature_point_state(t);
    else
      solution = start;
    return report;
  }

  std::vector<double>
  Solid::statistics_values(const double t, const NewtonReport &report) const
  {
    std::vector<double> values = {0.,
                                  t,
                                  double(report.iterations),
                                  report.residuals.front(),
                                  report.residuals.back()};
    if (scene.active_law.type != ActiveLawType::none)
      {
        const std::vector<double> stresses = active_stresses();
        double                    sum = 0, max = -std::numeric_limits<double>::max();
        for (const double s : stresses)
          {
            sum += s;
            max = std::max(max, s);
          }
        values.push_back(sum / stresses.size());
        values.push_back(max);
      }
    if (!scene.output.cavity_ids.empty())
      values.push_back(cavity_volume());
    for (const Point<3> &x : point_positions())
      for (unsigned int d = 0; d < 3; ++d)
        values.push_back(x[d]);
    return values;
  }

  void
  Solid::output_results(const unsigned int step, const double t)
  {
    TimerOutput::Scope timer_section(timer, "Output");
    // Cell averages of the quadrature-point fields (DG0).
    const std::vector<std::string> &names = cell_field_names;
    Vector<double> cell_fields(cell_data_dof_handler.n_dofs());
    FEValues<3> fe_values(*mapping, *fe, quadrature, update_gradients |
                                                       update_values |
                                                       update_JxW_values |
                                                       update_quadrature_points);
    std::vector<Tensor<2, 3>> grad_u(quadrature.size());
    std::vector<double>       p(quadrature.size(), 0.);
    std::vector<types::global_dof_index> cell_dofs(cell_data_fe->n_dofs_per_cell());
    active_tension->set_time(t);
    auto data_cell = cell_data_dof_handler.begin_active();
    for (const auto &cell : dof_handler.active_cell_iterators())
      {
        fe_values.reinit(cell);
        fe_values[FEValuesExtractors::Vector(0)].get_function_gradients(solution, grad_u);
        if (mixed)
          fe_values[FEValuesExtractors::Scalar(3)].get_function_values(solution, p);
        const auto     qp_data = quadrature_point_data.get_data(cell);
        Vector<double> average(names.size());
        double         volume = 0;
        for (unsigned int q = 0; q < quadrature.size(); ++q)
          {
            const Tensor<2, 3> F = unit_symmetric_tensor<3>() + grad_u[q];
            const Tensor<1, 3> &fibre = qp_data[q]->fibre;
            StressResponse      response;
            passive_response(scene.materials, F, p[q], fibre, false, response);
            if (bcs_law)
              {
                const SarcomerePoint &point = *sarcomere_data.get_data(cell)[q];
                add_active_fibre_stress(F, fibre, point.stress, 0., false, response);
                average[6] += point.state.stiffness * fe_values.JxW(q);
                average[7] += point.state.tension * fe_values.JxW(q);
                average[8] += point.state.contractile_strain * fe_values.JxW(q);
                average[9] += point.stress * fe_values.JxW(q);
              }
            else if (scene.active_law.type != ActiveLawType::none)
              add_active_fibre_stress(
                F, fibre, active_tension->value(fe_values.quadrature_point(q)), 0., false, response);
            const double JxW = fe_values.JxW(q);
            for (unsigned int d = 0; d < 3; ++d)
              average[d] += fibre[d] * JxW;
            average[3] += determinant(F) * JxW;
            average[4] += fibre_strain(F, fibre) * JxW;
            average[5] += fibre_cauchy_stress(F, response.P, fibre) * JxW;
            volume += JxW;
          }
        data_cell->get_dof_indices(cell_dofs);
        for (unsigned int c = 0; c < names.size(); ++c)
          cell_fields(cell_dofs[c]) = average[c] / volume;
        ++data_cell;
      }

    DataOut<3> data_out;
    std::vector<std::string> solution_names(3, "displacement");
    std::vector<DataComponentInterpretation::DataComponentInterpretation>
      interpretation(3, DataComponentInterpretation::component_is_part_of_vector);
    if (mixed)
      {
        solution_names.emplace_back("pressure");
        interpretation.push_back(DataComponentInterpretation::component_is_scalar);
      }
    data_out.add_data_vector(dof_handler, solution, solution_names, interpretation);
    std::vector<DataComponentInterpretation::DataComponentInterpretation>
      cell_interpretation(3, DataComponentInterpretation::component_is_part_of_vector);
    cell_interpretation.resize(names.size(),
                               DataComponentInterpretation::component_is_scalar);
    data_out.add_data_vector(cell_data_dof_handler, cell_fields, names, cell_interpretation);

    const bool simplex = triangulation.all_reference_cells_are_simplex();
    DataOutBase::VtkFlags flags;
    flags.write_higher_order_cells = !simplex;
    data_out.set_flags(flags);
    data_out.build_patches(*mapping, simplex ? 1 : scene.finite_element.degree);

    const std::string name = "solution-" + Utilities::int_to_string(step, 5) + ".vtu";
    std::ofstream     vtu(scene.output.directory + "/" + name);
    AssertThrow(vtu.good(),
                ExcMessage("Cannot write " + scene.output.directory + "/" + name + "."));
    data_out.write_vtu(vtu);
    pvd_records.emplace_back(t, name);
    std::ofstream pvd(scene.output.directory + "/solution.pvd");
    DataOutBase::write_pvd_record(pvd, pvd_records);
  }

  void
  Solid::run()
  {
    std::cout << "sarcomere: " << description << ", "
              << triangulation.n_active_cells() << " cells, "
              << dof_handler.n_dofs() << " DoFs" << std::endl;
    std::filesystem::create_directories(scene.output.directory);
    const std::string statistics_file = scene.output.directory + "/statistics.csv";

    Timer        wall_clock;
    double       t        = 0;
    double       dt       = scene.time.time_step;
    unsigned int step     = 0;
    unsigned int n_newton = 0;
    unsigned int cuts     = 0;
    const double end_time = scene.time.end_time;
    if (scene.output.write_vtu)
      output_results(0, 0.);
    while (t < end_time * (1 - 1e-12))
      {
        // Steps never cross a point of the nominal grid k * Time/Time step,
        // and times on it are exact multiples (no accumulated round-off):
        // activation switches at grid times then fall on step boundaries.
        const double nominal  = scene.time.time_step;
        const double next_k   = std::floor(t / nominal + 1e-9) + 1;
        double       t_new    = std::min({t + dt, next_k * nominal, end_time});
        if (std::abs(t_new - next_k * nominal) < 1e-9 * nominal)
          t_new = next_k * nominal;
        const NewtonReport report = solve_time_step(t_new);
        if (!report.converged)
          {
            AssertThrow(cuts < scene.time.max_step_cuts,
                        ExcMessage("Newton's method did not converge at t = " +
                                   std::to_string(t_new) + " after " +
                                   std::to_string(cuts) +
                                   " step cuts (Time/Maximum step cuts); last "
                                   "residual " +
                                   std::to_string(report.residuals.back()) + "."));
            ++cuts;
            dt *= 0.5;
            std::cout << "  step to t = " << std::setprecision(8) << t_new
                      << " did not converge (|R|:";
            for (const double r : report.residuals)
              std::cout << ' ' << std::scientific << std::setprecision(1) << r;
            std::cout << std::defaultfloat << std::setprecision(6)
                      << "): halving the step to " << dt << std::endl;
            continue;
          }
        t = t_new;
        ++step;
        cuts = 0;
        dt   = std::min(2 * dt, scene.time.time_step);
        n_newton += report.iterations;

        std::cout << "step " << std::setw(4) << step << "  t = " << std::setw(10)
                  << std::setprecision(6) << t << "  Newton " << std::setw(2)
                  << report.iterations << "  |R|:";
        for (const double r : report.residuals)
          std::cout << ' ' << std::scientific << std::setprecision(1) << r;
        std::cout << std::defaultfloat << std::setprecision(6) << std::endl;

        std::vector<double> values = statistics_values(t, report);
        values[0] = step;
        statistics.add_row(values, statistics_file);
        if (scene.output.write_vtu &&
            (step % scene.output.interval == 0 || t >= end_time * (1 - 1e-12)))
          output_results(step, t);
      }

    std::cout << "summary: " << step << " steps, " << n_newton
              << " Newton iterations" << std::endl;
    if (!scene.output.cavity_ids.empty())
      std::cout << "  cavity volume: " << std::setprecision(7) << cavity_volume() << std::endl;
    const auto positions = point_positions();
    for (unsigned int i = 0; i < positions.size(); ++i)
      std::cout << "  point " << scene.output.points[i].first << ": "
                << std::setprecision(7) << positions[i][0] << ' '
                << positions[i][1] << ' ' << positions[i][2] << std::endl;
    if (scene.output.print_timing)
      std::cout << "  wall time " << std::setprecision(3) << wall_clock.wall_time()
                << " s" << std::endl;
  }
} // namespace sarcomere
