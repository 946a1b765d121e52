// The clinical units the screen and the summaries use, in SI.
#ifndef sarcomere_utilities_units_h
#define sarcomere_utilities_units_h

namespace sarcomere
{
  namespace units
  {
    constexpr double mmHg = 133.322387415; // Pa
    constexpr double mL   = 1e-6;          // m^3
  }                                        // namespace units
} // namespace sarcomere

#endif
