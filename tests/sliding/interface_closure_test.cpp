// The closure correction by its defining properties: after it, every face's sub-faces add up
// exactly to its target on both sides, and it is the smallest such change in the 1/w-weighted
// norm (compared with the KKT system solved densely).
#include <catch2/catch.hpp>

#include <random>

#include <Eigen/Dense>

#include "sliding/interface_closure.hpp"

namespace {

// A random bipartite graph where every face has at least one sub-face, targets that are
// consistent (both sides sum to the same total) and initial normals near them.
struct Problem {
  evtol::sliding::ClosureGraph graph;
  evtol::sliding::Normals4 target_a, target_b, normals;
};

Problem random_problem(std::uint32_t seed, int na, int nb, int extra) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(0.1, 1.0);
  Problem p;
  auto& g = p.graph;
  g.faces_a = na;
  g.faces_b = nb;
  // Every face of a against the first of b and every face of b against the first of a (one
  // connected graph, as a real interface's overlaps are), then random extra edges.
  for (int k = 0; k < na; ++k) {
    g.face_a.push_back(k);
    g.face_b.push_back(0);
  }
  for (int k = 1; k < nb; ++k) {
    g.face_a.push_back(0);
    g.face_b.push_back(k);
  }
  std::uniform_int_distribution<int> ia(0, na - 1), ib(0, nb - 1);
  for (int k = 0; k < extra; ++k) {
    g.face_a.push_back(ia(gen));
    g.face_b.push_back(ib(gen));
  }
  const auto m = static_cast<Eigen::Index>(g.face_a.size());
  for (Eigen::Index s = 0; s < m; ++s) g.weight.push_back(u(gen));
  p.normals = evtol::sliding::Normals4::Random(4, m);
  p.target_a = evtol::sliding::Normals4::Random(4, na);
  p.target_b = evtol::sliding::Normals4::Random(4, nb);
  // Consistency: the totals agree.
  const Eigen::Vector4d gap = p.target_a.rowwise().sum() - p.target_b.rowwise().sum();
  p.target_b.col(0) += gap;
  return p;
}

}  // namespace

TEST_CASE("after the closure every face of both sides sums exactly to its target", "[sliding][closure]") {
  Problem p = random_problem(7, 30, 45, 80);
  CHECK(evtol::sliding::closure_error(p.graph, p.target_a, p.normals, true).area > 0.1);
  evtol::sliding::close_sub_faces(p.graph, p.target_a, p.target_b, p.normals);
  const auto ea = evtol::sliding::closure_error(p.graph, p.target_a, p.normals, true);
  const auto eb = evtol::sliding::closure_error(p.graph, p.target_b, p.normals, false);
  CHECK(ea.area < 1e-12);
  CHECK(ea.swept < 1e-12);
  CHECK(eb.area < 1e-12);
  CHECK(eb.swept < 1e-12);
}

TEST_CASE("the closure is the smallest weighted change (the KKT solution)", "[sliding][closure]") {
  Problem p = random_problem(11, 6, 9, 10);
  const auto& g = p.graph;
  const auto m = static_cast<Eigen::Index>(g.face_a.size());
  const Eigen::Index na = g.faces_a, nb = g.faces_b;
  // Minimise sum (n - n0)^2 / w subject to C n = t, one component at a time: with W = diag(w),
  // n = n0 + W C^T y, C W C^T y = t - C n0 (least-norm solution via the pseudo-inverse).
  Eigen::MatrixXd c = Eigen::MatrixXd::Zero(na + nb, m);
  for (Eigen::Index s = 0; s < m; ++s) {
    c(g.face_a[s], s) = 1.0;
    c(na + g.face_b[s], s) = 1.0;
  }
  const Eigen::VectorXd w = Eigen::Map<const Eigen::VectorXd>(g.weight.data(), m);
  evtol::sliding::Normals4 expected(4, m);
  for (int r = 0; r < 4; ++r) {
    Eigen::VectorXd t(na + nb);
    t << p.target_a.row(r).transpose(), p.target_b.row(r).transpose();
    const Eigen::VectorXd n0 = p.normals.row(r).transpose();
    const Eigen::MatrixXd k = c * w.asDiagonal() * c.transpose();
    const Eigen::VectorXd y = k.completeOrthogonalDecomposition().solve(t - c * n0);
    expected.row(r) = (n0 + w.asDiagonal() * c.transpose() * y).transpose();
  }
  evtol::sliding::close_sub_faces(p.graph, p.target_a, p.target_b, p.normals);
  CHECK((p.normals - expected).norm() < 1e-12 * expected.norm());
}

TEST_CASE("bad closure input is refused", "[sliding][closure]") {
  Problem p = random_problem(3, 4, 4, 2);
  p.graph.weight[2] = 0.0;
  CHECK_THROWS_WITH(evtol::sliding::close_sub_faces(p.graph, p.target_a, p.target_b, p.normals),
                    Catch::Contains("sub-face 2"));
}

TEST_CASE("one-sided sub-faces take up what the two sides' totals differ by", "[sliding][closure]") {
  Problem p = random_problem(5, 12, 9, 20);
  p.target_b.col(3) += Eigen::Vector4d(0.05, -0.02, 0.01, 0.003);  // the totals no longer agree
  // Two one-sided parts, one on either side (face -1 on the other).
  p.graph.face_a.push_back(4);
  p.graph.face_b.push_back(-1);
  p.graph.face_a.push_back(-1);
  p.graph.face_b.push_back(7);
  p.graph.weight.push_back(0.2);
  p.graph.weight.push_back(0.1);
  p.normals.conservativeResize(4, p.normals.cols() + 2);
  p.normals.rightCols(2).setZero();
  evtol::sliding::close_sub_faces(p.graph, p.target_a, p.target_b, p.normals);
  CHECK(evtol::sliding::closure_error(p.graph, p.target_a, p.normals, true).area < 1e-12);
  CHECK(evtol::sliding::closure_error(p.graph, p.target_b, p.normals, false).area < 1e-12);
  CHECK(evtol::sliding::closure_error(p.graph, p.target_a, p.normals, true).swept < 1e-12);
  CHECK(evtol::sliding::closure_error(p.graph, p.target_b, p.normals, false).swept < 1e-12);
}
