#pragma once
// The model callback of the sensitivity and fit numerics, and a cache of its evaluations keyed by
// the exact input vector, so that a study interrupted or rerun does not redo the points it has
// (a DEM evaluation takes tens of seconds).
//
// With a file, the cache is loaded at construction and every new evaluation is appended as one
// line and flushed at once: an interruption loses at most the evaluation under way. A last line
// without its newline (cut by the interruption) is ignored. Numbers are written in the shortest
// form that reads back to the same double (std::to_chars), so keys match bit for bit.
// File format (text):
//   # tribo evaluation cache v1
//   # signature: TEXT              what the caller says the evaluations are of; must match on reload
//   x1,x2,...;y1,y2,...;s1,s2,...  inputs; outputs; standard errors of the outputs (may be empty)
#include <fstream>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace tribo::numerics {

struct Evaluation {
    std::vector<double> values;      // the model's outputs
    std::vector<double> std_errors;  // their standard errors (a noisy model), or empty
};

// A model: outputs at the input vector x, in the inputs' own units.
using Model = std::function<Evaluation(const std::vector<double>& x)>;

class EvaluationCache {
public:
    // An in-memory cache.
    EvaluationCache() = default;
    // A cache kept in `path` (created if missing). `signature` identifies what is evaluated (the
    // inputs' names, the model and its settings): a file written under another signature is
    // refused with std::runtime_error, as is a malformed line.
    EvaluationCache(std::string path, std::string signature);

    EvaluationCache(const EvaluationCache&) = delete;
    EvaluationCache& operator=(const EvaluationCache&) = delete;
    EvaluationCache(EvaluationCache&&) = default;
    EvaluationCache& operator=(EvaluationCache&&) = default;

    // The stored evaluation at exactly x, or nullptr.
    const Evaluation* find(const std::vector<double>& x) const;
    // Stores (and appends to the file) an evaluation; std_errors must be empty or as long as values,
    // no input may be NaN (std::invalid_argument).
    void insert(const std::vector<double>& x, Evaluation e);
    // The stored evaluation at x, else model(x), stored.
    const Evaluation& evaluate(const std::vector<double>& x, const Model& model);

    std::size_t size() const { return entries_.size(); }
    // Model calls made through evaluate() since construction (loaded entries are not counted).
    int model_calls() const { return model_calls_; }

private:
    std::string path_;
    std::ofstream out_;
    std::map<std::vector<double>, Evaluation> entries_;
    int model_calls_ = 0;
};

// A Model that evaluates through `cache` (which must outlive it).
Model cached(const Model& model, EvaluationCache& cache);

}  // namespace tribo::numerics
