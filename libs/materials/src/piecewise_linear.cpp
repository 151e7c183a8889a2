// Piecewise-linear property tables in temperature (see piecewise_linear.hpp).
#include "tbc/materials/piecewise_linear.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace tbc {

PiecewiseLinear::PiecewiseLinear(double constant) : values_{constant} {}

PiecewiseLinear::PiecewiseLinear(std::vector<double> temperatures, std::vector<double> values)
    : temperatures_(std::move(temperatures)), values_(std::move(values)) {
  if (temperatures_.empty() || temperatures_.size() != values_.size())
    throw std::invalid_argument("PiecewiseLinear: need as many values as temperatures, at least one");
  for (std::size_t i = 1; i < temperatures_.size(); ++i)
    if (!(temperatures_[i] > temperatures_[i - 1]))
      throw std::invalid_argument("PiecewiseLinear: temperatures must be strictly increasing");
}

// ---
double PiecewiseLinear::operator()(double T) const {
  if (values_.empty()) throw std::logic_error("PiecewiseLinear: evaluated without data");
  if (temperatures_.empty() || T <= temperatures_.front()) return values_.front();
  if (T >= temperatures_.back()) return values_.back();
  // First point strictly above T; T lies in [t[i-1], t[i]).
  const auto it = std::upper_bound(temperatures_.begin(), temperatures_.end(), T);
  const std::size_t i = std::size_t(it - temperatures_.begin());
  const double t0 = temperatures_[i - 1], t1 = temperatures_[i];
  const double w = (T - t0) / (t1 - t0);
  return values_[i - 1] + w * (values_[i] - values_[i - 1]);
}

// ---
bool PiecewiseLinear::out_of_range(double T) const {
  if (temperatures_.empty()) return false;
  return T < temperatures_.front() || T > temperatures_.back();
}

}  // namespace tbc
