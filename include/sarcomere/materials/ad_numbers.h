// The automatic-differentiation numbers of the quadrature-point kernels:
// Sacado's statically sized forward types along the six independent
// components of the symmetric C (doc/performance.md). They live on the stack:
// no allocation, nothing shared between the assembly threads.
#ifndef sarcomere_materials_ad_numbers_h
#define sarcomere_materials_ad_numbers_h

#include <deal.II/base/template_constraints.h>

#include <Sacado_Fad_SFad.hpp>

// deal.II's Tensor forms the type of a product with ProductType; for a
// Sacado number times a double it must be the Sacado number itself, not one
// of Sacado's expression templates. deal.II declares this for the DFad
// numbers of Differentiation::AD only, so it is declared here for SFad.
namespace dealii
{
  namespace internal
  {
    template <typename T, int N>
    struct ProductTypeImpl<Sacado::Fad::SFad<T, N>, double>
    {
      using type = Sacado::Fad::SFad<T, N>;
    };

    template <typename T, int N>
    struct ProductTypeImpl<double, Sacado::Fad::SFad<T, N>>
    {
      using type = Sacado::Fad::SFad<T, N>;
    };

    template <typename T, int N>
    struct ProductTypeImpl<Sacado::Fad::SFad<T, N>, Sacado::Fad::SFad<T, N>>
    {
      using type = Sacado::Fad::SFad<T, N>;
    };
  } // namespace internal
} // namespace dealii

namespace sarcomere
{
  namespace AD
  {
    constexpr int n_variables = 6; // the components of a symmetric C

    using FirstDerivatives  = Sacado::Fad::SFad<double, n_variables>;
    using SecondDerivatives = Sacado::Fad::SFad<FirstDerivatives, n_variables>;
  } // namespace AD
} // namespace sarcomere

#endif
