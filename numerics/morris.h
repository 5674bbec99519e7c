#pragma once
// Morris elementary-effects screening (M. D. Morris, Technometrics 33 (1991) 161-174), with the
// mean of absolute effects mu* of F. Campolongo, J. Cariboni, A. Saltelli, Environ. Model. Softw.
// 22 (2007) 1509-1518.
//
// The design: r trajectories of k + 1 points each on a p-level grid of the unit cube
// {0, 1/(p-1), ..., 1}^k (p even). A trajectory starts at a base point whose every coordinate is a
// grid level drawn uniformly (GSL's MT19937 generator, seeded: pseudo-random, not quasi-random),
// then moves each input once, in a random order, by Delta = p / (2 (p - 1)): up if that stays in
// the cube, else down (GSL's MT19937 takes seed 0 as its default seed 4357). For even p every level has exactly one such move, so each of the p levels
// is equally likely at both ends of a step (Morris's condition for unbiased effects).
//
// The analysis: the elementary effect of input i in a trajectory is
//   EE_i = [f(after) - f(before)] / (u_i(after) - u_i(before)),   |u_i(after) - u_i(before)| = Delta,
// a change per unit step of the unit cube, i.e. per whole declared range (per factor high/low on a
// log scale), so effects of inputs with different units compare. Per input and output:
//   mu = mean EE,  mu* = mean |EE|,  sigma = sample standard deviation of EE (n - 1),
// and a between-trajectory 95% CI of mu*: t_{0.975, n-1} sd(|EE|) / sqrt(n). A step whose either
// output is not finite (a failed evaluation) gives no effect; n counts the effects used.
//
// Spread (Campolongo et al. 2007): with `candidates` > r, that many trajectories are drawn and r
// kept that lie far apart, so the few affordable trajectories cover the cube better. The distance
// of two trajectories is the sum of the Euclidean distances between all pairs of their points,
// and the spread of a design sqrt(sum of squared distances over its pairs). Campolongo's exact
// choice (the best r of M) is combinatorial; here the candidates are pruned greedily, each time
// dropping the one whose squared distances to the rest sum least (the backward elimination of
// Ruano, Ocon & Gavilan, Environ. Model. Softw. 37 (2012) 103-109, in spirit).
//
// Design and analysis are apart so that a study can evaluate the points resumably between them.
#include <cstdint>
#include <vector>

namespace tribo::numerics {

struct MorrisDesign {
    int k = 0;  // inputs
    int r = 0;  // trajectories
    int p = 0;  // grid levels
    double delta = 0.0;
    std::uint64_t seed = 0;
    // r (k + 1) points of the unit cube; trajectory t is points[t (k + 1)] .. points[t (k + 1) + k].
    std::vector<std::vector<double>> points;
    // r k entries: moved[t k + j] is the input that step j of trajectory t changes.
    std::vector<int> moved;
};

// Throws std::invalid_argument unless k >= 1, r >= 2, p >= 2 and even. candidates <= r: no pruning
// (the first r trajectories of the seed's sequence); candidates > r: r of that many, kept in order.
MorrisDesign morris_design(int k, int r, int p, std::uint64_t seed, int candidates = 0);

// The spread of a design's trajectories, as defined above.
double morris_spread(const MorrisDesign& design);

struct MorrisEffect {
    double mu = 0.0;
    double mu_star = 0.0;
    double sigma = 0.0;         // NaN for n < 2
    double mu_star_ci95 = 0.0;  // half-width; NaN for n < 2
    int n = 0;                  // elementary effects used
};

struct MorrisResult {
    // effects[q][i]: output q, input i.
    std::vector<std::vector<MorrisEffect>> effects;
    // elementary[q][i]: the effects themselves, one per trajectory that gave one.
    std::vector<std::vector<std::vector<double>>> elementary;
};

// outputs[j] holds the model's outputs at design.points[j] (every point the same count of outputs).
// Throws std::invalid_argument if the counts do not fit the design.
MorrisResult morris_analyse(const MorrisDesign& design, const std::vector<std::vector<double>>& outputs);

// The inputs in decreasing order of mu* for output q (ties by index).
std::vector<int> morris_ranking(const MorrisResult& result, int q);

}  // namespace tribo::numerics
