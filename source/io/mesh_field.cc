#include <deal.II/base/exceptions.h>

#include <sarcomere/io/mesh_field.h>
#include <sarcomere/io/point_finder.h>
#include <sarcomere/utilities/input.h>

#include <array>
#include <cmath>
#include <iomanip>
#include <limits>
#include <map>
#include <sstream>

namespace sarcomere
{
  MeshField
  read_mesh_field(const std::string      &file,
                  const std::string      &file_entry,
                  const std::string      &array_name,
                  const std::string      &array_entry,
                  const unsigned int      n_components,
                  const Triangulation<3> &triangulation,
                  const bool              cell_data_allowed)
  {
    const FieldFile   field = read_field_file(file, file_entry);
    const std::string named = "The array '" + array_name + "' (" + array_entry +
                              ") of " + file + " (" + file_entry + ")";
    const FieldArray *array    = field.point_array(array_name);
    const bool        per_cell = array == nullptr;
    if (per_cell)
      array = field.cell_array(array_name);
    AssertThrow(array != nullptr,
                ExcMessage(file + " (" + file_entry + ") has no array '" +
                           array_name + "' (" + array_entry +
                           "); its arrays are " + field.array_names() + "."));
    AssertThrow(!per_cell || cell_data_allowed,
                ExcMessage(named +
                           " is cell data; it must be point data (values at "
                           "the mesh vertices)."));
    AssertThrow(array->n_components == n_components,
                ExcMessage(named + " has " +
                           std::to_string(array->n_components) +
                           " component(s), but " +
                           std::to_string(n_components) + " are needed."));
    for (std::size_t i = 0; i < array->values.size(); ++i)
      AssertThrow(std::isfinite(array->values[i]),
                  ExcMessage(
                    named + " is not finite (" +
                    (std::isnan(array->values[i]) ? "NaN" : "infinite") +
                    ") at " + (per_cell ? "cell " : "point ") +
                    std::to_string(i / n_components) +
                    " (counted from 0 in the file)" +
                    (n_components > 1 ?
                       ", component " + std::to_string(i % n_components + 1) :
                       std::string()) +
                    "."));

    double smallest = std::numeric_limits<double>::max();
    for (const auto &cell : triangulation.active_cell_iterators())
      smallest = std::min(smallest, cell->minimum_vertex_distance());
    const double tolerance = 1e-3 * smallest;

    MeshField result;
    result.per_cell = per_cell;
    const auto copy = [&](const unsigned int from, const unsigned int to) {
      for (unsigned int c = 0; c < n_components; ++c)
        result.values[n_components * to + c] =
          array->values[n_components * from + c];
    };
    if (!per_cell)
      {
        const PointFinder finder(field.points, tolerance);
        const auto       &vertices = triangulation.get_vertices();
        const auto       &used     = triangulation.get_used_vertices();
        result.values.assign(n_components * vertices.size(), 0.);
        for (unsigned int v = 0; v < vertices.size(); ++v)
          if (used[v])
            {
              const unsigned int p = finder.find(vertices[v]);
              // Coincident points of the file must agree: which one would
              // be meant is unknown.
              if (p != numbers::invalid_unsigned_int)
                for (const unsigned int q : finder.find_all(vertices[v]))
                  for (unsigned int c = 0; c < n_components; ++c)
                    AssertThrow(array->values[n_components * q + c] ==
                                  array->values[n_components * p + c],
                                ExcMessage(
                                  named + " has different values at points " +
                                  std::to_string(std::min(p, q)) + " and " +
                                  std::to_string(std::max(p, q)) +
                                  " (counted from 0 in the file), which "
                                  "coincide at vertex " +
                                  std::to_string(v) + " " +
                                  format_point(vertices[v]) +
                                  " of the mesh: one point, one value."));
              AssertThrow(
                p != numbers::invalid_unsigned_int,
                ExcMessage(file + " (" + file_entry +
                           ") has no point at "
                           "vertex " +
                           std::to_string(v) + " " + format_point(vertices[v]) +
                           " of the mesh (within " +
                           [&] {
                             std::ostringstream t;
                             t << std::setprecision(3) << tolerance;
                             return t.str();
                           }() +
                           "), so its point data '" + array_name +
                           "' cannot be matched to the mesh vertices. The "
                           "file must hold the mesh as used, after "
                           "Mesh/Global refinements."));
              copy(p, v);
            }
        return result;
      }

    // The centroids of the file's volume cells.
    std::vector<Point<3>>     centroids;
    std::vector<unsigned int> index; // of each centroid's cell in the file
    for (unsigned int c = 0; c < field.cells.size(); ++c)
      if (const unsigned int corners = volume_cell_corners(field.cell_types[c]))
        {
          Point<3> x;
          for (unsigned int v = 0; v < corners; ++v)
            x += field.points[field.cells[c][v]] / corners;
          centroids.push_back(x);
          index.push_back(c);
        }
    const PointFinder finder(centroids, tolerance);
    result.values.assign(n_components * triangulation.n_active_cells(), 0.);
    for (const auto &cell : triangulation.active_cell_iterators())
      {
        unsigned int                    found  = finder.find(cell->center());
        Triangulation<3>::cell_iterator coarse = cell;
        while (found == numbers::invalid_unsigned_int && coarse->level() > 0)
          {
            coarse = coarse->parent();
            found  = finder.find(coarse->center());
          }
        AssertThrow(found != numbers::invalid_unsigned_int,
                    ExcMessage(file + " (" + file_entry +
                               ") has no volume cell whose centroid is that "
                               "of active cell " +
                               std::to_string(cell->active_cell_index()) + " " +
                               format_point(cell->center()) +
                               " of the mesh (or of its coarse cell), so "
                               "its cell data '" +
                               array_name +
                               "' cannot be matched to the mesh "
                               "cells."));
        copy(index[found], cell->active_cell_index());
      }
    return result;
  }
} // namespace sarcomere
