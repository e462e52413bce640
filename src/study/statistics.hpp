#pragma once
// Small statistics for study summaries.
#include <vector>

namespace panelsim::study {

struct Interval {
  double low = 0.0, high = 0.0;
};

// Wilson score interval for k successes in n trials (z = 1.96: 95%). n = 0 gives [0, 1].
Interval wilson(int k, int n, double z = 1.959963984540054);

// The q-quantile (0..1) by linear interpolation; NaN for an empty sample.
double quantile(std::vector<double> values, double q);

}  // namespace panelsim::study
