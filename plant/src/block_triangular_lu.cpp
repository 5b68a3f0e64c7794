#include "amtcal/plant/block_triangular_lu.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace amtcal::plant {

BlockTriangularLu::BlockTriangularLu(int n)
    : n_(n),
      lu_(n, n),
      perm_(static_cast<std::size_t>(n)),
      pivot_(static_cast<std::size_t>(n)),
      work_(static_cast<std::size_t>(n)),
      index_(static_cast<std::size_t>(n)),
      low_(static_cast<std::size_t>(n)),
      on_stack_(static_cast<std::size_t>(n)),
      pattern_(static_cast<std::size_t>(n) * static_cast<std::size_t>(n), 0) {
  stack_.reserve(static_cast<std::size_t>(n));
  block_start_.reserve(static_cast<std::size_t>(n) + 1);
  off_start_.reserve(static_cast<std::size_t>(n) + 1);
}

// Tarjan's strongly connected components of "row v needs column w" (a(v, w) != 0), iterative.
// Tarjan completes a component only after every component reachable from it: emitting them in
// completion order puts every block after the blocks it depends on.
void BlockTriangularLu::order_blocks(const double* a) {
  const auto n = static_cast<std::size_t>(n_);
  const auto needs = [&](int v, int w) {
    return v != w && a[static_cast<std::size_t>(w) * n + static_cast<std::size_t>(v)] != 0.0;
  };
  std::fill(index_.begin(), index_.end(), -1);
  std::fill(on_stack_.begin(), on_stack_.end(), 0);
  stack_.clear();
  block_start_.clear();
  int next_index = 0;
  int placed = 0;
  std::vector<std::pair<int, int>> calls;  // (node, next neighbour to look at)
  calls.reserve(n);
  for (int root = 0; root < n_; ++root) {
    if (index_[static_cast<std::size_t>(root)] >= 0) continue;
    calls.emplace_back(root, 0);
    while (!calls.empty()) {
      auto& [v, w] = calls.back();
      const auto vs = static_cast<std::size_t>(v);
      if (w == 0 && index_[vs] < 0) {
        index_[vs] = low_[vs] = next_index++;
        stack_.push_back(v);
        on_stack_[vs] = 1;
      }
      bool descended = false;
      for (; w < n_; ++w) {
        if (!needs(v, w)) continue;
        const auto ws = static_cast<std::size_t>(w);
        if (index_[ws] < 0) {
          const int child = w;
          ++w;                           // resume after this neighbour
          calls.emplace_back(child, 0);  // no reallocation: depth <= n, reserved
          descended = true;
          break;
        }
        if (on_stack_[ws] != 0) low_[vs] = std::min(low_[vs], index_[ws]);
      }
      if (descended) continue;
      if (low_[vs] == index_[vs]) {  // v roots a component: pop it
        block_start_.push_back(placed);
        int u = -1;
        do {
          u = stack_.back();
          stack_.pop_back();
          on_stack_[static_cast<std::size_t>(u)] = 0;
          perm_[static_cast<std::size_t>(placed++)] = u;
        } while (u != v);
        // Inside a block keep the original order (deterministic, and the identity for one block).
        std::sort(perm_.begin() + block_start_.back(), perm_.begin() + placed);
      }
      const int finished = v;
      calls.pop_back();
      if (!calls.empty()) {
        const auto parent = static_cast<std::size_t>(calls.back().first);
        low_[parent] = std::min(low_[parent], low_[static_cast<std::size_t>(finished)]);
      }
    }
  }
  block_start_.push_back(n_);
}

bool BlockTriangularLu::same_pattern_as_last(const double* a) {
  const auto n = static_cast<std::size_t>(n_);
  unsigned char changed = pattern_valid_ ? 0 : 1;
  for (std::size_t k = 0; k < n * n; ++k) {  // branch-free: the compiler vectorizes it
    const auto nz = static_cast<unsigned char>(a[k] != 0.0);
    changed = static_cast<unsigned char>(changed | (nz ^ pattern_[k]));
    pattern_[k] = nz;
  }
  pattern_valid_ = true;
  return changed == 0;
}

