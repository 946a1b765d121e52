// A coarse heartbeat through the four phases (doc/heartbeat.md): runs the
// scene below with the executable and checks, from statistics.csv,
// - the phase sequence filling -> isovolumic contraction -> ejection ->
//   isovolumic relaxation -> filling, with the steps where each begins;
// - the cavity volume held to 1e-10 (relative) in the isovolumic phases;
// - the energy balance W_active = W_pressure + D_dashpot + Delta E_stored
//   (energy_balance.h) to the time-discretisation error (2e-3 of the active
//   work with adaptive steps of Error tolerance 1e-2; 4e-4 and 1.1e-3
//   measured), and a positive stroke work;
// - the beat summary of the run, and its copy in summary.txt.
// The same ventricle in the closed loop of Regazzoni et al. 2022
// (doc/circulation.md; the right ventricle and the atria elastances), where
// the valves are diodes: the same phase sequence, no step with the mitral
// and the aortic valve open together, the blood in the loop constant to
// 1e-8 (relative), the energy balance, and both ventricles' summaries.
#include <cmath>
#include <map>
#include <sstream>
#include <vector>

#include "tests.h"

namespace
{
  // One beat of 0.8 s in adaptive steps (from 2 ms, the valve events
  // located) on the 20-cell human-sized ellipsoid.
  const char *SCENE = R"(
subsection Mesh
  set Type                          = truncated ellipsoid
  set Ellipsoid endocardial radii   = 0.025, 0.090
  set Ellipsoid epicardial radii    = 0.035, 0.097
  set Ellipsoid base z              = 0.010
  set Ellipsoid transmural cells    = 1
  set Ellipsoid surface refinements = 1
end
subsection Materials
  set Passive law       = Holzapfel-Ogden
  set Incompressibility = penalty
  set Bulk modulus      = 1e6
end
subsection Fibres
  set Source                  = ellipsoid helix
  set Helix angle endocardium = -60
  set Helix angle epicardium  = 60
  set Sheet source            = ellipsoid transmural
end
subsection Active law
  set Type = BCS
end
subsection Activation
  set Depolarization time       = 0.1
  set Action potential duration = 0.3
  set Heart period              = 0.8
end
subsection Boundary conditions
  set Robin normal boundary ids = 2
  set Robin normal stiffness    = 1e8
  set Robin normal damping      = 5e3
  set Robin boundary ids        = 0
  set Robin stiffness           = 1e5
  set Robin damping             = 5e3
end
subsection Cavities
  set Boundary ids = lv: 1
  set Base points  = lv: 0, 0, 0.010
end
subsection Circulation
  set Model = windkessel
  subsection windkessel
    set Atrial pressure = 1000 * min(t / 0.05, 1)
  end
end
subsection Nonlinear solver
  set Predictor = extrapolation
end
subsection Time
  set End time       = 0.8
  set Time step      = 0.002
  set Step control   = adaptive
  set Error tolerance = 1e-2
end
subsection Output
  set Directory    = run
  set Write VTU    = false
  set Print timing = false
end
)";

  const char *phase_names[] = {"filling",
                               "isovolumic contraction",
                               "ejection",
                               "isovolumic relaxation"};

  // The closed loop instead of the Windkessel, its chambers timed to the
  // ventricle's activation at 0.1 s.
  const char *CLOSED_LOOP = R"(
subsection Circulation
  set Model = closed loop
  subsection closed loop
    subsection Left atrium
      set Contraction start = 0.7
    end
    subsection Right atrium
      set Contraction start = 0.66
    end
    subsection Right ventricle
      set Contraction start = 0.1
    end
  end
