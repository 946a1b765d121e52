#include <deal.II/base/exceptions.h>

#include <deal.II/base/utilities.h>

#include <sarcomere/output/output_parameters.h>

#include <algorithm>
#include <cmath>

namespace sarcomere
{
  void
  OutputParameters::declare_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Output");
    {
      prm.declare_entry("Directory",
                        "output",
                        Patterns::Anything(),
                        "Folder for the VTU/PVD files, statistics.csv and "
                        "the checkpoints, relative to the working directory. "
                        "Once a scene has been read and set up without error, "
                        "the run removes the files an earlier run left there "
                        "(solution-*.vtu, solution.pvd, statistics.csv, "
                        "statistics_columns.csv, "
                        "checkpoint-*.bin), so that the folder always holds "
                        "the results of one run; a run that stops at its "
                        "input leaves them as they were. Two runs cannot "
                        "write into the same folder at once.");
      prm.declare_entry("Write VTU",
                        "true",
                        Patterns::Bool(),
                        "Write one VTU file per output step and a PVD time "
                        "series.");
      prm.declare_entry("Deformed configuration",
                        "false",
                        Patterns::Bool(),
                        "Write the VTU files on the deformed configuration "
                        "(every written point moved by the displacement u). "
                        "With false they hold the reference configuration, "
                        "and ParaView shows the deformed shape with the "
                        "filter Warp By Vector on the array displacement.");
      prm.declare_entry("Units",
                        "unspecified",
                        Patterns::Selection("unspecified|SI|mm-kPa-s"),
                        "The unit system the scene's numbers are in: SI (m, "
                        "Pa, s) or mm-kPa-s (mm, kPa, s). Used only to label "
                        "the units in statistics_columns.csv; the solver "
                        "itself is unit-free. unspecified labels them as "
                        "'length unit', 'stress unit', ...");
      prm.declare_entry("Interval",
                        "1",
                        Patterns::Integer(1),
                        "Write a VTU file every this many steps (the last "
                        "step is always written) [-].");
      prm.declare_entry("Checkpoint interval",
                        "0",
                        Patterns::Integer(0),
                        "Write a checkpoint every this many steps (0: "
                        "never): the solution, the state of every quadrature "
                        "point, the time and the step control, from which "
                        "`sarcomere SCENE --resume` continues the run. The "
                        "last two checkpoints are kept [-].");
      prm.declare_entry("Print timing",
                        "true",
                        Patterns::Bool(),
                        "Print wall times in the summary (off in tests, "
                        "whose output must not depend on the machine).");
    }
    prm.leave_subsection();
    prm.enter_subsection("Postprocessing");
    {
      prm.declare_entry("Points",
                        "",
                        Patterns::List(Patterns::Anything(), 0, 100, ";"),
                        "Labelled reference points whose deformed position "
                        "becomes the statistics.csv columns label:x, label:y, "
                        "label:z, e.g. 'tip: 10, 0.5, 1' [length unit].");
      prm.declare_entry("Point quantity",
                        "position",
                        Patterns::Selection("position|displacement"),
                        "What the columns of Points hold: position, the "
                        "deformed position x = X + u (columns label:x, "
                        "label:y, label:z); displacement, u (columns "
                        "label:ux, label:uy, label:uz, as the 2025 "
                        "elastodynamics benchmark reports them).");
    }
    prm.leave_subsection();
  }

  void
  OutputParameters::parse_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Output");
    directory           = prm.get("Directory");
    write_vtu           = prm.get_bool("Write VTU");
    deformed            = prm.get_bool("Deformed configuration");
    units               = prm.get("Units");
    interval            = prm.get_integer("Interval");
    print_timing        = prm.get_bool("Print timing");
    checkpoint_interval = prm.get_integer("Checkpoint interval");
    prm.leave_subsection();
    AssertThrow(!directory.empty(),
                ExcMessage("Output/Directory must not be empty."));

    prm.enter_subsection("Postprocessing");
    point_displacement = prm.get("Point quantity") == "displacement";
    points.clear();
    for (const std::string &item :
         Utilities::split_string_list(prm.get("Points"), ';'))
      {
        const auto parts = Utilities::split_string_list(item, ':');
        bool       ok    = parts.size() == 2 && !parts[0].empty();
        Point<3>   x;
        if (ok)
          {
            const auto c = Utilities::split_string_list(parts[1], ',');
            ok           = c.size() == 3;
            try
              {
                for (unsigned int d = 0; ok && d < 3; ++d)
                  x[d] = Utilities::string_to_double(c[d]);
              }
            catch (...)
              {
                ok = false;
              }
          }
        AssertThrow(ok,
                    ExcMessage("Postprocessing/Points: '" + item +
                               "' is not of the form 'label: x, y, z'."));
        // The label names CSV columns: no separator, quote or line break.
        AssertThrow(std::none_of(parts[0].begin(),
                                 parts[0].end(),
                                 [](const unsigned char c) {
                                   return c == ',' || c == '"' || c < 0x20 ||
                                          c == 0x7f;
                                 }),
                    ExcMessage("Postprocessing/Points: the label '" + parts[0] +
                               "' holds a comma, a quote or a control "
                               "character (a line break, a tab); it names "
                               "statistics.csv columns, which these would "
                               "break."));
        for (unsigned int d = 0; d < 3; ++d)
          AssertThrow(std::isfinite(x[d]),
                      ExcMessage("Postprocessing/Points: the point '" +
                                 parts[0] +
                                 "' has a coordinate that is not "
                                 "a finite number: '" +
                                 item + "'."));
        for (const auto &[label, point] : points)
          AssertThrow(label != parts[0],
                      ExcMessage("Postprocessing/Points: the label '" +
                                 parts[0] +
                                 "' is used twice (it names the "
                                 "statistics.csv columns)."));
        points.emplace_back(parts[0], x);
      }
    prm.leave_subsection();
  }
} // namespace sarcomere
