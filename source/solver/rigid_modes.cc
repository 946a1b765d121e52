#include <deal.II/base/mpi.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/lac/lapack_full_matrix.h>

#include <sarcomere/solver/rigid_modes.h>
#include <sarcomere/utilities/input.h>

#include <cmath>
#include <limits>
#include <map>
#include <numeric>

namespace sarcomere
{
  namespace
  {
    // The connected parts of the mesh (cells that share a vertex): the part
    // of each vertex.
    std::vector<unsigned int>
    vertex_parts(const Triangulation<3> &triangulation, unsigned int &n_parts)
    {
      std::vector<unsigned int> parent(triangulation.n_vertices());
      std::iota(parent.begin(), parent.end(), 0u);
      const auto root = [&](unsigned int v) {
        while (parent[v] != v)
          v = parent[v] = parent[parent[v]];
        return v;
      };
      for (const auto &cell : triangulation.active_cell_iterators())
        for (const unsigned int v : cell->vertex_indices())
          parent[root(cell->vertex_index(v))] = root(cell->vertex_index(0));
      std::map<unsigned int, unsigned int> number;
      std::vector<unsigned int>            part(parent.size(), 0);
      for (unsigned int v = 0; v < parent.size(); ++v)
        if (triangulation.vertex_used(v))
          part[v] = number.emplace(root(v), number.size()).first->second;
      n_parts = number.size();
      return part;
    }
  } // namespace

  void
  check_rigid_body_modes(const Discretisation &d,
                         const MatrixType     &K,
                         const double          stiffness)
  {
    const MPI_Comm            comm    = d.mpi_communicator;
    unsigned int              n_parts = 0;
    const auto                part    = vertex_parts(d.triangulation, n_parts);
    std::vector<unsigned int> cells_per_part(n_parts, 0);
    for (const auto &cell : d.triangulation.active_cell_iterators())
      ++cells_per_part[part[cell->vertex_index(0)]];

    // The part, component and support point of each owned displacement
    // DoF that no Dirichlet condition fixes.
    std::map<types::global_dof_index, Point<3>> points;
    DoFTools::map_dofs_to_support_points(*d.mapping, d.dof_handler, points);
    struct Free
    {
      types::global_dof_index index;
      unsigned int            part, component;
      Point<3>                x;
    };
    std::vector<Free>                    free;
    std::vector<types::global_dof_index> dofs(d.fe->n_dofs_per_cell());
    std::vector<bool>                    seen(d.owned_dofs.n_elements());
    for (const auto &cell : d.owned_cells())
      {
        cell->get_dof_indices(dofs);
        for (unsigned int i = 0; i < dofs.size(); ++i)
          {
            const unsigned int c = d.fe->system_to_component_index(i).first;
            if (!is_displacement(c) || !d.owned_dofs.is_element(dofs[i]) ||
                d.zero_constraints.is_constrained(dofs[i]))
              continue;
            const auto k = d.owned_dofs.index_within_set(dofs[i]);
            if (seen[k])
              continue;
            seen[k] = true;
            free.push_back(
              {dofs[i], part[cell->vertex_index(0)], c, points.at(dofs[i])});
          }
      }

    for (unsigned int m = 0; m < n_parts; ++m)
      {
        // The part's centre and size, for rotations of order one.
        Tensor<1, 3> sum;
        double       n = 0;
        for (const Free &f : free)
          if (f.part == m)
            sum += f.x, n += 1;
        for (unsigned int c = 0; c < 3; ++c)
          sum[c] = Utilities::MPI::sum(sum[c], comm);
        n = Utilities::MPI::sum(n, comm);
        if (n == 0)
          continue; // every DoF of the part is fixed
        const Point<3> centre(sum / n);
        double         size = 0;
        for (const Free &f : free)
          if (f.part == m)
            size = std::max(size, f.x.distance(centre));
        size = std::max(Utilities::MPI::max(size, comm),
                        std::numeric_limits<double>::min());

        // The six modes on the free DoFs, orthonormalised (modified
        // Gram-Schmidt; a mode the Dirichlet DoFs take whole drops out).
        std::vector<VectorType> q;
        for (unsigned int k = 0; k < 6; ++k)
          {
            VectorType r;
            d.reinit_owned(r);
            Tensor<1, 3> axis;
            axis[k % 3] = 1;
            for (const Free &f : free)
              if (f.part == m)
                r(f.index) =
                  k < 3 ?
                    axis[f.component] :
                    cross_product_3d(axis, f.x - centre)[f.component] / size;
            const double norm = r.l2_norm();
            for (const VectorType &e : q)
              r.add(-(r * e), e);
            if (r.l2_norm() > 1e-8 * norm && norm > 0)
              {
                r /= r.l2_norm();
                q.push_back(r);
              }
          }
        if (q.empty())
          continue;
        // The combinations c with |K Q c| below the threshold, if any: the
        // smallest eigenvalues of (K Q)^T (K Q). (Not of Q^T K Q: the load
        // stiffness of a follower pressure makes that indefinite.)
        std::vector<VectorType> Kq(q.size());
        for (unsigned int k = 0; k < q.size(); ++k)
          {
            d.reinit_owned(Kq[k]);
            K.vmult(Kq[k], q[k]);
          }
        LAPACKFullMatrix<double> gram(q.size(), q.size());
        for (unsigned int k = 0; k < q.size(); ++k)
          for (unsigned int l = 0; l <= k; ++l)
            gram(k, l) = gram(l, k) = Kq[k] * Kq[l];
        Vector<double>     eigenvalues;
        FullMatrix<double> eigenvectors;
        gram.compute_eigenvalues_symmetric(-std::numeric_limits<double>::max(),
                                           std::pow(1e-8 * stiffness, 2),
                                           0.,
                                           eigenvalues,
                                           eigenvectors);
        const std::string what =
          n_parts == 1 ?
            "The body" :
            "A part of the mesh (" + std::to_string(cells_per_part[m]) +
              " of its " + std::to_string(d.triangulation.n_active_cells()) +
              " cells, around x = " + format_number(centre[0], 4) + ", " +
              format_number(centre[1], 4) + ", " + format_number(centre[2], 4) +
              ")";
        AssertThrow(eigenvalues.size() == 0,
                    ExcMessage(
                      what +
                      " can move as a rigid body: a translation or rotation "
                      "of it meets no Dirichlet "
                      "condition and no spring, so a quasi-static step "
                      "cannot be solved. Hold it with Boundary "
                      "conditions/Dirichlet (all of x, y and z on a face, or "
                      "enough faces), with springs (Boundary conditions/"
                      "Robin boundary ids, Robin normal boundary ids), or "
                      "give it a Materials/Density (dynamics)."));
      }
  }
} // namespace sarcomere
