#include "sliding/interface_closure.hpp"

#include <cmath>
#include <stdexcept>

#include <cholmod.h>
#include <fmt/format.h>

#include "face_groups.hpp"

namespace evtol::sliding {
namespace {

// CHOLMOD's workspace for the lifetime of one solve.
class Cholmod {
 public:
  Cholmod() {
    cholmod_start(&common_);
    common_.print = 0;
    // Simplicial LDL': the interface graphs are surface meshes whose supernodes are small, where
    // CHOLMOD's supernodal factorisation spends more on assembly and BLAS calls than it saves
    // (on the aircraft grids the simplicial one takes 0.2 to 0.7 of its time). It also keeps
    // the result independent of the BLAS that happens to be installed and of its threads.
    common_.supernodal = CHOLMOD_SIMPLICIAL;
  }
  ~Cholmod() { cholmod_finish(&common_); }
  Cholmod(const Cholmod&) = delete;
  Cholmod& operator=(const Cholmod&) = delete;
  cholmod_common* operator->() { return &common_; }
  cholmod_common* get() { return &common_; }

 private:
  cholmod_common common_{};
};

}  // namespace

void close_sub_faces(const ClosureGraph& g, const Normals4& target_a, const Normals4& target_b, Normals4& normals) {
  const std::int32_t na = g.faces_a, nb = g.faces_b, n = na + nb;
  const auto m = static_cast<std::int32_t>(g.face_a.size());
  if (g.face_b.size() != g.face_a.size() || g.weight.size() != g.face_a.size() || normals.cols() != m ||
      target_a.cols() != na || target_b.cols() != nb) {
    throw std::invalid_argument("close_sub_faces: inconsistent sizes");
  }
  for (std::int32_t s = 0; s < m; ++s) {
    if (g.face_a[s] < -1 || g.face_a[s] >= na || g.face_b[s] < -1 || g.face_b[s] >= nb ||
        (g.face_a[s] == -1 && g.face_b[s] == -1) || !(g.weight[s] > 0.0)) {
      throw std::invalid_argument(fmt::format("close_sub_faces: sub-face {} has faces ({}, {}) or weight {}", s,
                                              g.face_a[s], g.face_b[s], g.weight[s]));
    }
  }
  if (m == 0) return;
  // Node k < na is face a = k, node na + b is face b. Right-hand side: the residual sums.
  // Node of a sub-face's side-a face, side-b face (-1 for none).
  const auto node_a = [&](std::int32_t s) { return g.face_a[s]; };
  const auto node_b = [&](std::int32_t s) { return g.face_b[s] < 0 ? -1 : na + g.face_b[s]; };
  const auto residual_sums = [&] {
    Normals4 rhs(4, n);
    rhs.leftCols(na) = target_a;
    rhs.rightCols(nb) = -target_b;
    for (std::int32_t s = 0; s < m; ++s) {
      if (node_a(s) >= 0) rhs.col(node_a(s)) -= normals.col(s);
      if (node_b(s) >= 0) rhs.col(node_b(s)) += normals.col(s);
    }
    return rhs;
  };
  const auto apply = [&](const Eigen::Matrix<double, 4, Eigen::Dynamic>& potential) {
    for (std::int32_t s = 0; s < m; ++s) {
      Eigen::Vector4d change = Eigen::Vector4d::Zero();
      if (node_a(s) >= 0) change += potential.col(node_a(s));
      if (node_b(s) >= 0) change -= potential.col(node_b(s));
      normals.col(s) += g.weight[s] * change;
    }
  };
  // Connected components; the smallest node of each is held at zero unless it is grounded.
  detail::FaceGroups groups(static_cast<std::size_t>(n));
  const auto find = [&](std::int32_t k) { return groups.find(k); };
  for (std::int32_t s = 0; s < m; ++s) {
    if (node_a(s) >= 0 && node_b(s) >= 0) groups.join(node_a(s), node_b(s));
  }
  std::vector<char> grounded(static_cast<std::size_t>(n), 0);
  for (std::int32_t s = 0; s < m; ++s) {
    if (node_a(s) < 0) grounded[find(node_b(s))] = 1;
    if (node_b(s) < 0) grounded[find(node_a(s))] = 1;
  }
  std::vector<std::int32_t> unknown(static_cast<std::size_t>(n), -1);
  std::int32_t nu = 0;
  for (std::int32_t k = 0; k < n; ++k) {
    if (find(k) != k || grounded[k]) unknown[k] = nu++;
  }
  if (nu == 0) return;  // every sub-face one-sided and every face grounded by itself: nothing to solve
  {
    Cholmod cc;
    // The lower triangle of the reduced Laplacian: diagonals and one entry per sub-face.
    cholmod_triplet* t = cholmod_allocate_triplet(static_cast<std::size_t>(nu), static_cast<std::size_t>(nu),
                                                  static_cast<std::size_t>(nu + m), -1, CHOLMOD_REAL, cc.get());
    if (t == nullptr) throw std::runtime_error("close_sub_faces: CHOLMOD could not allocate the system");
    auto* ti = static_cast<int*>(t->i);
    auto* tj = static_cast<int*>(t->j);
    auto* tx = static_cast<double*>(t->x);
    std::vector<double> diagonal(static_cast<std::size_t>(nu), 0.0);
    std::size_t nz = 0;
    for (std::int32_t s = 0; s < m; ++s) {
      const std::int32_t u = node_a(s) < 0 ? -1 : unknown[node_a(s)], v = node_b(s) < 0 ? -1 : unknown[node_b(s)];
      if (u >= 0) diagonal[u] += g.weight[s];
      if (v >= 0) diagonal[v] += g.weight[s];
      if (u >= 0 && v >= 0) {
        ti[nz] = std::max(u, v);
        tj[nz] = std::min(u, v);
        tx[nz] = -g.weight[s];
        ++nz;
      }
    }
    for (std::int32_t k = 0; k < nu; ++k) {
      ti[nz] = tj[nz] = k;
      tx[nz] = diagonal[k];
      ++nz;
    }
    t->nnz = nz;
    cholmod_sparse* a = cholmod_triplet_to_sparse(t, nz, cc.get());  // sums the duplicates
    cholmod_free_triplet(&t, cc.get());
    cholmod_factor* l = a != nullptr ? cholmod_analyze(a, cc.get()) : nullptr;
    const bool ok = l != nullptr && cholmod_factorize(a, l, cc.get()) != 0 && cc->status == CHOLMOD_OK;
    cholmod_dense* b = cholmod_zeros(static_cast<std::size_t>(nu), 4, CHOLMOD_REAL, cc.get());
    // The solve, then one step of iterative refinement with the same factor: where a few weak
    // sub-faces join large groups the Laplacian is ill-conditioned, and the first solve leaves
    // the closure at about its condition number times round-off; the second takes that back.
    bool solved = ok && b != nullptr;
    for (int pass = 0; pass < 2 && solved; ++pass) {
      const Normals4 rhs = residual_sums();
      auto* bx = static_cast<double*>(b->x);
      for (std::int32_t k = 0; k < n; ++k) {
        if (unknown[k] < 0) continue;
        for (int r = 0; r < 4; ++r) bx[r * nu + unknown[k]] = rhs(r, k);
      }
      cholmod_dense* x = cholmod_solve(CHOLMOD_A, l, b, cc.get());
      solved = x != nullptr;
      if (solved) {
        Eigen::Matrix<double, 4, Eigen::Dynamic> potential = Eigen::Matrix<double, 4, Eigen::Dynamic>::Zero(4, n);
        const auto* xx = static_cast<const double*>(x->x);
        for (std::int32_t k = 0; k < n; ++k) {
          if (unknown[k] < 0) continue;
          for (int r = 0; r < 4; ++r) potential(r, k) = xx[r * nu + unknown[k]];
        }
        apply(potential);
      }
      cholmod_free_dense(&x, cc.get());
    }
    cholmod_free_dense(&b, cc.get());
    cholmod_free_factor(&l, cc.get());
    cholmod_free_sparse(&a, cc.get());
    if (!ok || !solved) {
      throw std::runtime_error(fmt::format("close_sub_faces: CHOLMOD failed on the interface system of {} unknowns "
                                           "(status {})",
                                           nu, cc->status));
    }
  }
}

ClosureError closure_error(const ClosureGraph& g, const Normals4& targets, const Normals4& normals, bool side_a) {
  Normals4 sum = Normals4::Zero(4, targets.cols());
  const auto& face = side_a ? g.face_a : g.face_b;
  for (std::size_t s = 0; s < face.size(); ++s) {
    if (face[s] >= 0) sum.col(face[s]) += normals.col(static_cast<Eigen::Index>(s));
  }
  ClosureError e;
  for (Eigen::Index f = 0; f < targets.cols(); ++f) {
    const double area = targets.col(f).head<3>().norm();
    if (!(area > 0.0)) continue;
    e.area = std::max(e.area, (sum.col(f).head<3>() - targets.col(f).head<3>()).norm() / area);
    e.swept = std::max(e.swept, std::abs(sum(3, f) - targets(3, f)) / std::pow(area, 1.5));
  }
  return e;
}

}  // namespace evtol::sliding