end
)";

  void
  check_beat(const std::string &scene, const bool closed_loop)
  {
    write_file("scene.prm", scene);
    std::string screen;
    const int   status = run_sarcomere("scene.prm", screen);
    deallog << "exit status " << status << std::endl;
    if (status != 0)
      {
        deallog << screen << std::endl;
        return;
      }

    auto        columns = read_statistics("run/statistics.csv");
    const auto &phase   = columns[closed_loop ? "lv_phase" : "phase"];
    const auto &volume  = columns["lv_volume"];
    const auto &time    = columns["time"];
    // The step numbers, from 0 (the initial state).
    std::vector<unsigned int> step;
    for (const double s : columns["step"])
      step.push_back(static_cast<unsigned int>(s));
    deallog << "steps " << step.back() << std::endl;

    // Runs of equal phase, and the volume error while an isovolumic phase
    // holds the volume of the step before it began.
    double max_volume_error = 0;
    for (std::size_t i = 0; i < phase.size();)
      {
        std::size_t j = i;
        while (j + 1 < phase.size() && phase[j + 1] == phase[i])
          ++j;
        deallog << phase_names[static_cast<int>(phase[i])] << ": steps "
                << step[i] << " to " << step[j] << ", t = " << time[i] << " to "
                << time[j] << std::endl;
        if ((phase[i] == 1 || phase[i] == 3) && i > 0)
          for (std::size_t k = i; k <= j; ++k)
            max_volume_error =
              std::max(max_volume_error,
                       std::abs(volume[k] - volume[i - 1]) / volume[i - 1]);
        i = j + 1;
      }
    if (closed_loop)
      {
        // The diodes leak dt |p_ao - p| / R_max a step.
        const auto &blood  = columns["blood_volume"];
        const auto &mitral = columns["mitral_valve_flow"];
        const auto &aortic = columns["aortic_valve_flow"];
        double      change = 0;
        bool        both   = false;
        for (std::size_t k = 0; k < blood.size(); ++k)
          {
            change = std::max(change, std::abs(blood[k] - blood[0]) / blood[0]);
            both   = both || (mitral[k] > 0 && aortic[k] > 0);
          }
        deallog << "isovolumic phases: max |V - V_held| / V_held "
                << (max_volume_error < 1e-6 ? "< 1e-6: yes" : "TOO LARGE")
                << "; mitral and aortic valve open together: "
                << (both ? "YES" : "never") << std::endl;
        deallog << "blood volume " << blood[0] * 1e6
                << " mL, constant to 1e-8: " << (change < 1e-8 ? "yes" : "NO")
                << std::endl;
      }
    else
      deallog << "isovolumic phases: max |V - V_held| / V_held "
              << (max_volume_error < 1e-10 ? "< 1e-10: yes" : "TOO LARGE")
              << std::endl;

    // The energy balance over the run.
    const double W_active   = columns["active_work"].back();
    const double W_pressure = columns["pressure_work"].back();
    const double D          = columns["dashpot_dissipation"].back();
    const double E          = columns["stored_energy"].back();
    const double residual   = W_active - W_pressure - D - E;
    deallog << "stroke work " << W_pressure
            << " J (> 0: " << (W_pressure > 0 ? "yes" : "NO")
            << "), active work " << W_active << " J, dashpot dissipation " << D
            << " J, stored energy " << E << " J" << std::endl;
    deallog << "balance residual / active work "
            << (std::abs(residual) < 2e-3 * W_active ? "< 2e-3: yes" : "NO")
            << std::endl;

    // The run's beat summary, also in the results folder.
    const std::string file = read_file("run/summary.txt");
    deallog << "run/summary.txt holds the printed summary: "
            << (!file.empty() && screen.find(file) != std::string::npos ?
                  "yes" :
                  "NO")
            << std::endl;
    std::istringstream lines(screen);
    bool               summary = false;
    for (std::string line; std::getline(lines, line);)
      {
        if (line.find("  beat ") == 0 ||
            line.find(" ventricle:") != std::string::npos)
          summary = true;
        else if (summary && line.find("  cavity volume") == 0)
          break;
        if (summary)
          deallog << line << std::endl;
      }
  }
} // namespace

int
main()
{
  LogInitializer log(4, false);
  check_beat(SCENE, false);
  deallog << "closed loop:" << std::endl;
  std::string       scene = SCENE;
  const std::size_t begin = scene.find("subsection Circulation");
  const std::size_t end   = scene.find("subsection Nonlinear solver");
  scene.replace(begin, end - begin, std::string(CLOSED_LOOP).substr(1));
  check_beat(scene, true);
}
