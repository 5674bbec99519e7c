// The one file that includes OpenTURNS (its headers take seconds to compile); the method is
// described in kriging_surface.h.
#include "numerics/surface/kriging_surface.h"

#include "numerics/sobol_design.h"

#include <Eigen/Cholesky>
#include <openturns/OT.hxx>

#include <cmath>
#include <stdexcept>
#include <string>

namespace tribo::numerics {

namespace {

// OpenTURNS warns on every fit that it has reset the length bounds to its defaults (which we
// replace right after) on the shared log; its warnings are hidden while a fit runs and the
// caller's log flags restored after.
class QuietOpenTurnsWarnings {
public:
    QuietOpenTurnsWarnings() : saved_(OT::Log::Flags()) { OT::Log::Show(saved_ & ~OT::Log::WARN); }
    ~QuietOpenTurnsWarnings() { OT::Log::Show(saved_); }
    QuietOpenTurnsWarnings(const QuietOpenTurnsWarnings&) = delete;
    QuietOpenTurnsWarnings& operator=(const QuietOpenTurnsWarnings&) = delete;

private:
    OT::Log::Severity saved_;
};

void check_inputs(const Eigen::MatrixXd& X, const Eigen::VectorXd& y, const Eigen::VectorXd& noise,
                  const KrigingOptions& o) {
    const auto bad = [](const std::string& what) { throw std::invalid_argument("KrigingSurface::fit: " + what); };
    if (X.rows() < 3) bad("at least 3 points are needed, got " + std::to_string(X.rows()));
    if (X.cols() < 1) bad("the points have no coordinate");
    if (y.size() != X.rows()) bad(std::to_string(X.rows()) + " points but " + std::to_string(y.size()) + " values");
    if (noise.size() != 0 && noise.size() != X.rows())
        bad(std::to_string(X.rows()) + " points but " + std::to_string(noise.size()) + " noise variances");
    for (Eigen::Index i = 0; i < X.rows(); ++i) {
        for (Eigen::Index k = 0; k < X.cols(); ++k)
            if (!(X(i, k) >= 0.0 && X(i, k) <= 1.0))
                bad("point " + std::to_string(i) + " coordinate " + std::to_string(k) + " = " +
                    std::to_string(X(i, k)) + " is outside the unit cube [0, 1]");
        if (!std::isfinite(y(i))) bad("value " + std::to_string(i) + " is not finite");
        if (noise.size() != 0 && !(noise(i) >= 0.0 && std::isfinite(noise(i))))
            bad("noise variance " + std::to_string(i) + " = " + std::to_string(noise(i)) + " is not finite and >= 0");
    }
    if (!(o.min_length > 0.0 && o.max_length > o.min_length)) bad("length bounds must satisfy 0 < min < max");
    if (!(o.min_amplitude > 0.0 && o.max_amplitude > o.min_amplitude)) bad("amplitude bounds must satisfy 0 < min < max");
    if (o.fixed) {
        if (static_cast<Eigen::Index>(o.fixed->lengths.size()) != X.cols()) bad("fixed hyperparameters: one length per coordinate");
        for (double l : o.fixed->lengths)
            if (!(l > 0.0)) bad("fixed hyperparameters: lengths must be > 0");
        if (!(o.fixed->amplitude > 0.0)) bad("fixed hyperparameters: the amplitude must be > 0");
    } else if (o.starts < 1 || o.seed < 0) {
        bad("starts must be >= 1 and seed >= 0");
    }
}

OT::CovarianceModel covariance_model(KrigingKernel kernel, const std::vector<double>& lengths, double amplitude) {
    const OT::Point scale(lengths.begin(), lengths.end());
    const OT::Point sigma(1, amplitude);
    if (kernel == KrigingKernel::matern52) return OT::MaternModel(scale, sigma, 2.5);
    return OT::SquaredExponential(scale, sigma);
}

// Starting points of the likelihood search: Sobol' points mapped to log l in the bounds, and
// sigma = 1 (the standardised outcome's standard deviation) when sigma is optimised.
OT::Sample starting_sample(int d, bool with_amplitude, const KrigingOptions& o) {
    const auto points = sobol_design(d, o.starts, o.seed);
    OT::Sample starts(o.starts, d + (with_amplitude ? 1 : 0));
    const double log_lo = std::log(o.min_length), log_hi = std::log(o.max_length);
    for (int s = 0; s < o.starts; ++s) {
        for (int k = 0; k < d; ++k) starts(s, k) = std::exp(log_lo + points[s][k] * (log_hi - log_lo));
        if (with_amplitude) starts(s, d) = 1.0;
    }
    return starts;
}

}  // namespace

struct KrigingSurface::Impl {
    Eigen::MatrixXd X;
    Eigen::VectorXd y, noise;  // noise: the caller's variances (empty: none)
    KrigingOptions options;
    double y_mean = 0.0, y_scale = 1.0;  // the standardisation
    bool constant = false;               // all y equal: no process to fit
    KrigingHyperparameters hyper;        // caller's units
    OT::Sample input;
    OT::KrigingResult result;            // standardised outcome
    // The mean's parts, summed here in a fixed order: OpenTURNS's own getConditionalMean sums
    // over the data in TBB's parallel reduction, whose order (so the last bit) varies run to run.
    OT::CovarianceModel covariance;
    OT::Basis basis;
    std::vector<double> beta, gamma;     // trend and covariance coefficients (standardised)

