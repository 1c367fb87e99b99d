#include "segquality.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <stdexcept>

namespace plocrl {

HooverResult hoover_compare(const std::vector<int>& truth, const std::vector<int>& machine, double T) {
  if (truth.size() != machine.size()) throw std::invalid_argument("hoover_compare: truth and machine sizes differ");
  if (!(T > 0.5 && T <= 1)) throw std::invalid_argument("hoover_compare: tolerance must lie in (0.5, 1]");
  HooverResult r;
  std::map<std::pair<int, int>, std::size_t> overlap;  // (truth, machine) -> O_mn, machine 0 excluded
  for (std::size_t i = 0; i < truth.size(); ++i) {
    if (truth[i] == 0) continue;
    ++r.truth_sizes[truth[i]];
    if (machine[i] == 0) continue;
    ++r.machine_sizes[machine[i]];
    ++overlap[{truth[i], machine[i]}];
  }
  const auto Pm = [&](int m) { return double(r.truth_sizes.at(m)); };
  const auto Pn = [&](int n) { return double(r.machine_sizes.at(n)); };
  std::set<int> used_truth, used_machine;

  for (const auto& [key, o] : overlap)
    if (double(o) >= T * Pm(key.first) && double(o) >= T * Pn(key.second)) {
      r.correct.push_back(key);
      used_truth.insert(key.first);
      used_machine.insert(key.second);
    }

  // Over-segmentation: the free machine regions lying (to T) inside truth m.
  std::map<int, std::vector<std::pair<int, std::size_t>>> by_truth, by_machine;
  for (const auto& [key, o] : overlap) {
    by_truth[key.first].push_back({key.second, o});
    by_machine[key.second].push_back({key.first, o});
  }
  for (const auto& [m, list] : by_truth) {
    if (used_truth.count(m)) continue;
    std::vector<int> parts;
    double sum = 0;
    for (const auto& [n, o] : list)
      if (!used_machine.count(n) && double(o) >= T * Pn(n)) parts.push_back(n), sum += double(o);
    if (parts.size() >= 2 && sum >= T * Pm(m)) {
      r.over.push_back({m, parts});
      used_truth.insert(m);
      used_machine.insert(parts.begin(), parts.end());
    }
  }
  // Under-segmentation: the free truth regions lying (to T) inside machine n.
  for (const auto& [n, list] : by_machine) {
    if (used_machine.count(n)) continue;
    std::vector<int> parts;
    double sum = 0;
    for (const auto& [m, o] : list)
      if (!used_truth.count(m) && double(o) >= T * Pm(m)) parts.push_back(m), sum += double(o);
    if (parts.size() >= 2 && sum >= T * Pn(n)) {
      r.under.push_back({n, parts});
      used_machine.insert(n);
      used_truth.insert(parts.begin(), parts.end());
    }
  }
  for (const auto& [m, size] : r.truth_sizes)
    if (!used_truth.count(m)) r.missed.push_back(m);
  for (const auto& [n, size] : r.machine_sizes)
    if (!used_machine.count(n)) r.noise.push_back(n);
  return r;
}

double mean_angle_error_deg(const HooverResult& result, const std::map<int, Eigen::Vector3d>& truth_normals,
                            const std::map<int, Eigen::Vector3d>& machine_normals) {
  double sum = 0;
  std::size_t n = 0;
  for (const auto& [m, k] : result.correct) {
    const auto a = truth_normals.find(m), b = machine_normals.find(k);
    if (a == truth_normals.end() || b == machine_normals.end()) continue;
    const double c = std::abs(a->second.normalized().dot(b->second.normalized()));
    sum += std::acos(std::min(1.0, c)) * 180.0 / 3.14159265358979323846;
    ++n;
  }
  return n ? sum / double(n) : std::numeric_limits<double>::quiet_NaN();
}

DetectionRate detection_rate(const HooverResult& result, double min_size) {
  DetectionRate d;
  std::set<int> correct;
  for (const auto& [m, n] : result.correct) correct.insert(m);
  for (const auto& [m, size] : result.truth_sizes)
    if (double(size) >= min_size) {
      ++d.truth_regions;
      d.correct += correct.count(m);
    }
  return d;
}

ConnectedTruth connected_truth(const std::vector<int>& truth, int width, int height) {
  if (width < 0 || height < 0 || truth.size() != std::size_t(width) * std::size_t(height))
    throw std::invalid_argument("connected_truth: the label grid is not width x height");
  ConnectedTruth out;
  out.labels.assign(truth.size(), 0);
  out.surface.push_back(0);
  out.sizes.push_back(0);
  std::vector<std::size_t> stack;
  for (std::size_t seed = 0; seed < truth.size(); ++seed) {
    if (truth[seed] == 0 || out.labels[seed] != 0) continue;
    const int k = int(out.surface.size());
    std::size_t size = 0;
    out.labels[seed] = k;
    stack.assign(1, seed);
    while (!stack.empty()) {
      const std::size_t i = stack.back();
      stack.pop_back();
      ++size;
      const int r = int(i / std::size_t(width)), c = int(i % std::size_t(width));
      for (int dr = -1; dr <= 1; ++dr)
        for (int dc = -1; dc <= 1; ++dc) {
          const int rr = r + dr, cc = c + dc;
          if (rr < 0 || cc < 0 || rr >= height || cc >= width) continue;
          const std::size_t j = std::size_t(rr) * std::size_t(width) + std::size_t(cc);
          if (out.labels[j] == 0 && truth[j] == truth[seed]) out.labels[j] = k, stack.push_back(j);
        }
    }
    out.surface.push_back(truth[seed]);
    out.sizes.push_back(size);
  }
  return out;
}

std::vector<int> region_label_image(const std::vector<Region>& regions, std::size_t size) {
  std::vector<int> out(size, 0);
  for (std::size_t k = 0; k < regions.size(); ++k)
    for (int i : regions[k].indices) {
      if (i < 0 || std::size_t(i) >= size) throw std::invalid_argument("region_label_image: index outside the grid");
      out[std::size_t(i)] = int(k) + 1;
    }
  return out;
}

}  // namespace plocrl
