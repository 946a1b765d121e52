// The worked example of doc/extending.md, the active law "twitch tension":
// sigma1D = T_max s(t - Td), s(tau) = (tau/tau_p) exp(1 - tau/tau_p) for
// tau >= 0 and 0 before. (1) In an isometric cube (F = I: Td varies across
// the fibres only, so the active stress is divergence-free) sigma1D at every
// quadrature point equals the closed form with Td interpolated there, for Q1
// neo-Hooke and Q2 Guccione with a penalty. (2) A cube with a free end
// shortens along the fibres and relaxes back as the twitch decays, in the
// homogeneous uniaxial state of neo-Hooke with that fibre stress. (3) The
// law and its entries appear in `sarcomere --print-parameters`.
#include <deal.II/fe/fe_values.h>

#include <sarcomere/scene.h>
#include <sarcomere/solver/solid.h>

#include <cmath>
#include <sstream>

#include "tests.h"

using namespace sarcomere;

namespace
{
  const double peak_tension = 0.4;
  const double time_to_peak = 0.1;

  double
  twitch(const double t, const double Td)
  {
    const double tau = (t - Td) / time_to_peak;
    return tau > 0 ? peak_tension * tau * std::exp(1 - tau) : 0;
  }

  std::string
  scene_text(const std::string &dirichlet, const std::string &settings)
  {
    std::ostringstream text;
    text << "subsection Mesh\n set Subdivisions = 2, 2, 2\nend\n"
         << "subsection Fibres\n set Direction = 1; 0; 0\nend\n"
         << "subsection Active law\n set Type = twitch tension\n"
         << " subsection twitch tension\n  set Peak tension = " << peak_tension
         << "\n  set Time to peak = " << time_to_peak << "\n end\nend\n"
         << "subsection Activation\n set Depolarization time = 0.05 + 0.1*y\n"
         << "end\n"
         << "subsection Boundary conditions\n set Dirichlet = " << dirichlet
         << "\nend\n"
         << "subsection Output\n set Print timing = false\n set Write VTU = "
            "false\nend\n"
         << settings;
    return text.str();
  }

  void
  isometric(const std::string &name, const std::string &settings)
  {
    write_file("scene.prm", scene_text("0: x; 1: x; 2: y; 4: z", settings));
    Scene scene;
    scene.read("scene.prm", {});
    Solid solid(scene);
    solid.setup();

    // Td at the quadrature points, in the order of Solid::active_stresses():
    // the linear interpolation of the vertex values of 0.05 + 0.1 y, exact
    // for this linear field.
    const Discretisation &d = solid.get_discretisation();
    FEValues<3>           fe_values(*d.mapping,
                          *d.linear_fe,
                          d.quadrature,
                          update_quadrature_points);
    std::vector<double>   Td;
    for (const auto &cell : d.triangulation.active_cell_iterators())
      {
        fe_values.reinit(cell);
        for (const Point<3> &x : fe_values.get_quadrature_points())
          Td.push_back(0.05 + 0.1 * x[1]);
      }

    double       max_difference = 0, max_displacement = 0, max_stress = 0;
    unsigned int n_steps = 0;
    for (unsigned int n = 1; n <= 30; ++n)
      {
        const double       t      = 0.02 * n;
        const NewtonReport report = solid.solve_time_step(t);
        AssertThrow(report.converged, ExcMessage("Newton failed"));
        const std::vector<double> stresses = solid.active_stresses();
        AssertThrow(stresses.size() == Td.size(), ExcInternalError());
        for (unsigned int q = 0; q < stresses.size(); ++q)
          {
            max_difference = std::max(max_difference,
                                      std::abs(stresses[q] - twitch(t, Td[q])));
            max_stress     = std::max(max_stress, stresses[q]);
          }
        max_displacement =
          std::max(max_displacement, solid.get_solution().linfty_norm());
        ++n_steps;
      }
    max_difference /= peak_tension;
    deallog << name << ": " << n_steps << " steps, " << Td.size()
            << " quadrature points, max sigma1D / T_max = "
            << max_stress / peak_tension
            << ", max |sigma1D(qp) - T_max s(t - Td(qp))| / T_max = "
            << max_difference
            << (max_difference < 1e-12 ? "  (equal: yes)" : "  (equal: NO)")
            << ", max |u| = " << max_displacement
            << (max_displacement < 1e-10 ? "  (F = I: yes)" : "  (F = I: NO)")
            << std::endl;
  }