void BlockTriangularLu::plan(const double* a) {
  order_blocks(a);
  const auto n = static_cast<std::size_t>(n_);
  off_start_.clear();
  off_row_.clear();
  off_col_.clear();
  off_source_.clear();
  const std::size_t blocks = block_start_.size() - 1;
  for (std::size_t b = 0; b < blocks; ++b) {
    const int s = block_start_[b];
    const int e = block_start_[b + 1];
    off_start_.push_back(static_cast<int>(off_row_.size()));
    // Couplings of the block's rows to earlier blocks.
    for (int j = 0; j < s; ++j) {
      for (int i = s; i < e; ++i) {
        const std::size_t source = static_cast<std::size_t>(perm_[static_cast<std::size_t>(j)]) * n +
                                   static_cast<std::size_t>(perm_[static_cast<std::size_t>(i)]);
        if (a[source] != 0.0) {
          off_row_.push_back(i);
          off_col_.push_back(j);
          off_source_.push_back(source);
        }
      }
    }
  }
  off_start_.push_back(static_cast<int>(off_row_.size()));
  off_val_.resize(off_row_.size());
}

bool BlockTriangularLu::factor(const double* a) {
  // The structure changes only with the modes: re-plan only when the pattern of nonzeros did.
  if (!same_pattern_as_last(a)) plan(a);
  return refactor(a);
}

bool BlockTriangularLu::refactor(const double* a) {
  if (!pattern_valid_) return factor(a);
  const auto n = static_cast<std::size_t>(n_);
  for (std::size_t k = 0; k < off_source_.size(); ++k) off_val_[k] = a[off_source_[k]];
  const std::size_t blocks = block_start_.size() - 1;
  for (std::size_t b = 0; b < blocks; ++b) {
    const int s = block_start_[b];
    const int e = block_start_[b + 1];
    for (int j = s; j < e; ++j) {
      const double* col = a + static_cast<std::size_t>(perm_[static_cast<std::size_t>(j)]) * n;
      for (int i = s; i < e; ++i) lu_(i, j) = col[perm_[static_cast<std::size_t>(i)]];
    }
    // LU with partial pivoting inside the block (rows and columns s..e-1 only); solve() applies
    // the pivots after subtracting the couplings to earlier blocks.
    for (int k = s; k < e; ++k) {
      int p = k;
      for (int i = k + 1; i < e; ++i) {
        if (std::abs(lu_(i, k)) > std::abs(lu_(p, k))) p = i;
      }
      pivot_[static_cast<std::size_t>(k)] = p;
      if (!(std::abs(lu_(p, k)) > 0.0)) return false;
      if (p != k) {
        for (int j = s; j < e; ++j) std::swap(lu_(k, j), lu_(p, j));
      }
      const double inv = 1.0 / lu_(k, k);
      for (int i = k + 1; i < e; ++i) lu_(i, k) *= inv;
      for (int j = k + 1; j < e; ++j) {
        const double akj = lu_(k, j);
        if (akj == 0.0) continue;
        double* col_j = &lu_(0, j);
        const double* col_k = &lu_(0, k);
        for (int i = k + 1; i < e; ++i) col_j[i] -= col_k[i] * akj;
      }
    }
  }
  return true;
}

void BlockTriangularLu::solve(double* x) const {
  double* y = work_.data();
  for (int i = 0; i < n_; ++i) y[i] = x[perm_[static_cast<std::size_t>(i)]];
  const std::size_t blocks = block_start_.size() - 1;
  for (std::size_t b = 0; b < blocks; ++b) {
    const int s = block_start_[b];
    const int e = block_start_[b + 1];
    for (int k = off_start_[b]; k < off_start_[b + 1]; ++k) {
      const auto ks = static_cast<std::size_t>(k);
      y[off_row_[ks]] -= off_val_[ks] * y[off_col_[ks]];
    }
    if (e - s == 1) {
      y[s] /= lu_(s, s);
      continue;
    }
    for (int k = s; k < e; ++k) std::swap(y[k], y[pivot_[static_cast<std::size_t>(k)]]);
    for (int j = s; j < e; ++j) {  // unit lower
      const double yj = y[j];
      if (yj == 0.0) continue;
      const double* col = &lu_(0, j);
      for (int i = j + 1; i < e; ++i) y[i] -= col[i] * yj;
    }
    for (int j = e - 1; j >= s; --j) {  // upper
      y[j] /= lu_(j, j);
      const double yj = y[j];
      const double* col = &lu_(0, j);
      for (int i = s; i < j; ++i) y[i] -= col[i] * yj;
    }
  }
  for (int i = 0; i < n_; ++i) x[perm_[static_cast<std::size_t>(i)]] = y[i];
}

std::vector<int> BlockTriangularLu::block_sizes() const {
  std::vector<int> sizes;
  for (std::size_t b = 0; b + 1 < block_start_.size(); ++b) sizes.push_back(block_start_[b + 1] - block_start_[b]);
  return sizes;
}

}  // namespace amtcal::plant
