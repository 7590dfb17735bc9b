// An error under refinement modelled as E(h) = E_inf + C h^p and fitted through its three finest
// resolutions by Richardson extrapolation, with Roache's grid convergence index as the uncertainty
// of E_inf (Celik et al. 2008, "Procedure for estimation and reporting of uncertainty due to
// discretization in CFD applications", J. Fluids Eng. 130, 078001, Eqs. 1-5 and 9).
#pragma once
#include <limits>
#include <vector>

#include "validation/refinement.h"

namespace gsph::validation {

struct ErrorModel {
  double order = std::numeric_limits<double>::quiet_NaN();         // the observed p
  double extrapolated = std::numeric_limits<double>::quiet_NaN();  // E_inf from the finest pair
  // Roache's GCI of the finest point, 1.25 |E1 - E2| / (r21^p - 1), in the units of E: the band
  // about E1 in which the converged value lies (safety factor 1.25 for three resolutions).
  double uncertainty = std::numeric_limits<double>::quiet_NaN();
  bool oscillatory = false;  // (E3 - E2) / (E2 - E1) < 0
  bool determined = false;   // monotone, and the iteration for p converged to p > 0
};

// Uses the three smallest resolutions of `points` (at least three, distinct).
ErrorModel fit_error_model(const std::vector<RefinementPoint>& points);

}  // namespace gsph::validation
