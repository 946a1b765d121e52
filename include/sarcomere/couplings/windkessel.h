// The three-element Windkessel behind the aortic valve (doc/heartbeat.md,
// eq. H.4): a characteristic impedance Z_c in series with a compliance C
// parallel to a peripheral resistance R_p, draining to p_ven,
//   C dp_c/dt = Q - (p_c - p_ven) / R_p,   p_ao = p_c + Z_c Q,
// with Q the flow into the aorta.
#ifndef sarcomere_couplings_windkessel_h
#define sarcomere_couplings_windkessel_h

namespace sarcomere
{
  struct WindkesselParameters
  {
    double characteristic_impedance; // Z_c [Pa s/m^3]
    double peripheral_resistance;    // R_p [Pa s/m^3]
    double compliance;               // C [m^3/Pa]
    double venous_pressure;          // p_ven [Pa]
  };

  // One step of length dt with the flow Q constant over the step (the mean
  // flow -(V_{n+1} - V_n)/dt of the ventricle), integrated exactly:
  //   p_c(t_n + dt) = p_ven + Q R_p + (p_c(t_n) - p_ven - Q R_p) e^{-dt/(R_p
  //   C)}
  // = a0 + a1 Q. The scheme is exact for piecewise-constant flow, stable for
  // any dt, and second-order accurate for smooth flow.
  struct WindkesselStep
  {
    double a0; // p_c at the end of the step for Q = 0 [Pa]
    double a1; // dp_c/dQ at the end of the step [Pa s/m^3]

    double
    compliance_pressure(const double Q) const
    {
      return a0 + a1 * Q;
    }
  };

  WindkesselStep
  windkessel_step(const WindkesselParameters &parameters,
                  const double                compliance_pressure,
                  const double                dt);
} // namespace sarcomere

#endif
