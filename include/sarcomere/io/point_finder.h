// Points binned in cubes of side 4 * tolerance: the points within the
// tolerance of a query lie in the 27 bins around it. For matching a file's
// points to a mesh and for finding coincident points of a file.
#ifndef sarcomere_io_point_finder_h
#define sarcomere_io_point_finder_h

#include <deal.II/base/numbers.h>
#include <deal.II/base/point.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <vector>

namespace sarcomere
{
  using namespace dealii;

  class PointFinder
  {
  public:
    PointFinder(const std::vector<Point<3>> &points, const double tolerance)
      : points(points)
      , tolerance(tolerance)
      , bin(4 * tolerance)
    {
      for (unsigned int i = 0; i < points.size(); ++i)
        bins[key(points[i])].push_back(i);
    }

    // The indices of all points within the tolerance of `p`, in order.
    std::vector<unsigned int>
    find_all(const Point<3> &p) const
    {
      std::vector<unsigned int> found;
      const auto                k = key(p);
      for (int i = -1; i <= 1; ++i)
        for (int j = -1; j <= 1; ++j)
          for (int l = -1; l <= 1; ++l)
            {
              const auto b = bins.find({{k[0] + i, k[1] + j, k[2] + l}});
              if (b != bins.end())
                for (const unsigned int n : b->second)
                  if (points[n].distance(p) <= tolerance)
                    found.push_back(n);
            }
      std::sort(found.begin(), found.end());
      return found;
    }

    // The index of the point nearest to `p` within the tolerance, or
    // numbers::invalid_unsigned_int.
    unsigned int
    find(const Point<3> &p) const
    {
      unsigned int best = numbers::invalid_unsigned_int;
      for (const unsigned int n : find_all(p))
        if (best == numbers::invalid_unsigned_int ||
            points[n].distance(p) < points[best].distance(p))
          best = n;
      return best;
    }

  private:
    std::array<long long, 3>
    key(const Point<3> &p) const
    {
      std::array<long long, 3> k;
      for (unsigned int d = 0; d < 3; ++d)
        k[d] = static_cast<long long>(std::floor(p[d] / bin));
      return k;
    }

    const std::vector<Point<3>>                                  &points;
    const double                                                  tolerance;
    const double                                                  bin;
    std::map<std::array<long long, 3>, std::vector<unsigned int>> bins;
  };
} // namespace sarcomere

#endif
