#pragma once
// Earth orientation parameters of the network POD (paper Table 5 "EOPs"): corrections to the
// a priori pole (x_p, y_p), its rates and the length of day, estimated as one family of the
// normal equations (architecture G4) and applied to the products.
//
// Linearisation (IERS Conventions 2010 eq. 5.1, [GCRS] = Q R W [ITRS], W = R3(-s') R2(x_p)
// R1(y_p), R = R3(-ERA)): to first order a change of x_p, y_p or ERA moves a terrestrial
// position r = (x, y, z) in the terrestrial intermediate frame by
//     dx_p (-z, 0, x) + dy_p (0, z, -y) + dERA (-y, x, 0),
// so the station's observations see it as that ITRS displacement (its partial is the
// coordinate partial times this vector), and the satellites' ITRS positions of the products,
// from the GCRS orbits, move by the opposite. dERA = 1.00273781191135448 * 2 pi / 86400 dUT1
// (IERS 2010 eq. 5.15).
//
// Estimable from a network with orbits (x0 free in the GCRS): the pole offsets and rates (a
// rotation fixed in the Earth turns daily in the GCRS, which no orbit follows) and LOD (the
// rate of UT1); UT1 - UTC itself and the nutation offsets are rotations about fixed GCRS axes,
// taken up by the orbits' initial states, and stay at their a priori values.
// Units of the parameters: mas, mas/day, ms/day (well scaled against metres).
#include <Eigen/Core>

#include <optional>
#include <vector>

#include "force/environment.hpp"
#include "io/igs_erp_writer.hpp"
#include "time/epoch.hpp"

namespace michi::pod {

struct EopCorrection {
  time::Epoch reference;            // epoch of the offsets (the middle of the day)
  bool estimated = false;
  double xp_mas = 0.0, yp_mas = 0.0;                      // corrections at the reference
  double xpRate_masPerDay = 0.0, ypRate_masPerDay = 0.0;
  double lod_msPerDay = 0.0;                              // LOD correction (ms per day)
  double xpSigma_mas = 0.0, ypSigma_mas = 0.0, xpRateSigma_masPerDay = 0.0,
         ypRateSigma_masPerDay = 0.0, lodSigma_msPerDay = 0.0;
  // The corrections at t: pole (rad) and ERA (rad; from dUT1 = -LOD (t - reference)).
  void anglesAt(const time::Epoch& t, double& dxp, double& dyp, double& dera) const;
  // The apparent ITRS displacement of a terrestrial position r at t (see above).
  Eigen::Vector3d terrestrialShift(const Eigen::Vector3d& r, const time::Epoch& t) const;
  // The same for the five parameters' unit corrections: columns d/dx_p, d/dy_p (per mas),
  // d/dx_p rate, d/dy_p rate (per mas/day), d/dLOD (per ms/day).
  Eigen::Matrix<double, 3, 5> shiftPartials(const Eigen::Vector3d& r, const time::Epoch& t) const;
  // The pole corrections at t (mas): offset + rate (t - reference).
  double xpAt_mas(const time::Epoch& t) const { return xp_mas + xpRate_masPerDay * ((t - reference) / 86400.0); }
  double ypAt_mas(const time::Epoch& t) const { return yp_mas + ypRate_masPerDay * ((t - reference) / 86400.0); }
  // UT1 - UTC correction at t (s): -LOD (t - reference).
  double dut1_s(const time::Epoch& t) const;
  // An ITRS position of the a priori EOP (a satellite's, from its GCRS orbit) in the ITRS of
  // the corrected EOP: r minus the terrestrial shift.
  Eigen::Vector3d correctItrs(const Eigen::Vector3d& r, const time::Epoch& t) const {
    return r - terrestrialShift(r, t);
  }
};

// Continuity of the pole with the previous day's solution (pod.eop_continuity_sigma_mas): at
// `at` (the day's 00:00, where the two days' arcs meet) the pole correction of this day, offset
// + rate, is held to the previous day's (its offset + rate carried to `at`) with sigma_mas per
// component, as a multi-day solution gives one continuous piecewise-linear pole (CODE's 3-day
// combinations). Both days must use the same a priori EOP series (the corrections are
// compared). UT1 is not estimated (pod/network_eop.hpp above), so LOD is left free.
struct EopJoin {
  time::Epoch at;
  double xp_mas = 0.0, yp_mas = 0.0;  // the previous day's pole correction at `at`
  double sigma_mas = 0.0;
  // The previous day's solution carried to at.
  static EopJoin of(const EopCorrection& previous, const time::Epoch& at, double sigma_mas);
};

// The IGS ERP product (version 2, IGS layout): one record at the reference epoch, the a
// priori EOP of env plus the corrections (UT1 - UTC: the a priori, not estimable; its sigma 0),
// pole rates from the a priori series (+ the corrections), and the station and satellite counts.
io::IgsErpFile erpProduct(const EopCorrection& eop, const force::EnvironmentProvider& env,
                          int stations, int satellites, const std::string& centre);

}  // namespace michi::pod
