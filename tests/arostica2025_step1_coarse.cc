// Step 1 of the 2025 elastodynamics benchmark (prm/arostica2025_step1.prm,
// doc/elastodynamics.md, section 7) on its coarsest mesh (20 Q2/Q1 cells) in
// steps of 5 ms, run by the executable from the scene file itself. Checks,
// from statistics.csv,
// - the energy balance of a beat with inertia and viscosity (eq. D.9),
//   W_active = W_pressure + D_dashpot + D_viscous + E_stored + E_kinetic,
//   to the time-discretisation error (6.5e-3 of the active work here in
//   steps of 5 ms; 3.7e-4 for the scene itself, 640 cells in steps of 1 ms);
// - that the body comes to rest: the kinetic energy at t = 1 s is below
//   1e-4 of its peak, and the stored energy below 1e-3 of the active work;
// - the traces of p0 and p1 and the cavity volume every 0.1 s (a regression
//   of the benchmark's reported quantities; the accuracy of the scene is
//   measured by benchmarks/arostica2025.py).
#include <algorithm>
#include <cmath>
#include <iomanip>

#include "tests.h"

int
main()
{
  LogInitializer log(4, false);
  std::string    screen;
  const int      status = run_sarcomere(
    std::string(SARCOMERE_SOURCE_DIR) + "/prm/arostica2025_step1.prm" +
      " --set 'Mesh/Ellipsoid transmural cells=1'" +
      " --set 'Mesh/Ellipsoid surface refinements=1'" +
      " --set 'Time/Time step=0.005' --set 'Output/Directory=run'" +
      " --set 'Output/Write VTU=false' --set 'Output/Print timing=false'",
    screen);
  deallog << "exit status " << status << std::endl;
  if (status != 0)
    {
      deallog << screen << std::endl;
      return 0;
    }
  auto columns = read_statistics("run/statistics.csv");
  deallog << "steps " << static_cast<int>(columns["step"].back()) << std::endl;

  const double W_active = columns["active_work"].back();
  const double W_p      = columns["pressure_work"].back();
  const double D        = columns["dashpot_dissipation"].back();
  const double D_v      = columns["viscous_dissipation"].back();
  const double E        = columns["stored_energy"].back();
  const double K        = columns["kinetic_energy"].back();
  const double K_max    = *std::max_element(columns["kinetic_energy"].begin(),
                                         columns["kinetic_energy"].end());
  const double residual = W_active - W_p - D - D_v - E - K;
  deallog << "active work " << W_active << " J = pressure work " << W_p
          << " + dashpot " << D << " + viscous " << D_v << " J + stored and "
          << "kinetic energy at the end" << std::endl;
  deallog << "balance residual / active work "
          << (std::abs(residual) < 1e-2 * W_active ? "< 1e-2: yes" : "NO")
          << std::endl;
  deallog << "at rest at t = 1 s: kinetic energy / peak < 1e-4: "
          << (K < 1e-4 * K_max ? "yes" : "NO")
          << ", stored energy / active work < 1e-3: "
          << (E < 1e-3 * W_active ? "yes" : "NO") << std::endl;

  deallog << "   t    p0: ux    uy    uz   p1: ux    uy    uz  [mm]  V [mL]"
          << std::endl;
  const auto &t = columns["time"];
  for (std::size_t i = 0; i < t.size(); i += 20)
    {
      std::ostringstream line;
      line << std::fixed << std::setprecision(1) << std::setw(4) << t[i];
      for (const char *p : {"p0", "p1"})
        for (const char *c : {"x", "y", "z"})
          line << std::setprecision(2) << std::setw(7)
               << std::round(1e5 * columns[std::string(p) + ":u" + c][i]) /
                      100. +
                    0.; // no -0.00
      line << std::setprecision(1) << std::setw(8)
           << 1e6 * columns["lv_volume"][i];
      deallog << line.str() << std::endl;
    }
}
