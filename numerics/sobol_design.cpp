#include "numerics/sobol_design.h"

#include <gsl/gsl_qrng.h>

#include <memory>
#include <stdexcept>

namespace tribo::numerics {

namespace {
struct QrngFree {
    void operator()(gsl_qrng* q) const { gsl_qrng_free(q); }
};
}  // namespace

std::vector<std::vector<double>> sobol_design(int k, int n, int skip) {
    if (k < 1 || k > sobol_max_dimension) throw std::invalid_argument("sobol_design: needs 1 <= k <= 40 dimensions");
    if (n < 0 || skip < 0) throw std::invalid_argument("sobol_design: needs n >= 0 and skip >= 0");
    std::unique_ptr<gsl_qrng, QrngFree> q(gsl_qrng_alloc(gsl_qrng_sobol, static_cast<unsigned>(k)));
    if (!q) throw std::runtime_error("sobol_design: gsl_qrng_alloc failed");
    std::vector<double> u(k);
    for (int s = 0; s < skip; ++s) gsl_qrng_get(q.get(), u.data());
    std::vector<std::vector<double>> points;
    points.reserve(n);
    for (int j = 0; j < n; ++j) {
        gsl_qrng_get(q.get(), u.data());
        points.push_back(u);
    }
    return points;
}

}  // namespace tribo::numerics