    Eigen::VectorXd noise_standardised() const {
        return noise.size() ? Eigen::VectorXd(noise / (y_scale * y_scale)) : Eigen::VectorXd::Zero(X.rows());
    }
    Eigen::MatrixXd trend_matrix() const {
        Eigen::MatrixXd F(X.rows(), options.trend == KrigingTrend::linear ? X.cols() + 1 : 1);
        F.col(0).setOnes();
        if (options.trend == KrigingTrend::linear) F.rightCols(X.cols()) = X;
        return F;
    }
};

KrigingSurface::KrigingSurface(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
KrigingSurface::~KrigingSurface() = default;
KrigingSurface::KrigingSurface(KrigingSurface&&) noexcept = default;
KrigingSurface& KrigingSurface::operator=(KrigingSurface&&) noexcept = default;

KrigingSurface KrigingSurface::fit(const Eigen::MatrixXd& X, const Eigen::VectorXd& y,
                                   const Eigen::VectorXd& noise_variance, const KrigingOptions& options) {
    check_inputs(X, y, noise_variance, options);
    auto m = std::make_unique<Impl>();
    m->X = X;
    m->y = y;
    m->noise = noise_variance;
    m->options = options;
    const int n = static_cast<int>(X.rows()), d = static_cast<int>(X.cols());
    m->y_mean = y.mean();
    m->y_scale = std::sqrt((y.array() - m->y_mean).square().sum() / (n - 1));
    if (m->y_scale == 0.0 || y.maxCoeff() == y.minCoeff()) {
        m->constant = true;
        m->y_scale = 1.0;
        m->hyper.lengths.assign(d, options.max_length);
        return KrigingSurface(std::move(m));
    }

    QuietOpenTurnsWarnings quiet;
    m->input = OT::Sample(n, d);
    OT::Sample output(n, 1);
    for (int i = 0; i < n; ++i) {
        for (int k = 0; k < d; ++k) m->input(i, k) = X(i, k);
        output(i, 0) = (y(i) - m->y_mean) / m->y_scale;
    }
    const bool noisy = noise_variance.size() != 0;
    const std::vector<double> start_lengths(d, 0.5);
    const OT::CovarianceModel start =
        options.fixed ? covariance_model(options.kernel, options.fixed->lengths, options.fixed->amplitude / m->y_scale)
                      : covariance_model(options.kernel, start_lengths, 1.0);
    const OT::Basis basis = options.trend == KrigingTrend::linear ? OT::LinearBasisFactory(d).build()
                                                                  : OT::ConstantBasisFactory(d).build();
    OT::KrigingAlgorithm algo(m->input, output, start, basis);
    if (noisy) {
        const Eigen::VectorXd tau2 = m->noise_standardised();
        algo.setNoise(OT::Point(tau2.data(), tau2.data() + n));
        // OpenTURNS 1.20 decides in its constructor (no noise yet) to estimate sigma
        // analytically, which treats the noise as a fraction of sigma^2; setting the flag again
        // makes it decide with the noise known, so sigma is optimised with the lengths.
        algo.setOptimizeParameters(false);
        algo.setOptimizeParameters(true);
    }
    if (options.fixed) {
        algo.setOptimizeParameters(false);
    } else {
        OT::Point lower(d, options.min_length), upper(d, options.max_length);
        if (noisy) {
            lower.add(options.min_amplitude);
            upper.add(options.max_amplitude);
        }
        algo.setOptimizationBounds(OT::Interval(lower, upper));
        OT::TNC tnc;
        tnc.setIgnoreFailure(true);  // a start that fails to converge still reports its best point
        algo.setOptimizationAlgorithm(OT::MultiStart(tnc, starting_sample(d, noisy, options)));
    }
    algo.run();
    m->result = algo.getResult();
    m->covariance = m->result.getCovarianceModel();
    m->basis = m->result.getBasisCollection()[0];
    const OT::Point beta = m->result.getTrendCoefficients()[0];
    m->beta.assign(beta.begin(), beta.end());
    const OT::Sample gamma = m->result.getCovarianceCoefficients();
    for (int i = 0; i < n; ++i) m->gamma.push_back(gamma(i, 0));
    const OT::Point scale = m->covariance.getScale();
    m->hyper.lengths.assign(scale.begin(), scale.end());
    m->hyper.amplitude = m->covariance.getAmplitude()[0] * m->y_scale;
    return KrigingSurface(std::move(m));
}

KrigingPrediction KrigingSurface::predict(const Eigen::VectorXd& x) const {
    const Impl& m = *impl_;
    if (x.size() != m.X.cols())
        throw std::invalid_argument("KrigingSurface::predict: a point of dimension " + std::to_string(x.size()) +
                                    " for a surface of dimension " + std::to_string(m.X.cols()));
    if (m.constant) return {m.y_mean, 0.0};
    const OT::Point p(x.data(), x.data() + x.size());
    // The universal Kriging mean f(x)^T beta + c(x)^T gamma, gamma = K^-1 (y - F beta)
    // (Santner et al. 2003, Eq. 3.2.7).
    double mean = 0.0;
    for (std::size_t j = 0; j < m.beta.size(); ++j) mean += m.beta[j] * m.basis[j](p)[0];
    for (std::size_t i = 0; i < m.gamma.size(); ++i) mean += m.gamma[i] * m.covariance.computeAsScalar(p, m.input[i]);
    // Rounding can leave -1e-16 at a data point of an interpolating surface.
    const double variance = std::max(0.0, m.result.getConditionalMarginalVariance(p, 0));
    return {m.y_mean + m.y_scale * mean, m.y_scale * m.y_scale * variance};
}

KrigingLeaveOneOut KrigingSurface::leave_one_out() const {
    const Impl& m = *impl_;
    const Eigen::Index n = m.X.rows();
    KrigingLeaveOneOut loo;
    loo.mean.resize(n);
    loo.variance.assign(n, 0.0);
    loo.residual.assign(n, 0.0);
    if (m.constant) {
        for (Eigen::Index i = 0; i < n; ++i) loo.mean[i] = m.y(i);
        return loo;
    }
    // Dubrule (1983): Q = K^-1 - K^-1 F (F^T K^-1 F)^-1 F^T K^-1, standardised units.
    const OT::CovarianceMatrix C = m.covariance.discretize(m.input);
    Eigen::MatrixXd K(n, n);
    for (Eigen::Index i = 0; i < n; ++i)
        for (Eigen::Index j = 0; j < n; ++j) K(i, j) = C(i, j);
    const Eigen::VectorXd tau2 = m.noise_standardised();
    K.diagonal() += tau2;
    const Eigen::LLT<Eigen::MatrixXd> llt(K);
    if (llt.info() != Eigen::Success)
        throw std::runtime_error("KrigingSurface::leave_one_out: the covariance matrix is not positive definite");
    const Eigen::MatrixXd F = m.trend_matrix();
    const Eigen::MatrixXd Kinv = llt.solve(Eigen::MatrixXd::Identity(n, n));
    const Eigen::MatrixXd KinvF = Kinv * F;
    const Eigen::MatrixXd Q = Kinv - KinvF * (F.transpose() * KinvF).ldlt().solve(KinvF.transpose());
    const Eigen::VectorXd ys = (m.y.array() - m.y_mean) / m.y_scale;
    const Eigen::VectorXd Qy = Q * ys;
    double sum2 = 0.0;
    for (Eigen::Index i = 0; i < n; ++i) {
        const double residual = Qy(i) / Q(i, i) * m.y_scale;
        loo.residual[i] = residual;
        loo.mean[i] = m.y(i) - residual;
        loo.variance[i] = std::max(0.0, 1.0 / Q(i, i) - tau2(i)) * m.y_scale * m.y_scale;
        sum2 += residual * residual;
    }
    loo.rmse = std::sqrt(sum2 / static_cast<double>(n));
    return loo;
}

const KrigingHyperparameters& KrigingSurface::hyperparameters() const { return impl_->hyper; }

std::vector<double> KrigingSurface::trend_coefficients() const {
    const Impl& m = *impl_;
    const int p = m.options.trend == KrigingTrend::linear ? static_cast<int>(m.X.cols()) + 1 : 1;
    std::vector<double> beta(p, 0.0);
    if (m.constant) {
        beta[0] = m.y_mean;
        return beta;
    }
    for (int j = 0; j < p; ++j) beta[j] = m.y_scale * m.beta[j];
    beta[0] += m.y_mean;
    return beta;
}

int KrigingSurface::dimension() const { return static_cast<int>(impl_->X.cols()); }
int KrigingSurface::size() const { return static_cast<int>(impl_->X.rows()); }

}  // namespace tribo::numerics