  // The homogeneous uniaxial state of the free cube, F = diag(a, b, b), of
  // compressible neo-Hooke (mu, lambda) with the active fibre stress sigma:
  //   P_xx = mu (a - 1/a) + lambda ln J / a + sigma a = 0,
  //   P_yy = mu (b - 1/b) + lambda ln J / b = 0,   J = a b^2,
  // solved by Newton's method; returns a.
  double
  uniaxial_stretch(const double mu, const double lambda, const double sigma)
  {
    double a = 1, b = 1;
    for (unsigned int iteration = 0; iteration < 50; ++iteration)
      {
        const double L  = std::log(a * b * b);
        const double r0 = mu * (a - 1 / a) + lambda * L / a + sigma * a;
        const double r1 = mu * (b - 1 / b) + lambda * L / b;
        const double j00 =
          mu * (1 + 1 / (a * a)) + lambda * (1 - L) / (a * a) + sigma;
        const double j01 = 2 * lambda / (a * b);
        const double j10 = lambda / (a * b);
        const double j11 = mu * (1 + 1 / (b * b)) + lambda * (2 - L) / (b * b);
        const double det = j00 * j11 - j01 * j10;
        a -= (j11 * r0 - j01 * r1) / det;
        b -= (j00 * r1 - j10 * r0) / det;
      }
    return a;
  }

  // Uniform Td = 0: the cube shortens homogeneously along the fibres.
  void
  shortening()
  {
    const double mu = 1, lambda = 10;
    write_file(
      "scene.prm",
      scene_text("0: x; 2: y; 4: z",
                 "subsection Materials\n subsection neo-Hooke\n"
                 "  set Shear modulus = 1\n  set Lame lambda = 10\n"
                 " end\nend\n"
                 "subsection Activation\n set Depolarization time = 0\nend\n"
                 "subsection Postprocessing\n set Points = tip: 1, 0.5, 0.5\n"
                 "end\n"));
    Scene scene;
    scene.read("scene.prm", {});
    Solid solid(scene);
    solid.setup();
    double max_difference = 0;
    for (unsigned int n = 1; n <= 30; ++n)
      {
        const double       t      = 0.02 * n;
        const NewtonReport report = solid.solve_time_step(t);
        AssertThrow(report.converged, ExcMessage("Newton failed"));
        const double tip   = solid.point_positions()[0][0] - 1.;
        const double exact = uniaxial_stretch(mu, lambda, twitch(t, 0.)) - 1.;
        max_difference     = std::max(max_difference, std::abs(tip - exact));
        if (n % 5 == 0)
          deallog << "free end, t = " << t
                  << ": sigma1D / T_max = " << twitch(t, 0.) / peak_tension
                  << ", tip displacement u_x(1, 0.5, 0.5) = " << tip
                  << " (homogeneous uniaxial: " << exact << ")" << std::endl;
      }
    deallog << "free end: max |u_x(tip) - (a - 1)| = " << max_difference
            << (max_difference < 1e-8 ? "  (equal: yes)" : "  (equal: NO)")
            << std::endl;
  }
} // namespace

int
main()
{
  LogInitializer log(4);
  isometric("isometric, neo-Hooke Q1",
            "subsection Finite element\n set Polynomial degree = 1\nend\n");
  isometric("isometric, Guccione Q2, penalty",
            "subsection Materials\n set Passive law = Guccione\n"
            " set Incompressibility = penalty\n set Bulk modulus = 50\nend\n");
  shortening();

  // The law is listed in the Active law subsection: its description in the
  // documentation of Type (the comment lines above `set Type`, joined), and
  // its own subsection with its entries.
  std::string       printed;
  const int         status  = run_sarcomere("--print-parameters", printed);
  const std::size_t section = printed.find("subsection Active law");
  const std::size_t type    = printed.find("set Type", section);
  const std::size_t own = printed.find("subsection twitch tension", section);
  std::string       documentation;
  if (section != std::string::npos && type != std::string::npos)
    {
      std::istringstream comments(printed.substr(section, type - section));
      std::string        word;
      while (comments >> word)
        if (word != "#")
          documentation += word + " ";
    }
  const bool listed =
    documentation.find("twitch tension: sigma1D = T_max s(t - Td)") !=
    std::string::npos;
  deallog << "--print-parameters: exit status " << status
          << ", Active law/Type documents 'twitch tension': "
          << (listed ? "yes" : "NO") << std::endl;
  if (own != std::string::npos)
    {
      std::istringstream block(printed.substr(own));
      std::string        line;
      int                depth = 0;
      while (std::getline(block, line))
        {
          const std::string trimmed =
            line.substr(std::min(line.find_first_not_of(' '), line.size()));
          if (trimmed.rfind("subsection", 0) == 0)
            ++depth;
          else if (trimmed == "end" && --depth == 0)
            break;
          else if (trimmed.rfind("set ", 0) == 0)
            deallog << "Active law/twitch tension: " << trimmed << std::endl;
        }
    }
  else
    deallog << "Active law/twitch tension: NOT FOUND" << std::endl;
}
