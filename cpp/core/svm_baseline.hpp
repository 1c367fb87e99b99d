#pragma once
// The non-relational baseline classifier: an RBF SVM
// (OpenCV's cv::ml::SVM, C-SVC) on standardised descriptor vectors, with C
// and gamma chosen by cross-validation on the training set only.
//
// Folds (ours): the caller may give each training vector a fold id. The
// baseline gives a frame the rank of its PDIS among its class's training
// PDIS, so every fold holds out whole instances, as the test split does;
// frames of one instance are near-duplicates, and a random k-fold would
// reward parameters that memorise instances. Without fold ids, vector i
// goes to fold i mod folds.
//
// Deterministic: the grid is scanned in a fixed order and a tie keeps the
// earlier (smaller C, then smaller gamma) pair; OpenCV's C-SVC solver draws
// no random numbers.

#include <memory>
#include <vector>

namespace plocrl {

struct SvmOptions {
  // Candidate values, scanned in this order (C outer, gamma inner). gamma
  // applies to standardised features.
  std::vector<double> c_values = {0.5, 2, 8, 32, 128, 512, 2048};
  std::vector<double> gamma_values = {1.0 / 512, 1.0 / 128, 1.0 / 32, 1.0 / 8, 0.5};
  int folds = 3;  // used when no fold ids are given
};

// What the grid search chose.
struct SvmChoice {
  double c = 0, gamma = 0;
  double cv_accuracy = 0;  // mean over folds of the held-out accuracy; 0 with one fold
  int folds = 0;           // folds actually used (1: no search, the first pair)
};

class SvmClassifier {
 public:
  // x: one row per training vector, all of one length >= 1; labels: one
  // class id per row (at least two distinct); fold_ids: empty or one per
  // row. Throws std::invalid_argument for empty or ragged input, non-finite
  // values, a single class, or a bad option; std::runtime_error when
  // OpenCV's ml module cannot be loaded.
  static SvmClassifier train(const std::vector<std::vector<double>>& x, const std::vector<int>& labels,
                             const std::vector<int>& fold_ids = {}, const SvmOptions& options = SvmOptions());

  // The predicted class id. Throws std::invalid_argument for a vector of
  // the wrong length or with non-finite values. Safe to call concurrently.
  int predict(const std::vector<double>& x) const;

  const SvmChoice& choice() const;
  std::size_t dimension() const;

 private:
  struct Impl;
  explicit SvmClassifier(std::shared_ptr<const Impl> impl) : impl_(std::move(impl)) {}
  std::shared_ptr<const Impl> impl_;
};

}  // namespace plocrl
