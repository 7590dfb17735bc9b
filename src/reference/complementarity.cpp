#include "reference/complementarity.h"

#include <algorithm>
#include <cmath>

namespace gsph::reference {

double average_compression_percent(const Vector& error, double rest_density_kg_m3) {
  double sum = 0;  // index order: deterministic
  for (Eigen::Index i = 0; i < error.size(); ++i) sum += std::max(error[i], 0.0) / rest_density_kg_m3;
  return error.size() > 0 ? 100.0 * sum / static_cast<double>(error.size()) : 0.0;
}

double complementarity_residual(const Vector& q, const Vector& error) {
  double worst = 0;
  for (Eigen::Index i = 0; i < q.size(); ++i)
    worst = std::max(worst, q[i] > 0 ? std::abs(error[i]) : std::max(error[i], 0.0));
  return worst;
}

ComplementaritySolution solve_complementarity(const DensitySystem& system, const Vector& initial_error,
                                              double dt_s, double rest_density_kg_m3,
                                              std::vector<char> start,
                                              const ComplementaritySettings& settings,
                                              const std::vector<char>* eligible) {
  const std::size_t n = static_cast<std::size_t>(initial_error.size());
  ComplementaritySolution out;
  const Vector b = -initial_error / (dt_s * dt_s);
  std::vector<char>& active = start;
  std::vector<char> may_enter(n);
  for (std::size_t i = 0; i < n; ++i) {
    may_enter[i] = system.diagonal[i] < 0 && (eligible == nullptr || (*eligible)[i]);
    active[i] = active[i] && may_enter[i];
  }
  out.q = Vector::Zero(static_cast<Eigen::Index>(n));
  out.error = initial_error;
  while (out.iterations < settings.max_iterations) {
    const DirectSolveResult solved = solve_on_active_set(system, b, active, default_factorization(system));
    ++out.iterations;
    out.timings.assembly_s += solved.timings.assembly_s;
    out.timings.factorization_s += solved.timings.factorization_s;
    out.timings.solve_s += solved.timings.solve_s;
    out.relative_residual = solved.relative_residual;
    if (!solved.factorization_ok) break;
    out.q = solved.q;
    out.error = initial_error + (dt_s * dt_s) * (system.A * out.q);
    out.history_percent.push_back(average_compression_percent(out.error, rest_density_kg_m3));
    bool changed = false;
    for (std::size_t i = 0; i < n; ++i) {
      const bool keep = active[i] ? out.q[i] > 0
                                  : may_enter[i] && out.error[i] > settings.activation_error_kg_m3;
      changed = changed || keep != static_cast<bool>(active[i]);
      active[i] = keep;
    }
    if (!changed) {
      out.stable = true;
      break;
    }
  }
  for (std::size_t i = 0; i < n; ++i) out.q[i] = std::max(out.q[i], 0.0);  // only if the loop gave up
  out.error = initial_error + (dt_s * dt_s) * (system.A * out.q);
  for (std::size_t i = 0; i < n; ++i) out.active_particles += out.q[i] > 0;
  Vector judged = out.error;  // particles that may not enter carry no constraint
  for (std::size_t i = 0; i < n; ++i)
    if (!may_enter[i]) judged[i] = std::min(judged[i], 0.0);
  out.complementarity_residual_kg_m3 = complementarity_residual(out.q, judged);
  return out;
}

}  // namespace gsph::reference
